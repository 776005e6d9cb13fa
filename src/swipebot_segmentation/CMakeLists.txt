cmake_minimum_required(VERSION 3.0.2)
project(swipebot_segmentation)

find_package(catkin REQUIRED COMPONENTS cv_bridge message_filters rospy sensor_msgs std_msgs swipebot_msgs)

catkin_python_setup()

catkin_package(CATKIN_DEPENDS cv_bridge message_filters rospy sensor_msgs std_msgs swipebot_msgs)

catkin_install_python(PROGRAMS
  nodes/segmentation_node
  scripts/generate_data
  scripts/train
  scripts/evaluate
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY config launch models DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_rostest(test/rostest/segmentation_oracle.test)
  add_rostest(test/rostest/segmentation_network.test)
endif()
