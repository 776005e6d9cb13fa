<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!--
  The stack package 'swipebot'. Its files sit at the repository root, which is the
  catkin workspace root; the source space sees them through src/swipebot/, a folder of
  three links (package.xml, CMakeLists.txt, tests -> ../../…). Discovery from src/ never
  looks at the root, so this manifest hides nothing, and no link points at an ancestor,
  so no tool that follows links can loop (tests/unit/test_workspace.py checks both). It is
    - the stack's release record: version, licence, the packages it consists of
      (test_workspace.py keeps the list equal to src/),
    - the home of the cross-package system tests in tests/ (simulator in the loop),
      registered by CMakeLists.txt with add_rostest like any package's tests.
  Clone this repository as its own workspace, not inside another workspace's src/.
-->
<package format="3">
  <name>swipebot</name>
  <version>0.1.0</version>
  <description>SwipeBot: navigation among movable obstacles for wheeled robots. The stack package: it depends on every SwipeBot package and holds the system tests.</description>
  <maintainer email="swipebot@example.org">SwipeBot developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>swipebot_bringup</exec_depend>
  <exec_depend>swipebot_costmap_layers</exec_depend>
  <exec_depend>swipebot_msgs</exec_depend>
  <exec_depend>swipebot_planner</exec_depend>
  <exec_depend>swipebot_segmentation</exec_depend>
  <exec_depend>swipebot_sim</exec_depend>

  <test_depend>rostest</test_depend>
</package>
