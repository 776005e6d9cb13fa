// planner_node: cost-weighted A* + pure pursuit + push supervision, served as move_base (see README.md).
#include <ros/ros.h>

#include "swipebot_planner/planner_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "planner_node");
  ros::NodeHandle nh, pnh("~");
  const swipebot_planner::PlannerConfig config = swipebot_planner::loadConfig(pnh);
  const std::string reason = config.validate();
  if (!reason.empty())
  {
    ROS_FATAL("planner_node: invalid parameters: %s", reason.c_str());
    return 1;
  }
  swipebot_planner::PlannerRos node(nh, config);
  ros::spin();
  return 0;
}
