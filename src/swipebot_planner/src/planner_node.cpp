// planner_node: cost-weighted A* + pure pursuit + push supervision, served as move_base (see README.md).
#include <ros/ros.h>
#include <swipebot_msgs/semantic_classes.h>

#include "swipebot_planner/planner_ros.h"

int main(int argc, char** argv)
{
  ros::init(argc, argv, "planner_node");
  ros::NodeHandle nh, pnh("~");
  swipebot_planner::PlannerConfig config;
  try
  {
    config = swipebot_planner::loadConfig(pnh);
  }
  catch (const swipebot_msgs::SemanticClassesError& e)
  {
    ROS_FATAL("planner_node: %s", e.what());
    return 1;
  }
  const std::string reason = config.validate();
  if (!reason.empty())
  {
    ROS_FATAL("planner_node: invalid parameters: %s", reason.c_str());
    return 1;
  }
  for (const auto& [class_id, keep_out] : config.keep_out)
  {
    ROS_INFO("planner_node: fragile class %u blocked with a %.2f m keep-out", static_cast<unsigned>(class_id),
             keep_out);
  }
  swipebot_planner::PlannerRos node(nh, config);
  ros::spin();
  return 0;
}
