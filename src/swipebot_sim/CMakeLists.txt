cmake_minimum_required(VERSION 3.0.2)
project(swipebot_sim)

find_package(catkin REQUIRED COMPONENTS geometry_msgs nav_msgs rosgraph_msgs rospy sensor_msgs std_msgs std_srvs swipebot_msgs tf2_ros)

catkin_package(CATKIN_DEPENDS geometry_msgs nav_msgs rosgraph_msgs rospy sensor_msgs std_msgs std_srvs swipebot_msgs tf2_ros)
