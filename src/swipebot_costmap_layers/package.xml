<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>swipebot_costmap_layers</name>
  <version>0.1.0</version>
  <description>Layered semantic costmap (costmap_2d-style layers as pluginlib plugins): static, movable, unmovable, action-cost and inflation layers fed by labelled clouds through PCL.</description>
  <maintainer email="swipebot@example.org">SwipeBot developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>pluginlib</depend>
  <depend>class_loader</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>tf2_sensor_msgs</depend>
  <depend>pcl_conversions</depend>
  <depend>swipebot_msgs</depend>
  <depend>libpcl-all-dev</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rospy</test_depend>

  <export>
    <swipebot_costmap_layers plugin="${prefix}/layer_plugins.xml"/>
  </export>
</package>
