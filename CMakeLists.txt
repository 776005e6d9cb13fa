# The 'swipebot' stack package (see package.xml): built with the workspace through
# src/swipebot/ (links to this file, package.xml and tests/); its only targets are the
# system tests in tests/, rostests with the simulator in the loop
# (make -C build run_tests_swipebot).
cmake_minimum_required(VERSION 3.0.2)
project(swipebot)

find_package(catkin REQUIRED)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB system_tests RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/system_*.test)
  list(SORT system_tests)
  foreach(system_test ${system_tests})
    add_rostest(${system_test})
  endforeach()
endif()
