cmake_minimum_required(VERSION 3.0.2)
project(swipebot_msgs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS geometry_msgs message_generation std_msgs)
find_package(yaml-cpp REQUIRED)

catkin_python_setup()

add_message_files(
  FILES
  ContactEvent.msg
  NavigationState.msg
  ObjectFeedback.msg
  SemanticObject.msg
  SemanticObjectArray.msg
  WheelCurrents.msg
)
add_service_files(
  FILES
  LoadScenario.srv
  SetObjectState.srv
)
generate_messages(DEPENDENCIES geometry_msgs std_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_semantic_classes
  CATKIN_DEPENDS geometry_msgs message_runtime std_msgs
  DEPENDS YAML_CPP
)

# ROS-free loader of semantic_classes.yaml (yaml-cpp only).
add_library(${PROJECT_NAME}_semantic_classes src/lib/semantic_classes.cpp)
target_include_directories(${PROJECT_NAME}_semantic_classes PUBLIC include)
target_link_libraries(${PROJECT_NAME}_semantic_classes ${YAML_CPP_LIBRARIES})

install(TARGETS ${PROJECT_NAME}_semantic_classes
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test_semantic_classes test/unit/test_semantic_classes.cpp)
  target_link_libraries(${PROJECT_NAME}_test_semantic_classes ${PROJECT_NAME}_semantic_classes)
  target_compile_definitions(${PROJECT_NAME}_test_semantic_classes
    PRIVATE SEMANTIC_CLASSES_YAML="${PROJECT_SOURCE_DIR}/config/semantic_classes.yaml")

  find_package(roscpp_serialization REQUIRED)
  catkin_add_gtest(${PROJECT_NAME}_test_messages test/unit/test_messages.cpp)
  add_dependencies(${PROJECT_NAME}_test_messages ${PROJECT_NAME}_generate_messages_cpp)
  target_include_directories(${PROJECT_NAME}_test_messages
    PRIVATE ${catkin_INCLUDE_DIRS} ${roscpp_serialization_INCLUDE_DIRS})
  target_link_libraries(${PROJECT_NAME}_test_messages ${catkin_LIBRARIES} ${roscpp_serialization_LIBRARIES})
endif()
