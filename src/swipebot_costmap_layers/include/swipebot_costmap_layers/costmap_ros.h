// The ROS ring of the costmap: parameter loading, msg <-> core conversions, tf2, pluginlib,
// publishers and services around the ROS-free SemanticCostmap. costmap_node is this plus spin().
// Topics, frames and scales: docs/architecture.md; parameters: config/costmap_node.yaml.
#ifndef SWIPEBOT_COSTMAP_LAYERS_COSTMAP_ROS_H
#define SWIPEBOT_COSTMAP_LAYERS_COSTMAP_ROS_H

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nav_msgs/OccupancyGrid.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_srvs/Trigger.h>
#include <swipebot_msgs/ObjectFeedback.h>
#include <swipebot_msgs/SemanticObjectArray.h>
#include <swipebot_msgs/SetObjectState.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include "swipebot_costmap_layers/param_reader.h"
#include "swipebot_costmap_layers/semantic_costmap.h"

namespace swipebot_costmap_layers
{
/// ParamReader over a NodeHandle namespace (an int parameter also reads as a double).
class RosParamReader : public ParamReader
{
public:
  explicit RosParamReader(const ros::NodeHandle& nh) : nh_(nh)
  {
  }
  bool get(const std::string& key, double& value) const override;
  bool get(const std::string& key, int& value) const override;
  bool get(const std::string& key, bool& value) const override;
  bool get(const std::string& key, std::string& value) const override;

private:
  ros::NodeHandle nh_;
};

/// Reads the costmap parameters (keys of config/costmap_node.yaml) and validates them.
CostmapParams loadCostmapParams(const ParamReader& params);

/// A view of a PointCloud2's buffer; false with `error` set when the layout is unusable.
bool cloudViewFromMsg(const sensor_msgs::PointCloud2& msg, CloudView& view, std::string& error);

/// OccupancyGrid data from a grid in costmap_2d's publisher scale or the push-seconds scale.
void toOccupancyGrid(const CostmapGrid& grid, GridScale scale, const std::string& frame, const ros::Time& stamp,
                     nav_msgs::OccupancyGrid& msg);

/// Message of the tracked objects, and rviz markers (footprint + "box 3 · 4.0 s").
swipebot_msgs::SemanticObjectArray toObjectArray(const std::vector<TrackedObject>& objects, const std::string& frame,
                                                 const ros::Time& stamp);
visualization_msgs::MarkerArray toMarkers(const std::vector<TrackedObject>& objects,
                                          const swipebot_msgs::SemanticClasses& classes, const std::string& frame,
                                          const ros::Time& stamp);

class CostmapRos
{
public:
  /// nh: the node's namespace (topics "costmap/..."), pnh: private parameters. Throws
  /// std::exception with the reason when parameters, classes or plugins are unusable.
  CostmapRos(ros::NodeHandle nh, ros::NodeHandle pnh);

  SemanticCostmap& costmap()
  {
    return *costmap_;
  }

private:
  void cloudCallback(const sensor_msgs::PointCloud2::ConstPtr& msg);
  void scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg);
  void feedbackCallback(const swipebot_msgs::ObjectFeedback::ConstPtr& msg);
  bool setStateService(swipebot_msgs::SetObjectState::Request& req, swipebot_msgs::SetObjectState::Response& res);
  bool clearService(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void updateTimer(const ros::TimerEvent& ev);
  bool lookup(const std::string& frame, const ros::Time& stamp, Eigen::Isometry3d& out);
  void loadPlugins(const ros::NodeHandle& pnh);
  void publish(const ros::Time& stamp);
  /// Logs each of before (the objects ahead of a cloud's tracker update) no longer tracked after it: forgotten (its
  /// cells proven free), replaced by a confirmed object of another class, or merged into an older track.
  void logForgotten(const std::vector<TrackedObject>& before) const;

  ros::NodeHandle nh_;
  ros::NodeHandle pnh_;
  std::string map_frame_;
  std::string robot_frame_;
  double transform_timeout_{ 0.2 };
  pluginlib::ClassLoader<Layer> loader_;  ///< declared first: outlives the layers it created
  std::unique_ptr<SemanticCostmap> costmap_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber cloud_sub_, scan_sub_, feedback_sub_;
  ros::Publisher objects_pub_, markers_pub_, combined_pub_;
  std::map<std::string, ros::Publisher> layer_pubs_;
  ros::ServiceServer state_srv_, clear_srv_;
  ros::Timer timer_;
};

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_COSTMAP_ROS_H
