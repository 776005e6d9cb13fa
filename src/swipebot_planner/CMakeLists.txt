cmake_minimum_required(VERSION 3.0.2)
project(swipebot_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_package(catkin REQUIRED COMPONENTS
  actionlib
  geometry_msgs
  move_base_msgs
  nav_msgs
  roscpp
  roslib
  swipebot_msgs
  tf2
  tf2_geometry_msgs
  tf2_ros
  visualization_msgs
)
find_package(Eigen3 REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS actionlib geometry_msgs move_base_msgs nav_msgs roscpp roslib swipebot_msgs tf2 tf2_geometry_msgs
                 tf2_ros visualization_msgs
  DEPENDS EIGEN3
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIRS})

# ROS-free core: search grid, A*, path tools, pure pursuit, push supervisor, rotate recovery (Eigen only; it includes
# no ROS header even though the directory list above is shared with the ROS ring).
add_library(${PROJECT_NAME}_core
  src/astar_planner.cpp
  src/look_recovery.cpp
  src/path_tools.cpp
  src/pure_pursuit.cpp
  src/push_outcome.cpp
  src/push_supervisor.cpp
  src/rotate_recovery.cpp
  src/search_grid.cpp
)
target_compile_options(${PROJECT_NAME}_core PRIVATE -O3)

# ROS ring (conversions, parameters, the node class) and the node.
add_library(${PROJECT_NAME}_ros src/planner_ros.cpp)
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS})

add_executable(planner_node src/planner_node.cpp)
target_link_libraries(planner_node ${PROJECT_NAME}_ros)

# Timing helper of bench/bench_astar.py (make bench): A* on .npy factor grids, replan, controller cycle.
# Not named bench_* on purpose: it needs arguments, the Python benchmark drives it next to its peers.
add_executable(planner_bench_runner bench/planner_bench_runner.cpp)
target_link_libraries(planner_bench_runner ${PROJECT_NAME}_core)
target_compile_options(planner_bench_runner PRIVATE -O3)

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS planner_bench_runner planner_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_test_astar test/unit/test_astar.cpp)
  target_link_libraries(${PROJECT_NAME}_test_astar ${PROJECT_NAME}_core)
  catkin_add_gtest(${PROJECT_NAME}_test_controller test/unit/test_controller.cpp)
  target_link_libraries(${PROJECT_NAME}_test_controller ${PROJECT_NAME}_core)
  catkin_add_gtest(${PROJECT_NAME}_test_look_recovery test/unit/test_look_recovery.cpp)
  target_link_libraries(${PROJECT_NAME}_test_look_recovery ${PROJECT_NAME}_core)
  catkin_add_gtest(${PROJECT_NAME}_test_push_outcome test/unit/test_push_outcome.cpp)
  target_link_libraries(${PROJECT_NAME}_test_push_outcome ${PROJECT_NAME}_core)
  catkin_add_gtest(${PROJECT_NAME}_test_rotate_recovery test/unit/test_rotate_recovery.cpp)
  target_link_libraries(${PROJECT_NAME}_test_rotate_recovery ${PROJECT_NAME}_core)

  find_package(rostest REQUIRED)
  add_rostest(test/rostest/planner_node.test)
  add_rostest(test/rostest/push_supervision.test)
  add_rostest(test/rostest/push_heavy_retry.test)
  add_rostest(test/rostest/push_heavy_goal.test)
  add_rostest(test/rostest/start_over.test)
  add_rostest(test/rostest/push_peek.test)
  add_rostest(test/rostest/other_route.test)
  add_rostest(test/rostest/soonest.test)
  add_rostest(test/rostest/on_sight.test)
  add_rostest(test/rostest/recheck.test)
  add_rostest(test/rostest/tight.test)
  add_rostest(test/rostest/towards_wall.test)
  add_rostest(test/rostest/look_recovery.test)
  add_rostest(test/rostest/look_goal.test)
endif()
