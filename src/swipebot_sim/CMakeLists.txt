cmake_minimum_required(VERSION 3.0.2)
project(swipebot_sim)

find_package(catkin REQUIRED COMPONENTS geometry_msgs nav_msgs rosgraph_msgs rospy sensor_msgs std_msgs std_srvs swipebot_msgs tf2_ros)

# The ROS-free core and the ROS ring: Python package swipebot_sim (src/swipebot_sim).
catkin_python_setup()

catkin_package(CATKIN_DEPENDS geometry_msgs nav_msgs rosgraph_msgs rospy sensor_msgs std_msgs std_srvs swipebot_msgs tf2_ros)

catkin_install_python(PROGRAMS nodes/sim_node
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY config launch scenarios urdf
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/rostest/sim_node.test)
  add_rostest(test/rostest/watchdog.test)
  add_rostest(test/rostest/cmd_latency.test)
endif()
