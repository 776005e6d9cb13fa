#include "swipebot_costmap_layers/costmap_ros.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <ros/package.h>
#include <sensor_msgs/PointField.h>
#include <tf2_eigen/tf2_eigen.h>

namespace swipebot_costmap_layers
{
namespace
{
/// getParam, or false when unset; a set parameter of the wrong type is an error naming it.
template <typename T>
bool getTyped(const ros::NodeHandle& nh, const std::string& key, T& value, const char* expected)
{
  if (nh.getParam(key, value))
  {
    return true;
  }
  if (nh.hasParam(key))
  {
    throw std::invalid_argument("parameter " + nh.resolveName(key) + " must be " + expected);
  }
  return false;
}
}  // namespace

bool RosParamReader::get(const std::string& key, double& value) const
{
  return getTyped(nh_, key, value, "a number");  // roscpp reads an int parameter as a double too
}

bool RosParamReader::get(const std::string& key, int& value) const
{
  return getTyped(nh_, key, value, "an integer");
}

bool RosParamReader::get(const std::string& key, bool& value) const
{
  return getTyped(nh_, key, value, "true or false");
}

bool RosParamReader::get(const std::string& key, std::string& value) const
{
  return getTyped(nh_, key, value, "a string");
}

CostmapParams loadCostmapParams(const ParamReader& p)
{
  CostmapParams c;
  c.size_x_m = p.param("size_x", c.size_x_m);
  c.size_y_m = p.param("size_y", c.size_y_m);
  c.resolution = p.param("resolution", c.resolution);
  c.origin_x = p.param("origin_x", c.origin_x);
  c.origin_y = p.param("origin_y", c.origin_y);
  c.robot_radius = p.param("robot_radius", c.robot_radius);
  c.raytrace_range = p.param("raytrace_range", c.raytrace_range);
  c.obstacle_range = p.param("obstacle_range", c.obstacle_range);
  c.scan_min_obstacle_height = p.param("scan_min_obstacle_height", c.scan_min_obstacle_height);
  c.scan_max_obstacle_height = p.param("scan_max_obstacle_height", c.scan_max_obstacle_height);
  c.max_pending_scans = static_cast<std::size_t>(p.param("max_pending_scans", static_cast<int>(c.max_pending_scans)));
  CloudPipelineParams& q = c.cloud;
  q.min_obstacle_height = p.param("cloud/min_obstacle_height", q.min_obstacle_height);
  q.max_obstacle_height = p.param("cloud/max_obstacle_height", q.max_obstacle_height);
  q.max_range = p.param("cloud/max_range", q.max_range);
  q.min_fragile_range = p.param("cloud/min_fragile_range", q.min_fragile_range);
  q.min_confidence = p.param("cloud/min_confidence", q.min_confidence);
  q.voxel_leaf = p.param("cloud/voxel_leaf", q.voxel_leaf);
  q.sor_mean_k = p.param("cloud/sor_mean_k", q.sor_mean_k);
  q.sor_stddev = p.param("cloud/sor_stddev", q.sor_stddev);
  q.cluster_tolerance = p.param("cloud/cluster_tolerance", q.cluster_tolerance);
  q.min_cluster_voxels = p.param("cloud/min_cluster_voxels", q.min_cluster_voxels);
  q.min_footprint_depth = p.param("cloud/min_footprint_depth", q.min_footprint_depth);
  TrackerParams& t = c.tracker;
  t.match_distance = p.param("tracker/match_distance", t.match_distance);
  t.clear_fraction = p.param("tracker/clear_fraction", t.clear_fraction);
  t.trim_min_area = p.param("tracker/trim_min_area", t.trim_min_area);
  t.lidar_attach = p.param("tracker/lidar_attach", t.lidar_attach);
  t.lidar_attach_hits = p.param("tracker/lidar_attach_hits", t.lidar_attach_hits);
  t.lidar_growth = p.param("tracker/lidar_growth", t.lidar_growth);
  t.lidar_segment_gap = p.param("tracker/lidar_segment_gap", t.lidar_segment_gap);
  t.lidar_post_size = p.param("tracker/lidar_post_size", t.lidar_post_size);
  t.lidar_post_reach = p.param("tracker/lidar_post_reach", t.lidar_post_reach);
  t.part_ratio = p.param("tracker/part_ratio", t.part_ratio);
  t.part_gap = p.param("tracker/part_gap", t.part_gap);
  t.confirm_frames = p.param("tracker/confirm_frames", t.confirm_frames);
  t.confirm_window = p.param("tracker/confirm_window", t.confirm_window);
  c.validate();
  return c;
}

bool cloudViewFromMsg(const sensor_msgs::PointCloud2& msg, CloudView& view, std::string& error)
{
  using sensor_msgs::PointField;
  view = CloudView{};
  if (msg.is_bigendian)
  {
    error = "big-endian clouds are not supported";
    return false;
  }
  for (const PointField& f : msg.fields)
  {
    if ((f.name == "x" || f.name == "y" || f.name == "z") && f.datatype != PointField::FLOAT32)
    {
      error = "field '" + f.name + "' must be FLOAT32";
      return false;
    }
    if (f.name == "x")
    {
      view.x_offset = static_cast<int>(f.offset);
    }
    else if (f.name == "y")
    {
      view.y_offset = static_cast<int>(f.offset);
    }
    else if (f.name == "z")
    {
      view.z_offset = static_cast<int>(f.offset);
    }
    else if (f.name == "label")
    {
      view.label_offset = static_cast<int>(f.offset);
      switch (f.datatype)
      {
        case PointField::UINT8:
          view.label_type = CloudView::LabelType::kUint8;
          break;
        case PointField::UINT16:
          view.label_type = CloudView::LabelType::kUint16;
          break;
        case PointField::UINT32:
          view.label_type = CloudView::LabelType::kUint32;
          break;
        case PointField::INT32:
          view.label_type = CloudView::LabelType::kInt32;
          break;
        case PointField::FLOAT32:
          view.label_type = CloudView::LabelType::kFloat32;
          break;
        default:
          error = "field 'label' has unsupported datatype " + std::to_string(f.datatype);
          return false;
      }
    }
    else if (f.name == "confidence" && f.datatype == PointField::FLOAT32)
    {
      view.confidence_offset = static_cast<int>(f.offset);
    }
  }
  view.data = msg.data.data();
  view.point_step = msg.point_step;
  view.num_points = static_cast<std::size_t>(msg.width) * msg.height;
  if (view.num_points > 0 && msg.data.size() < view.num_points * msg.point_step)
  {
    error = "data holds " + std::to_string(msg.data.size()) + " bytes, width*height*point_step needs " +
            std::to_string(view.num_points * msg.point_step);
    return false;
  }
  error = view.check();
  return error.empty();
}

void toOccupancyGrid(const CostmapGrid& grid, GridScale scale, const std::string& frame, const ros::Time& stamp,
                     nav_msgs::OccupancyGrid& msg)
{
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  msg.info.map_load_time = stamp;
  msg.info.resolution = static_cast<float>(grid.resolution());
  msg.info.width = static_cast<std::uint32_t>(grid.sizeX());
  msg.info.height = static_cast<std::uint32_t>(grid.sizeY());
  msg.info.origin.position.x = grid.originX();
  msg.info.origin.position.y = grid.originY();
  msg.info.origin.orientation.w = 1.0;
  msg.data.resize(grid.numCells());
  if (scale == GridScale::kCost)
  {
    // costmap_2d's Costmap2DPublisher table.
    std::int8_t table[256];
    table[0] = 0;
    for (int i = 1; i < 253; ++i)
    {
      table[i] = static_cast<std::int8_t>(1 + (97 * (i - 1)) / 251);
    }
    table[253] = 99;
    table[254] = 100;
    table[255] = -1;
    const auto& c = grid.costs();
    for (std::size_t k = 0; k < c.size(); ++k)
    {
      msg.data[k] = table[c[k]];
    }
    return;
  }
  // Push seconds: 2 units per second on object cells, saturating at 98; lethal 100.
  for (std::size_t k = 0; k < grid.numCells(); ++k)
  {
    const std::uint8_t c = grid.costs()[k];
    if (c == kNoInformation)
    {
      msg.data[k] = -1;
    }
    else if (c >= kLethalObstacle)
    {
      msg.data[k] = 100;
    }
    else if (grid.objectIds()[k] != 0)
    {
      msg.data[k] = static_cast<std::int8_t>(std::min(98L, std::lround(grid.pushCosts()[k] * 2.0)));
    }
    else
    {
      msg.data[k] = 0;
    }
  }
}

swipebot_msgs::SemanticObjectArray toObjectArray(const std::vector<TrackedObject>& objects, const std::string& frame,
                                                 const ros::Time& stamp)
{
  swipebot_msgs::SemanticObjectArray out;
  out.header.frame_id = frame;
  out.header.stamp = stamp;
  for (const TrackedObject& o : objects)
  {
    swipebot_msgs::SemanticObject m;
    m.id = o.id;
    m.class_id = o.class_id;
    m.class_name = o.class_name;
    for (const Point2& p : o.footprint)
    {
      geometry_msgs::Point32 q;
      q.x = static_cast<float>(p.x);
      q.y = static_cast<float>(p.y);
      m.footprint.points.push_back(q);
    }
    m.centroid.x = o.centroid.x;
    m.centroid.y = o.centroid.y;
    m.push_cost = static_cast<float>(o.push_cost_s);
    m.state = o.state;
    out.objects.push_back(m);
  }
  return out;
}

visualization_msgs::MarkerArray toMarkers(const std::vector<TrackedObject>& objects,
                                          const swipebot_msgs::SemanticClasses& classes, const std::string& frame,
                                          const ros::Time& stamp)
{
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.header.frame_id = frame;
  clear.header.stamp = stamp;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);
  for (const TrackedObject& o : objects)
  {
    const swipebot_msgs::SemanticClass* cls = classes.find(o.class_id);
    visualization_msgs::Marker line;
    line.header = clear.header;
    line.ns = "footprints";
    line.id = static_cast<int>(o.id);
    line.type = visualization_msgs::Marker::LINE_STRIP;
    line.action = visualization_msgs::Marker::ADD;
    line.pose.orientation.w = 1.0;
    line.scale.x = 0.03;
    line.color.a = 1.0;
    if (cls)
    {
      line.color.r = cls->color[0] / 255.0f;
      line.color.g = cls->color[1] / 255.0f;
      line.color.b = cls->color[2] / 255.0f;
    }
    for (std::size_t k = 0; k <= o.footprint.size() && !o.footprint.empty(); ++k)
    {
      geometry_msgs::Point p;
      p.x = o.footprint[k % o.footprint.size()].x;
      p.y = o.footprint[k % o.footprint.size()].y;
      p.z = 0.02;
      line.points.push_back(p);
    }
    out.markers.push_back(line);

    visualization_msgs::Marker text = line;
    text.ns = "labels";
    text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    text.points.clear();
    text.pose.position.x = o.centroid.x;
    text.pose.position.y = o.centroid.y;
    text.pose.position.z = 0.5;
    text.scale.x = text.scale.y = 0.0;
    text.scale.z = 0.15;
    char buf[160];
    if (o.state == kStateMovable)
    {
      std::snprintf(buf, sizeof buf, "%s %u \xC2\xB7 %.1f s", o.class_name.c_str(), o.id, o.push_cost_s);
    }
    else
    {
      const char* what = o.state == kStateTooHeavy ? "too heavy" : o.state == kStateFragile ? "fragile" : "unmovable";
      std::snprintf(buf, sizeof buf, "%s %u \xC2\xB7 %s", o.class_name.c_str(), o.id, what);
    }
    text.text = buf;
    out.markers.push_back(text);
  }
  return out;
}

CostmapRos::CostmapRos(ros::NodeHandle nh, ros::NodeHandle pnh)
  : nh_(nh),
    pnh_(pnh),
    loader_("swipebot_costmap_layers", "swipebot_costmap_layers::Layer"),
    tf_buffer_(ros::Duration(10.0)),
    tf_listener_(tf_buffer_)
{
  const RosParamReader params(pnh);
  map_frame_ = params.param<std::string>("map_frame", "map");
  robot_frame_ = params.param<std::string>("robot_frame", "base_link");
  transform_timeout_ = params.param("transform_timeout", 0.2);
  const double rate = params.param("update_rate", 5.0);
  if (!(rate > 0.0) || !(transform_timeout_ >= 0.0))
  {
    throw std::invalid_argument("update_rate must be > 0 and transform_timeout >= 0");
  }
  const std::string classes_path = params.param<std::string>(
      "semantic_classes", ros::package::getPath("swipebot_msgs") + "/config/semantic_classes.yaml");
  costmap_.reset(
      new SemanticCostmap(loadCostmapParams(params), swipebot_msgs::SemanticClasses::loadFile(classes_path)));
  loadPlugins(pnh);

  ros::NodeHandle out(nh_, "costmap");
  combined_pub_ = out.advertise<nav_msgs::OccupancyGrid>("combined", 1, true);
  for (const auto& layer : costmap_->layered().layers())
  {
    if (layer->grid() && !layer->gridTopic().empty())
    {
      layer_pubs_[layer->name()] = out.advertise<nav_msgs::OccupancyGrid>(layer->gridTopic(), 1, true);
    }
  }
  objects_pub_ = out.advertise<swipebot_msgs::SemanticObjectArray>("objects", 1, true);
  markers_pub_ = out.advertise<visualization_msgs::MarkerArray>("markers", 1);
  state_srv_ = out.advertiseService("set_object_state", &CostmapRos::setStateService, this);
  clear_srv_ = out.advertiseService("clear", &CostmapRos::clearService, this);
  feedback_sub_ = out.subscribe("object_feedback", 10, &CostmapRos::feedbackCallback, this);
  cloud_sub_ = nh_.subscribe(params.param<std::string>("cloud_topic", "segmentation/points"), 2,
                             &CostmapRos::cloudCallback, this);
  scan_sub_ = nh_.subscribe(params.param<std::string>("scan_topic", "scan"), 5, &CostmapRos::scanCallback, this);
  timer_ = nh_.createTimer(ros::Duration(1.0 / rate), &CostmapRos::updateTimer, this);
  ROS_INFO("costmap: %d x %d cells at %.3f m, origin (%.2f, %.2f) in %s, %zu layers, classes from %s",
           costmap_->master().sizeX(), costmap_->master().sizeY(), costmap_->master().resolution(),
           costmap_->master().originX(), costmap_->master().originY(), map_frame_.c_str(),
           costmap_->layered().layers().size(), classes_path.c_str());
}

void CostmapRos::loadPlugins(const ros::NodeHandle& pnh)
{
  std::vector<std::pair<std::string, std::string>> plugins;
  XmlRpc::XmlRpcValue list;
  if (pnh.getParam("plugins", list))
  {
    if (list.getType() != XmlRpc::XmlRpcValue::TypeArray)
    {
      throw std::invalid_argument("~plugins must be a list of {name, type}");
    }
    for (int k = 0; k < list.size(); ++k)
    {
      XmlRpc::XmlRpcValue& e = list[k];
      if (e.getType() != XmlRpc::XmlRpcValue::TypeStruct || !e.hasMember("name") || !e.hasMember("type") ||
          e["name"].getType() != XmlRpc::XmlRpcValue::TypeString ||
          e["type"].getType() != XmlRpc::XmlRpcValue::TypeString)
      {
        throw std::invalid_argument("~plugins[" + std::to_string(k) + "] must be {name: <str>, type: <str>}");
      }
      plugins.emplace_back(static_cast<std::string>(e["name"]), static_cast<std::string>(e["type"]));
    }
  }
  else
  {
    plugins = { { "static_layer", "swipebot_costmap_layers::StaticLayer" },
                { "unmovable_layer", "swipebot_costmap_layers::UnmovableLayer" },
                { "movable_layer", "swipebot_costmap_layers::MovableLayer" },
                { "action_cost_layer", "swipebot_costmap_layers::ActionCostLayer" },
                { "inflation_layer", "swipebot_costmap_layers::InflationLayer" } };
  }
  for (const auto& p : plugins)
  {
    boost::shared_ptr<Layer> raw = loader_.createInstance(p.second);
    // Keep the boost pointer alive inside the std::shared_ptr's deleter (class_loader owns the library).
    std::shared_ptr<Layer> layer(raw.get(), [raw](Layer*) mutable { raw.reset(); });
    costmap_->addLayer(layer, p.first, RosParamReader(ros::NodeHandle(pnh, p.first)));
    ROS_INFO("costmap: layer '%s' (%s)", p.first.c_str(), p.second.c_str());
  }
}

bool CostmapRos::lookup(const std::string& frame, const ros::Time& stamp, Eigen::Isometry3d& out)
{
  try
  {
    const geometry_msgs::TransformStamped t =
        tf_buffer_.lookupTransform(map_frame_, frame, stamp, ros::Duration(transform_timeout_));
    out = tf2::transformToEigen(t);
    return true;
  }
  catch (const tf2::TransformException& e)
  {
    ROS_WARN_THROTTLE(5.0, "costmap: no transform %s -> %s at %.3f (%s); dropping the message", map_frame_.c_str(),
                      frame.c_str(), stamp.toSec(), e.what());
    return false;
  }
}

void CostmapRos::logForgotten(const std::vector<TrackedObject>& before) const
{
  const std::vector<TrackedObject>& after = costmap_->objects();
  for (const TrackedObject& o : before)
  {
    if (std::none_of(after.begin(), after.end(), [&](const TrackedObject& a) { return a.id == o.id; }))
    {
      ROS_INFO(
          "costmap: object %u (%s) at (%.2f, %.2f) no longer tracked (out of view, its cells proven free; or "
          "relabelled, or merged into another track)",
          o.id, o.class_name.c_str(), o.centroid.x, o.centroid.y);
    }
  }
}

void CostmapRos::cloudCallback(const sensor_msgs::PointCloud2::ConstPtr& msg)
{
  const ros::WallTime start = ros::WallTime::now();
  CloudView view;
  std::string error;
  if (!cloudViewFromMsg(*msg, view, error))
  {
    ROS_WARN_THROTTLE(5.0, "costmap: cloud on %s dropped: %s", cloud_sub_.getTopic().c_str(), error.c_str());
    return;
  }
  Eigen::Isometry3d to_map;
  if (!lookup(msg->header.frame_id, msg->header.stamp, to_map))
  {
    return;
  }
  const ros::WallTime got_tf = ros::WallTime::now();
  CloudStats stats;
  const std::vector<TrackedObject> before = costmap_->objects();
  try
  {
    costmap_->addCloud(view, to_map.cast<float>(), msg->header.stamp.toSec(), &stats);
  }
  catch (const std::exception& e)
  {
    ROS_WARN_THROTTLE(5.0, "costmap: cloud dropped: %s", e.what());
    return;
  }
  logForgotten(before);
  if (stats.unknown_label > 0)
  {
    ROS_WARN_THROTTLE(10.0, "costmap: %zu of %zu points have a label not in semantic_classes.yaml (ignored)",
                      stats.unknown_label, stats.input);
  }
  ROS_DEBUG(
      "costmap: cloud %zu points (%zu invalid, %zu floor, %zu object) -> %zu voxels, %zu after SOR, "
      "%zu clusters in %.1f ms (+%.1f ms tf wait)",
      stats.input, stats.invalid, stats.floor, stats.object_points, stats.voxels, stats.voxels_after_sor,
      stats.clusters, (ros::WallTime::now() - got_tf).toSec() * 1e3, (got_tf - start).toSec() * 1e3);
}

void CostmapRos::scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg)
{
  Eigen::Isometry3d to_map;
  if (!lookup(msg->header.frame_id, msg->header.stamp, to_map))
  {
    return;
  }
  ScanInput scan;
  scan.sensor_x = to_map.translation().x();
  scan.sensor_y = to_map.translation().y();
  scan.sensor_z = to_map.translation().z();
  const Eigen::Vector3d ax = to_map.linear() * Eigen::Vector3d::UnitX();
  scan.sensor_yaw = std::atan2(ax.y(), ax.x());
  // An upside-down scanner (z axis pointing down) sweeps clockwise in the map frame.
  const double dir = (to_map.linear() * Eigen::Vector3d::UnitZ()).z() < 0.0 ? -1.0 : 1.0;
  // A tipped robot tips its scanner (the tf of base_link carries roll and pitch): its rays climb or fall.
  scan.tilt_x = ax.z();
  scan.tilt_y = dir * (to_map.linear() * Eigen::Vector3d::UnitY()).z();
  scan.angle_min = dir * msg->angle_min;
  scan.angle_increment = dir * msg->angle_increment;
  scan.range_min = msg->range_min;
  scan.range_max = msg->range_max;
  scan.ranges = msg->ranges;
  costmap_->addScan(scan);
}

void CostmapRos::feedbackCallback(const swipebot_msgs::ObjectFeedback::ConstPtr& msg)
{
  std::string message;
  if (costmap_->setObjectState(msg->object_id, msg->state, message))
  {
    ROS_INFO("costmap: feedback: %s (%s)", message.c_str(), msg->reason.c_str());
  }
  else
  {
    ROS_WARN("costmap: feedback ignored: %s", message.c_str());
  }
}

bool CostmapRos::setStateService(swipebot_msgs::SetObjectState::Request& req,
                                 swipebot_msgs::SetObjectState::Response& res)
{
  res.success = costmap_->setObjectState(req.object_id, req.state, res.message);
  ROS_INFO("costmap: set_object_state: %s%s", res.message.c_str(),
           req.reason.empty() ? "" : (" (" + req.reason + ")").c_str());
  return true;
}

bool CostmapRos::clearService(std_srvs::Trigger::Request& /*req*/, std_srvs::Trigger::Response& res)
{
  costmap_->clear();
  res.success = true;
  res.message = "costmap cleared: objects, LIDAR memory and layers reset";
  ROS_INFO("costmap: %s", res.message.c_str());
  return true;
}

void CostmapRos::updateTimer(const ros::TimerEvent& /*ev*/)
{
  const ros::WallTime start = ros::WallTime::now();
  try
  {
    const geometry_msgs::TransformStamped t = tf_buffer_.lookupTransform(map_frame_, robot_frame_, ros::Time(0));
    costmap_->setRobotPose(t.transform.translation.x, t.transform.translation.y);
  }
  catch (const tf2::TransformException& e)
  {
    ROS_WARN_THROTTLE(5.0, "costmap: robot pose unknown (%s -> %s: %s); its footprint is not kept clear",
                      map_frame_.c_str(), robot_frame_.c_str(), e.what());
  }
  costmap_->update();
  const double update_ms = (ros::WallTime::now() - start).toSec() * 1e3;
  publish(ros::Time::now());
  const double total_ms = (ros::WallTime::now() - start).toSec() * 1e3;
  ROS_DEBUG("costmap: update %.1f ms, publish %.1f ms, %zu objects", update_ms, total_ms - update_ms,
            costmap_->objects().size());
  ROS_INFO_THROTTLE(30.0, "costmap: update latency %.1f ms (layers) + %.1f ms (publish), %zu objects", update_ms,
                    total_ms - update_ms, costmap_->objects().size());
}

void CostmapRos::publish(const ros::Time& stamp)
{
  nav_msgs::OccupancyGrid grid;
  toOccupancyGrid(costmap_->master(), GridScale::kCost, map_frame_, stamp, grid);
  combined_pub_.publish(grid);
  for (const auto& layer : costmap_->layered().layers())
  {
    const auto it = layer_pubs_.find(layer->name());
    if (it != layer_pubs_.end() && it->second.getNumSubscribers() > 0)
    {
      toOccupancyGrid(*layer->grid(), layer->gridScale(), map_frame_, stamp, grid);
      it->second.publish(grid);
    }
  }
  objects_pub_.publish(toObjectArray(costmap_->objects(), map_frame_, stamp));
  if (markers_pub_.getNumSubscribers() > 0)
  {
    markers_pub_.publish(toMarkers(costmap_->objects(), costmap_->classes(), map_frame_, stamp));
  }
}

}  // namespace swipebot_costmap_layers
