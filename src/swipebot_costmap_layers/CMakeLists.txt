cmake_minimum_required(VERSION 3.0.2)
project(swipebot_costmap_layers)

find_package(catkin REQUIRED COMPONENTS geometry_msgs nav_msgs pcl_conversions pluginlib roscpp sensor_msgs std_srvs swipebot_msgs tf2 tf2_eigen tf2_ros tf2_sensor_msgs visualization_msgs)

catkin_package(CATKIN_DEPENDS geometry_msgs nav_msgs pcl_conversions pluginlib roscpp sensor_msgs std_srvs swipebot_msgs tf2 tf2_eigen tf2_ros tf2_sensor_msgs visualization_msgs)
