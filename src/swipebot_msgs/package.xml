<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>swipebot_msgs</name>
  <version>0.1.0</version>
  <description>
    SwipeBot's shared contract: messages and services for semantic objects, wheel currents and
    navigation state, and semantic_classes.yaml with its validating loaders (Python and C++).
  </description>
  <maintainer email="swipebot@example.org">SwipeBot developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <build_depend>yaml-cpp</build_depend>
  <build_export_depend>yaml-cpp</build_export_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>yaml-cpp</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>

  <test_depend>gtest</test_depend>
  <test_depend>roscpp_serialization</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
