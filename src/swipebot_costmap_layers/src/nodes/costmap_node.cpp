// costmap_node: the semantic layered costmap (see costmap_ros.h and config/costmap_node.yaml).
#include <ros/ros.h>

#include "swipebot_costmap_layers/costmap_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "costmap_node");
  // Held outside the try: roscpp (and its logging) shuts down with the last NodeHandle, so a
  // start-up failure could not be reported otherwise.
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try
  {
    swipebot_costmap_layers::CostmapRos node(nh, pnh);
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("costmap_node: cannot start: %s", e.what());
    return 1;
  }
  return 0;
}
