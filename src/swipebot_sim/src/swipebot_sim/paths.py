"""Where the package's data files (scenarios/, urdf/, config/) are: next to the source tree in a
devel space or a checkout, else the installed share directory found by rospkg (no rospy)."""

import os

_SOURCE_ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def package_dir() -> str:
    if os.path.isdir(os.path.join(_SOURCE_ROOT, "scenarios")):
        return _SOURCE_ROOT
    import rospkg

    return rospkg.RosPack().get_path("swipebot_sim")


def data_path(*parts: str) -> str:
    return os.path.join(package_dir(), *parts)
