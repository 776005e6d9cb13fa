"""The workspace's shape: catkin finds every package from src/ (the root manifest hides
nothing), and the stack package lists exactly those packages at the same version."""

import os

from catkin_pkg.package import parse_package
from catkin_pkg.packages import find_packages

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PACKAGES = {
    "swipebot_bringup",
    "swipebot_costmap_layers",
    "swipebot_msgs",
    "swipebot_planner",
    "swipebot_segmentation",
    "swipebot_sim",
}


def test_catkin_discovers_every_package_from_src():
    found = find_packages(os.path.join(ROOT, "src"))
    assert {pkg.name for pkg in found.values()} == PACKAGES | {"swipebot"}
    for path, pkg in found.items():
        assert pkg.package_format == 3, path
        assert os.path.basename(path) == pkg.name


def test_stack_package_joins_src_through_links_without_a_loop():
    folder = os.path.join(ROOT, "src", "swipebot")
    assert os.path.isdir(folder) and not os.path.islink(folder)
    for name in ("package.xml", "CMakeLists.txt", "tests"):
        link = os.path.join(folder, name)
        assert os.path.islink(link) and os.path.samefile(link, os.path.join(ROOT, name))
    # no link anywhere under src/ points at one of its own ancestors (os.walk would loop)
    for dirpath, dirnames, _files in os.walk(os.path.join(ROOT, "src")):
        for d in dirnames:
            target = os.path.realpath(os.path.join(dirpath, d))
            assert not os.path.realpath(dirpath).startswith(target + os.sep) and target != os.path.realpath(dirpath)


def test_stack_package_lists_the_stack():
    root = parse_package(os.path.join(ROOT, "package.xml"))
    assert root.name == "swipebot"
    assert {d.name for d in root.exec_depends} == PACKAGES
    for pkg in find_packages(os.path.join(ROOT, "src")).values():
        assert pkg.version == root.version, pkg.name


def test_nothing_hides_the_source_space():
    assert not os.path.exists(os.path.join(ROOT, "src", "package.xml"))
    assert not os.path.exists(os.path.join(ROOT, "src", "CATKIN_IGNORE"))
