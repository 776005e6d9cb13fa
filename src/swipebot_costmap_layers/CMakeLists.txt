cmake_minimum_required(VERSION 3.0.2)
project(swipebot_costmap_layers)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS
  geometry_msgs nav_msgs pcl_conversions pluginlib roscpp roslib sensor_msgs std_srvs swipebot_msgs tf2 tf2_eigen
  tf2_ros tf2_sensor_msgs visualization_msgs)
find_package(Eigen3 REQUIRED)
find_package(PCL REQUIRED COMPONENTS common filters kdtree search segmentation)
find_package(yaml-cpp REQUIRED)
find_package(class_loader REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_plugins ${PROJECT_NAME}_ros
  CATKIN_DEPENDS geometry_msgs nav_msgs pcl_conversions pluginlib roscpp roslib sensor_msgs std_srvs swipebot_msgs tf2
    tf2_eigen tf2_ros tf2_sensor_msgs visualization_msgs
  DEPENDS EIGEN3 PCL YAML_CPP
)

include_directories(include ${catkin_INCLUDE_DIRS})
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS} ${PCL_INCLUDE_DIRS})

# ROS-free core: grid, LayeredCostmap, Layer, cloud pipeline (PCL), tracker. No roscpp.
add_library(${PROJECT_NAME}_core
  src/core/cloud_pipeline.cpp
  src/core/costmap_grid.cpp
  src/core/geometry.cpp
  src/core/layered_costmap.cpp
  src/core/object_layer.cpp
  src/core/object_tracker.cpp
  src/core/semantic_costmap.cpp
  src/core/static_map.cpp
)
# Links swipebot_msgs' ROS-free semantic_classes loader only (not roscpp).
target_link_libraries(${PROJECT_NAME}_core ${PCL_LIBRARIES} ${YAML_CPP_LIBRARIES} ${swipebot_msgs_LIBRARIES})
add_dependencies(${PROJECT_NAME}_core ${catkin_EXPORTED_TARGETS})

# Layer plugins, one per file, exported with PLUGINLIB_EXPORT_CLASS (layer_plugins.xml).
add_library(${PROJECT_NAME}_plugins
  src/plugins/action_cost_layer.cpp
  src/plugins/background_layer.cpp
  src/plugins/inflation_layer.cpp
  src/plugins/movable_layer.cpp
  src/plugins/static_layer.cpp
  src/plugins/unmovable_layer.cpp
)
target_link_libraries(${PROJECT_NAME}_plugins ${PROJECT_NAME}_core ${class_loader_LIBRARIES})

# ROS ring: parameters, conversions, tf2, pluginlib, topics and services.
add_library(${PROJECT_NAME}_ros src/ros/costmap_ros.cpp)
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})

add_executable(costmap_node src/nodes/costmap_node.cpp)
target_link_libraries(costmap_node ${PROJECT_NAME}_ros)

# Benchmark (make bench): the full update on a 640x480 labelled cloud vs PCL VoxelGrid and SOR-first.
add_executable(bench_costmap bench/bench_costmap.cpp bench/synthetic_scene.cpp)
target_link_libraries(bench_costmap ${PROJECT_NAME}_plugins ${PCL_LIBRARIES})
target_compile_definitions(bench_costmap PRIVATE
  SEMANTIC_CLASSES_YAML="${PROJECT_SOURCE_DIR}/../swipebot_msgs/config/semantic_classes.yaml")

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_plugins ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS bench_costmap costmap_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES layer_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  catkin_add_gtest(${PROJECT_NAME}_test_core
    test/unit/test_core.cpp test/unit/test_pipeline.cpp test/unit/test_layers.cpp bench/synthetic_scene.cpp)
  target_link_libraries(${PROJECT_NAME}_test_core ${PROJECT_NAME}_plugins)
  target_compile_definitions(${PROJECT_NAME}_test_core PRIVATE
    SEMANTIC_CLASSES_YAML="${PROJECT_SOURCE_DIR}/../swipebot_msgs/config/semantic_classes.yaml"
    PACKAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  catkin_add_gtest(${PROJECT_NAME}_test_plugins test/unit/test_plugins.cpp)
  target_link_libraries(${PROJECT_NAME}_test_plugins ${PROJECT_NAME}_ros)
  target_compile_definitions(${PROJECT_NAME}_test_plugins PRIVATE
    SEMANTIC_CLASSES_YAML="${PROJECT_SOURCE_DIR}/../swipebot_msgs/config/semantic_classes.yaml")

  add_rostest(test/rostest/costmap_node.test)
endif()
