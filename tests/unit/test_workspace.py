"""The workspace's shape: catkin finds every package from src/, and the root
metapackage manifest lists exactly those packages at the same version."""

import os

from catkin_pkg.package import parse_package
from catkin_pkg.packages import find_packages

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXPECTED = {
    "swipebot_bringup",
    "swipebot_costmap_layers",
    "swipebot_msgs",
    "swipebot_planner",
    "swipebot_segmentation",
    "swipebot_sim",
}


def test_catkin_discovers_every_package_from_src():
    found = find_packages(os.path.join(ROOT, "src"))
    assert {pkg.name for pkg in found.values()} == EXPECTED
    for path, pkg in found.items():
        assert pkg.package_format == 3, path
        assert os.path.basename(path) == pkg.name


def test_root_metapackage_lists_the_stack():
    root = parse_package(os.path.join(ROOT, "package.xml"))
    assert root.name == "swipebot"
    assert any(e.tagname == "metapackage" for e in root.exports)
    assert {d.name for d in root.exec_depends} == EXPECTED
    for pkg in find_packages(os.path.join(ROOT, "src")).values():
        assert pkg.version == root.version, pkg.name


def test_no_package_manifest_between_root_and_src_packages():
    # A package.xml in src/ itself (or a CATKIN_IGNORE) would hide the packages.
    assert not os.path.exists(os.path.join(ROOT, "src", "package.xml"))
    assert not os.path.exists(os.path.join(ROOT, "src", "CATKIN_IGNORE"))
