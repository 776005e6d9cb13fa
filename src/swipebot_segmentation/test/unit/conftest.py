"""Make the package importable from the source tree (also without a catkin build)."""

import os
import sys

SRC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "src")
if SRC not in sys.path:
    sys.path.insert(0, os.path.normpath(SRC))
MSGS_SRC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "swipebot_msgs", "src")
if os.path.isdir(MSGS_SRC) and os.path.normpath(MSGS_SRC) not in sys.path:
    sys.path.append(os.path.normpath(MSGS_SRC))
