cmake_minimum_required(VERSION 3.0.2)
project(swipebot_bringup)

find_package(catkin REQUIRED COMPONENTS actionlib geometry_msgs move_base_msgs nav_msgs rospy swipebot_msgs)

catkin_package(CATKIN_DEPENDS actionlib geometry_msgs move_base_msgs nav_msgs rospy swipebot_msgs)
