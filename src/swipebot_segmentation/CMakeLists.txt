cmake_minimum_required(VERSION 3.0.2)
project(swipebot_segmentation)

find_package(catkin REQUIRED COMPONENTS cv_bridge message_filters rospy sensor_msgs std_msgs swipebot_msgs)

catkin_package(CATKIN_DEPENDS cv_bridge message_filters rospy sensor_msgs std_msgs swipebot_msgs)
