cmake_minimum_required(VERSION 3.0.2)
project(swipebot_planner)

find_package(catkin REQUIRED COMPONENTS actionlib geometry_msgs move_base_msgs nav_msgs roscpp swipebot_msgs tf2 tf2_geometry_msgs tf2_ros visualization_msgs)

catkin_package(CATKIN_DEPENDS actionlib geometry_msgs move_base_msgs nav_msgs roscpp swipebot_msgs tf2 tf2_geometry_msgs tf2_ros visualization_msgs)
