<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!--
  The stack's metapackage 'swipebot'. It sits at the repository root, which is the
  catkin *workspace* root: catkin discovers the six packages from the source space
  src/, never from here, so this manifest hides nothing. It is
    - the stack's release record (version, licence, the packages it consists of;
      tests/unit/test_workspace.py keeps the list equal to src/),
    - the package context of the cross-package system tests in tests/
      (`rostest swipebot <file>.test`; tools/env.sh puts the root on ROS_PACKAGE_PATH).
  Do not clone this repository inside another workspace's src/: it is a workspace.
-->
<package format="3">
  <name>swipebot</name>
  <version>0.1.0</version>
  <description>SwipeBot: navigation among movable obstacles for wheeled robots (metapackage).</description>
  <maintainer email="swipebot@example.org">SwipeBot developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>swipebot_bringup</exec_depend>
  <exec_depend>swipebot_costmap_layers</exec_depend>
  <exec_depend>swipebot_msgs</exec_depend>
  <exec_depend>swipebot_planner</exec_depend>
  <exec_depend>swipebot_segmentation</exec_depend>
  <exec_depend>swipebot_sim</exec_depend>

  <export>
    <metapackage/>
  </export>
</package>
