# The 'swipebot' metapackage (see package.xml for why it sits at the workspace
# root). Its only build rule is catkin's metapackage rule, which installs the
# manifest so `rospack depends swipebot` lists the stack in an install space.
# The workspace itself is built from src/ by tools/build.sh (catkin_make).
cmake_minimum_required(VERSION 3.0.2)
project(swipebot)
find_package(catkin REQUIRED)
catkin_metapackage()
