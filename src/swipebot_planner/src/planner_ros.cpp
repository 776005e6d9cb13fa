#include "swipebot_planner/planner_ros.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include <geometry_msgs/Twist.h>
#include <move_base_msgs/MoveBaseActionGoal.h>
#include <ros/package.h>
#include <swipebot_msgs/ObjectFeedback.h>
#include <swipebot_msgs/semantic_classes.h>
#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <visualization_msgs/MarkerArray.h>

namespace swipebot_planner
{
namespace
{
constexpr double kBackOffTurnStep = M_PI / 12.0;  // rad between the turns a refused back-off looks at (backOffTurn)

/** The turn (rad, in (-pi, pi]) from yaw to the bearing of direction. */
double turnTo(const Eigen::Vector2d& direction, double yaw)
{
  return std::remainder(std::atan2(direction.y(), direction.x()) - yaw, 2.0 * M_PI);
}
}  // namespace

std::string NodeParams::validate() const
{
  if (global_frame.empty() || robot_frame.empty())
  {
    return "global_frame and robot_frame must not be empty";
  }
  if (!(control_rate > 0.0) || !(state_rate > 0.0) || !(marker_rate > 0.0))
  {
    return "control_rate, state_rate and marker_rate must be > 0";
  }
  if (!(replan_period > 0.0))
  {
    return "replan_period must be > 0";
  }
  if (!(costmap_timeout > 0.0) || !(odom_timeout > 0.0) || !(currents_timeout > 0.0))
  {
    return "costmap_timeout, odom_timeout and currents_timeout must be > 0";
  }
  if (!(goal_timeout >= 0.0) || !(failure_patience >= 0.0))
  {
    return "goal_timeout and failure_patience must be >= 0";
  }
  if (!(collision_check_distance >= 0.0) || !(shortcut_max_segment >= 0.0) || !(plan_hysteresis >= 0.0))
  {
    return "collision_check_distance, shortcut_max_segment and plan_hysteresis must be >= 0";
  }
  if (!(push_run_up >= 0.0) || !(push_lateral_tolerance > 0.0) || !(push_snap_angle >= 0.0) ||
      !(push_sweep_distance >= 0.0) || !(push_wall_clearance >= 0.0))
  {
    return "push_run_up, push_snap_angle, push_sweep_distance and push_wall_clearance must be >= 0, "
           "push_lateral_tolerance > 0";
  }
  if (!(push_jam_distance > 0.0) || push_max_jams < 0 || push_max_jams_moved < 0 || push_max_line_ups < 0 ||
      !(push_redirect_distance >= 0.0) || !(push_block_distance >= 0.0))
  {
    return "push_jam_distance must be > 0, push_max_jams, push_max_jams_moved, push_max_line_ups, "
           "push_redirect_distance and push_block_distance >= 0";
  }
  if (push_heavy_retries < 0 || restarts < 0)
  {
    return "push_heavy_retries and restarts must be >= 0";
  }
  if (!(push_fragile_clearance >= 0.0) || !(push_fragile_lookahead >= 0.0) || !(push_goal_clearance >= 0.0) ||
      !(back_off_fragile_clearance >= 0.0) || !(back_off_clearance >= 0.0))
  {
    return "push_fragile_clearance, push_fragile_lookahead, push_goal_clearance, back_off_fragile_clearance and "
           "back_off_clearance must be >= 0";
  }
  if (!(contact_turn_clearance >= 0.0))
  {
    return "contact_turn_clearance must be >= 0";
  }
  if (!(back_off_turn_max >= 0.0) || !(back_off_turn_max <= M_PI_2))
  {
    return "back_off_turn_max must be in [0, pi/2]";
  }
  if (!(push_outcome_distance >= 0.0) || !(push_outcome_step > 0.0) || !(push_outcome_frontier_min >= 0.0))
  {
    return "push_outcome_distance and push_outcome_frontier_min must be >= 0, push_outcome_step > 0";
  }
  if (!(push_outcome_recheck >= 0.0))
  {
    return "push_outcome_recheck must be >= 0";
  }
  if (!(push_outcome_soonest >= 0.0))
  {
    return "push_outcome_soonest must be >= 0";
  }
  if (!(push_outcome_tight_step >= 0.0) || !(push_outcome_tight_distance >= 0.0))
  {
    return "push_outcome_tight_step and push_outcome_tight_distance must be >= 0";
  }
  if (!(push_outcome_off_face_angle >= 0.0) || !(push_outcome_off_face_angle < M_PI_2))
  {
    return "push_outcome_off_face_angle must be in [0, pi/2)";
  }
  if (!(push_outcome_other_faces_max_angle > M_PI_2) || !(push_outcome_other_faces_max_angle <= M_PI))
  {
    return "push_outcome_other_faces_max_angle must be in (pi/2, pi]";
  }
  if (!(push_peek_clearance >= 0.0) || !(push_peek_max_distance > 0.0) || !(push_peek_timeout > 0.0))
  {
    return "push_peek_clearance must be >= 0, push_peek_max_distance and push_peek_timeout > 0";
  }
  return "";
}

std::string PlannerConfig::validate() const
{
  for (const std::string& reason : { node.validate(), grid.validate(), astar.validate(), pursuit.validate(),
                                     supervisor.validate(), rotate_recovery.validate(), look_recovery.validate() })
  {
    if (!reason.empty())
    {
      return reason;
    }
  }
  return "";
}

PlannerConfig loadConfig(const ros::NodeHandle& pnh)
{
  PlannerConfig c;
  const auto get = [&pnh](const std::string& name, auto& field) { pnh.param(name, field, field); };
  NodeParams& n = c.node;
  get("global_frame", n.global_frame);
  get("robot_frame", n.robot_frame);
  get("control_rate", n.control_rate);
  get("replan_period", n.replan_period);
  get("state_rate", n.state_rate);
  get("marker_rate", n.marker_rate);
  get("costmap_timeout", n.costmap_timeout);
  get("odom_timeout", n.odom_timeout);
  get("currents_timeout", n.currents_timeout);
  get("goal_timeout", n.goal_timeout);
  get("failure_patience", n.failure_patience);
  get("collision_check_distance", n.collision_check_distance);
  get("shortcut_max_segment", n.shortcut_max_segment);
  get("plan_hysteresis", n.plan_hysteresis);
  get("align_push", n.align_push);
  get("push_run_up", n.push_run_up);
  get("push_lateral_tolerance", n.push_lateral_tolerance);
  get("push_wall_clearance", n.push_wall_clearance);
  get("push_snap_angle", n.push_snap_angle);
  get("push_sweep_distance", n.push_sweep_distance);
  get("push_jam_distance", n.push_jam_distance);
  get("push_max_jams", n.push_max_jams);
  get("push_max_jams_moved", n.push_max_jams_moved);
  get("push_max_line_ups", n.push_max_line_ups);
  get("push_redirect_distance", n.push_redirect_distance);
  get("push_block_distance", n.push_block_distance);
  get("push_heavy_retries", n.push_heavy_retries);
  get("restarts", n.restarts);
  get("push_fragile_clearance", n.push_fragile_clearance);
  get("push_fragile_lookahead", n.push_fragile_lookahead);
  get("push_goal_clearance", n.push_goal_clearance);
  get("back_off_fragile_clearance", n.back_off_fragile_clearance);
  get("back_off_clearance", n.back_off_clearance);
  get("back_off_turn_max", n.back_off_turn_max);
  get("back_off_face_away", n.back_off_face_away);
  get("contact_turn_clearance", n.contact_turn_clearance);
  get("push_outcome_distance", n.push_outcome_distance);
  get("push_outcome_step", n.push_outcome_step);
  get("push_outcome_seen_only", n.push_outcome_seen_only);
  get("push_outcome_unveil", n.push_outcome_unveil);
  get("push_outcome_frontier", n.push_outcome_frontier);
  get("push_outcome_frontier_min", n.push_outcome_frontier_min);
  get("push_outcome_on_sight", n.push_outcome_on_sight);
  get("push_outcome_recheck", n.push_outcome_recheck);
  get("push_outcome_off_face_angle", n.push_outcome_off_face_angle);
  get("push_outcome_other_faces", n.push_outcome_other_faces);
  get("push_outcome_other_faces_max_angle", n.push_outcome_other_faces_max_angle);
  get("push_outcome_soonest", n.push_outcome_soonest);
  get("push_outcome_tight_step", n.push_outcome_tight_step);
  get("push_outcome_tight_distance", n.push_outcome_tight_distance);
  get("push_outcome_other_route", n.push_outcome_other_route);
  get("push_peek", n.push_peek);
  get("push_peek_clearance", n.push_peek_clearance);
  get("push_peek_max_distance", n.push_peek_max_distance);
  get("push_peek_timeout", n.push_peek_timeout);
  SearchGridParams& g = c.grid;
  get("cost_weight", g.cost_weight);
  get("nominal_speed", g.nominal_speed);
  get("robot_radius", g.robot_radius);
  get("footprint_margin", g.footprint_margin);
  get("allow_unknown", g.allow_unknown);
  get("unknown_cost", g.unknown_cost);
  get("allow_push", g.allow_push);
  AStarParams& a = c.astar;
  get("planner_timeout", a.timeout);
  get("start_escape_radius", a.start_escape_radius);
  get("goal_escape_radius", a.goal_escape_radius);
  PurePursuitParams& p = c.pursuit;
  get("max_linear_speed", p.max_linear_speed);
  get("max_angular_speed", p.max_angular_speed);
  get("max_linear_accel", p.max_linear_accel);
  get("max_angular_accel", p.max_angular_accel);
  get("max_lateral_accel", p.max_lateral_accel);
  get("lookahead_min", p.lookahead_min);
  get("lookahead_max", p.lookahead_max);
  get("lookahead_time", p.lookahead_time);
  get("rotate_in_place_angle", p.rotate_in_place_angle);
  get("rotate_gain", p.rotate_gain);
  get("goal_tolerance", p.goal_tolerance);
  get("yaw_tolerance", p.yaw_tolerance);
  get("use_goal_yaw", p.use_goal_yaw);
  get("approach_decel", p.approach_decel);
  get("min_approach_speed", p.min_approach_speed);
  get("push_speed", p.push_speed);
  SupervisorParams& s = c.supervisor;
  get("push_start_distance", s.push_start_distance);
  get("current_ratio", s.current_ratio);
  get("contact_current_ratio", s.contact_current_ratio);
  get("contact_step_current", s.contact_step_current);
  get("contact_step_tau", s.contact_step_tau);
  get("current_hold_time", s.current_hold_time);
  get("current_filter_tau", s.current_filter_tau);
  get("default_current_limit", s.default_current_limit);
  get("progress_timeout", s.progress_timeout);
  get("progress_distance", s.progress_distance);
  get("stuck_timeout", s.stuck_timeout);
  get("oscillation_timeout", s.oscillation_timeout);
  get("oscillation_distance", s.oscillation_distance);
  get("max_recoveries", s.max_recoveries);
  get("recovery_distance", s.recovery_distance);
  get("contact_distance", s.contact_distance);
  get("back_off_distance", s.back_off_distance);
  get("back_off_speed", s.back_off_speed);
  get("back_off_timeout", s.back_off_timeout);
  RotateRecoveryParams& r = c.rotate_recovery;
  get("rotate_recovery", r.enabled);
  get("rotate_recovery_speed", r.speed);
  get("rotate_recovery_angle", r.angle);
  get("rotate_recovery_distance", r.distance);
  LookRecoveryParams& l = c.look_recovery;
  get("look_recovery", l.enabled);
  get("look_recovery_crossing_factor", l.crossing_factor);
  get("look_recovery_view_distance", l.view_distance);
  get("look_recovery_looked_radius", l.looked_radius);
  get("look_recovery_wall_radius", l.wall_radius);
  get("look_recovery_max_looks", l.max_looks);
  get("look_recovery_dwell", l.dwell);
  get("look_recovery_timeout", l.timeout);
  std::string classes_path = ros::package::getPath("swipebot_msgs") + "/config/semantic_classes.yaml";
  get("semantic_classes", classes_path);
  for (const swipebot_msgs::SemanticClass& cls : swipebot_msgs::SemanticClasses::loadFile(classes_path).classes())
  {
    if (cls.fragile)
    {
      c.keep_out[cls.id] = cls.keep_out_m;
    }
  }
  return c;
}

bool fromMsg(const nav_msgs::OccupancyGrid& msg, CostGrid* grid, std::string* reason)
{
  const auto& info = msg.info;
  if (info.width == 0 || info.height == 0 || !(info.resolution > 0.0f))
  {
    *reason = "empty grid or non-positive resolution";
    return false;
  }
  if (msg.data.size() != static_cast<size_t>(info.width) * info.height)
  {
    *reason = "data size " + std::to_string(msg.data.size()) + " != width * height";
    return false;
  }
  if (std::abs(tf2::getYaw(info.origin.orientation)) > 1e-3)
  {
    *reason = "rotated grid origins are not supported";
    return false;
  }
  grid->width = static_cast<int>(info.width);
  grid->height = static_cast<int>(info.height);
  grid->resolution = info.resolution;
  grid->origin_x = info.origin.position.x;
  grid->origin_y = info.origin.position.y;
  grid->cost.resize(msg.data.size());
  for (size_t i = 0; i < msg.data.size(); ++i)
  {
    grid->cost[i] = costFromOccupancy(msg.data[i]);
  }
  return true;
}

MovableObject fromMsg(const swipebot_msgs::SemanticObject& msg)
{
  MovableObject o;
  o.id = msg.id;
  o.push_cost = msg.push_cost;
  for (const auto& p : msg.footprint.points)
  {
    o.footprint.emplace_back(p.x, p.y);
  }
  if (o.footprint.empty())
  {
    o.footprint.emplace_back(msg.centroid.x, msg.centroid.y);
  }
  return o;
}

nav_msgs::Path toMsg(const Path& path, const std::string& frame, const ros::Time& stamp)
{
  nav_msgs::Path msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  for (size_t i = 0; i < path.size(); ++i)
  {
    geometry_msgs::PoseStamped pose;
    pose.header = msg.header;
    pose.pose.position.x = path[i].x();
    pose.pose.position.y = path[i].y();
    const Eigen::Vector2d d =
        i + 1 < path.size() ? path[i + 1] - path[i] : (i > 0 ? path[i] - path[i - 1] : Eigen::Vector2d(1, 0));
    tf2::Quaternion q;
    q.setRPY(0.0, 0.0, std::atan2(d.y(), d.x()));
    pose.pose.orientation = tf2::toMsg(q);
    msg.poses.push_back(pose);
  }
  return msg;
}

PlannerRos::PlannerRos(ros::NodeHandle nh, const PlannerConfig& config)
  : config_(config),
    nh_(nh),
    tf_listener_(tf_buffer_),
    planner_(config.astar),
    approach_planner_(config.astar),
    outcome_planner_(config.astar),
    line_ups_(config.node.push_max_line_ups, config.node.push_jam_distance),
    jams_(config.node.push_jam_distance, config.node.push_max_jams, config.node.push_max_jams_moved),
    pursuit_(config.pursuit),
    supervisor_(config.supervisor),
    rotate_recovery_(config.rotate_recovery),
    heavy_verdicts_(config.node.push_heavy_retries)
{
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  plan_pub_ = nh_.advertise<nav_msgs::Path>("plan", 1, true);
  state_pub_ = nh_.advertise<swipebot_msgs::NavigationState>("planner/state", 5, true);
  marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("planner/markers", 1);
  feedback_pub_ = nh_.advertise<swipebot_msgs::ObjectFeedback>("costmap/object_feedback", 10);
  action_goal_pub_ = nh_.advertise<move_base_msgs::MoveBaseActionGoal>("move_base/goal", 1);
  costmap_sub_ = nh_.subscribe("costmap/combined", 1, &PlannerRos::costmapCallback, this);
  if (config_.look_recovery.enabled && config_.look_recovery.wall_radius >= 0.0)
  {
    background_sub_ = nh_.subscribe("costmap/background", 1, &PlannerRos::backgroundCallback, this);
  }
  objects_sub_ = nh_.subscribe("costmap/objects", 1, &PlannerRos::objectsCallback, this);
  odom_sub_ = nh_.subscribe("odom", 5, &PlannerRos::odomCallback, this);
  currents_sub_ = nh_.subscribe("wheel_currents", 5, &PlannerRos::currentsCallback, this);
  simple_goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &PlannerRos::simpleGoalCallback, this);
  server_ = std::make_unique<ActionServer>(nh_, "move_base", false);
  server_->registerGoalCallback([this] { goalCallback(); });
  server_->registerPreemptCallback([this] { preemptCallback(); });
  server_->start();
  timer_ = nh_.createTimer(ros::Duration(1.0 / config_.node.control_rate), &PlannerRos::controlCallback, this);
  publishState(ros::Time::now(), true);
}

void PlannerRos::costmapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg)
{
  if (!msg->header.frame_id.empty() && msg->header.frame_id != config_.node.global_frame)
  {
    ROS_WARN_THROTTLE(5.0, "planner: ignoring costmap in frame '%s' (expected '%s')", msg->header.frame_id.c_str(),
                      config_.node.global_frame.c_str());
    return;
  }
  CostGrid grid;
  std::string reason;
  if (!fromMsg(*msg, &grid, &reason))
  {
    ROS_ERROR_THROTTLE(5.0, "planner: bad costmap: %s", reason.c_str());
    return;
  }
  costs_ = std::move(grid);
  last_costmap_ = ros::Time::now();
  grid_dirty_ = true;
}

void PlannerRos::backgroundCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg)
{
  CostGrid grid;
  std::string reason;
  if (!msg->header.frame_id.empty() && msg->header.frame_id != config_.node.global_frame)
  {
    reason = "frame '" + msg->header.frame_id + "', expected '" + config_.node.global_frame + "'";
  }
  if (!reason.empty() || !fromMsg(*msg, &grid, &reason))
  {
    ROS_ERROR_THROTTLE(5.0, "planner: ignoring the background grid (the look recovery takes no wall as seen): %s",
                       reason.c_str());
    background_.reset();
    return;
  }
  background_ = std::move(grid);
}

void PlannerRos::objectsCallback(const swipebot_msgs::SemanticObjectArray::ConstPtr& msg)
{
  objects_ = msg->objects;
  // The costmap now knows an object we found too heavy: stop blocking it ourselves.
  for (const auto& o : objects_)
  {
    if (o.state != swipebot_msgs::SemanticObject::STATE_MOVABLE)
    {
      heavy_.erase(o.id);
    }
  }
  grid_dirty_ = true;
}

void PlannerRos::odomCallback(const nav_msgs::Odometry::ConstPtr& msg)
{
  odom_ = *msg;
  last_odom_ = ros::Time::now();
}

void PlannerRos::currentsCallback(const swipebot_msgs::WheelCurrents::ConstPtr& msg)
{
  currents_ = *msg;
  last_currents_ = ros::Time::now();
}

void PlannerRos::simpleGoalCallback(const geometry_msgs::PoseStamped::ConstPtr& msg)
{
  // As move_base does: a simple goal becomes an action goal of our own server.
  move_base_msgs::MoveBaseActionGoal action_goal;
  action_goal.header.stamp = ros::Time::now();
  action_goal.goal.target_pose = *msg;
  action_goal_pub_.publish(action_goal);
}

void PlannerRos::goalCallback()
{
  const auto goal = server_->acceptNewGoal();
  geometry_msgs::PoseStamped target = goal->target_pose;
  if (target.header.frame_id.empty())
  {
    target.header.frame_id = config_.node.global_frame;
  }
  if (target.header.frame_id != config_.node.global_frame)
  {
    try
    {
      target = tf_buffer_.transform(target, config_.node.global_frame, ros::Duration(0.2));
    }
    catch (const tf2::TransformException& e)
    {
      has_goal_ = true;
      finish(false, std::string("goal frame: ") + e.what());
      return;
    }
  }
  goal_ = target;
  has_goal_ = true;
  goal_start_ = ros::Time::now();
  forgetGoalMemory();
  heavy_verdicts_.reset();
  doubtful_.clear();
  fragile_stops_.clear();
  restarts_ = 0;
  ROS_INFO("planner: new goal (%.2f, %.2f) in %s", goal_.pose.position.x, goal_.pose.position.y,
           goal_.header.frame_id.c_str());
}

void PlannerRos::forgetGoalMemory()
{
  decision_ = Decision();
  decision_.mode = Mode::kReplanning;
  failing_since_ = ros::Time();
  path_.clear();
  pursuit_.reset();
  supervisor_.reset();
  rotate_recovery_.reset();
  planner_.invalidate();
  push_dirs_.clear();
  onto_goal_.clear();
  set_aside_.clear();
  way_opens_.clear();
  outcome_released_.clear();
  released_at_.clear();
  blind_.clear();
  other_route_ = 0;
  latched_since_.clear();
  line_ups_.reset();
  lined_up_.clear();
  jams_.reset();
  peek_.reset();
  peeked_.clear();
  look_.reset();
  looked_at_.clear();
  grid_dirty_ = true;
  force_replan_ = true;
  last_failure_.clear();
}

void PlannerRos::preemptCallback()
{
  if (server_->isActive())
  {
    server_->setPreempted(move_base_msgs::MoveBaseResult(), "preempted");
  }
  has_goal_ = false;
  idle_mode_ = Mode::kIdle;
  path_.clear();
  stopRobot();
  publishState(ros::Time::now(), true);
}

void PlannerRos::finish(bool success, const std::string& text)
{
  if (server_->isActive())
  {
    if (success)
    {
      server_->setSucceeded(move_base_msgs::MoveBaseResult(), text);
    }
    else
    {
      server_->setAborted(move_base_msgs::MoveBaseResult(), text);
    }
  }
  idle_mode_ = success ? Mode::kSucceeded : Mode::kFailed;
  if (!success)
  {
    last_failure_ = text;
    ROS_WARN("planner: goal aborted: %s", text.c_str());
  }
  else
  {
    ROS_INFO("planner: goal reached");
  }
  has_goal_ = false;
  path_.clear();
  stopRobot();
}

void PlannerRos::stopRobot()
{
  pursuit_.reset();
  publishCommand(Velocity2D());
}

void PlannerRos::publishCommand(const Velocity2D& cmd)
{
  geometry_msgs::Twist twist;
  twist.linear.x = cmd.linear;
  twist.angular.z = cmd.angular;
  cmd_pub_.publish(twist);
  moving_ = cmd.linear != 0.0 || cmd.angular != 0.0;
  last_cmd_ = cmd;
}

std::string PlannerRos::staleInputs(const ros::Time& now) const
{
  std::string stale;
  const auto check = [&](const ros::Time& last, double timeout, const char* name)
  {
    if (last.isZero() || (now - last).toSec() > timeout)
    {
      stale += stale.empty() ? name : std::string(", ") + name;
    }
  };
  check(last_costmap_, config_.node.costmap_timeout, "/costmap/combined");
  check(last_odom_, config_.node.odom_timeout, "/odom");
  check(last_currents_, config_.node.currents_timeout, "/wheel_currents");
  return stale;
}

void PlannerRos::rebuildGrid()
{
  std::vector<MovableObject> movable, blocked, heavy;
  for (const auto& o : objects_)
  {
    // A withdrawn verdict makes the object movable again before the costmap has heard of it.
    const bool withdrawn = o.state == swipebot_msgs::SemanticObject::STATE_TOO_HEAVY && heavy_verdicts_.withdrawn(o.id);
    if (set_aside_.count(o.id) != 0)
    {
      blocked.push_back(fromMsg(o));  // no push opens a way past it: the plan goes round it
    }
    else if ((o.state == swipebot_msgs::SemanticObject::STATE_MOVABLE && heavy_.count(o.id) == 0) || withdrawn)
    {
      movable.push_back(fromMsg(o));
    }
    else if (o.state == swipebot_msgs::SemanticObject::STATE_TOO_HEAVY)
    {
      heavy.push_back(fromMsg(o));
    }
    else if (o.state != swipebot_msgs::SemanticObject::STATE_MOVABLE)
    {
      blocked.push_back(fromMsg(o));
      // A fragile object's keep-out is blocked as such, not only as lethal cells: inside a pushed object's zone
      // the lethal cells near its footprint pass for its own (random:174: the rim grazed a vase while pushing).
      const auto keep_out = config_.keep_out.find(o.class_id);
      if (o.state == swipebot_msgs::SemanticObject::STATE_FRAGILE && keep_out != config_.keep_out.end())
      {
        blocked.back().keep_out = keep_out->second;
      }
    }
  }
  for (const auto& [id, o] : heavy_)
  {
    heavy.push_back(o);
  }
  SearchGrid next = buildSearchGrid(*costs_, movable, blocked, config_.grid, heavy);
  // The look-ahead's world: with push_outcome_seen_only a way through space no sensor has looked at is none (random:62:
  // the way round a pushed box left the corridor through the wall behind the robot, which the LIDAR had not seen).
  SearchGridParams look_ahead = config_.grid;
  look_ahead.allow_unknown = look_ahead.allow_unknown && !config_.node.push_outcome_seen_only;
  world_ = PlanningWorld{ *costs_, look_ahead, std::move(movable), std::move(blocked), std::move(heavy) };
  // An unchanged world keeps the grid's version, so the planner answers replans from its previous search.
  const bool same = have_grid_ && next.width == grid_.width && next.height == grid_.height &&
                    next.resolution == grid_.resolution && next.origin_x == grid_.origin_x &&
                    next.origin_y == grid_.origin_y && next.factor == grid_.factor && next.zone == grid_.zone &&
                    next.zone_charge == grid_.zone_charge && next.zone_object == grid_.zone_object &&
                    next.raw_cost == grid_.raw_cost;
  if (!same)
  {
    grid_ = std::move(next);
  }
  have_grid_ = true;
  grid_dirty_ = false;
  // Replan at once when the new costs cut the path we follow.
  if (!path_.empty() && !std::isfinite(pathCost(grid_, path_)))
  {
    force_replan_ = true;
  }
}

bool PlannerRos::lookupPose(Pose2D* pose)
{
  try
  {
    const auto tf = tf_buffer_.lookupTransform(config_.node.global_frame, config_.node.robot_frame, ros::Time(0));
    pose->x = tf.transform.translation.x;
    pose->y = tf.transform.translation.y;
    pose->yaw = tf2::getYaw(tf.transform.rotation);
    return true;
  }
  catch (const tf2::TransformException& e)
  {
    ROS_WARN_THROTTLE(2.0, "planner: no pose %s -> %s: %s", config_.node.global_frame.c_str(),
                      config_.node.robot_frame.c_str(), e.what());
    return false;
  }
}

PlanStatus PlannerRos::planPath(AStarPlanner* planner, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                Path* path)
{
  return planPath(planner, grid_, start, goal, path);
}

PlanStatus PlannerRos::planPath(AStarPlanner* planner, const SearchGrid& grid, const Eigen::Vector2d& start,
                                const Eigen::Vector2d& goal, Path* path)
{
  const PlanResult result = planner->plan(grid, start, goal, [] { return !ros::ok(); });
  if (result.status != PlanStatus::kSuccess)
  {
    return result.status;
  }
  Path raw = cellsToPath(grid, result.cells);
  if (result.start_escaped)
  {
    raw.insert(raw.begin(), start);
  }
  else if (!raw.empty())
  {
    raw.front() = start;  // from the robot itself, not its cell centre
  }
  if (!result.goal_escaped && !raw.empty())
  {
    raw.back() = goal;
  }
  *path = shortcutPath(grid, raw, config_.node.shortcut_max_segment);
  if (!std::isfinite(pathCost(grid, *path)))
  {
    *path = raw;  // the exact start/goal points made a shortcut segment leave free space
  }
  return PlanStatus::kSuccess;
}

bool PlannerRos::replan(const Pose2D& pose, const ros::Time& now)
{
  last_plan_time_ = now;
  force_replan_ = false;
  const Eigen::Vector2d start(pose.x, pose.y), goal(goal_.pose.position.x, goal_.pose.position.y);
  Path fresh;
  last_status_ = planPath(&planner_, start, goal, &fresh);
  if (last_status_ != PlanStatus::kSuccess)
  {
    route_.clear();
    return false;
  }
  failing_since_ = ros::Time();
  route_ = chooseRoute(start, std::move(fresh));
  path_ = route_;
  lining_up_ = 0;
  if (config_.node.align_push)
  {
    const size_t set_aside = set_aside_.size();
    const uint32_t trial = other_route_;
    alignPush(start);
    if (trial != 0 && other_route_ == trial)
    {
      // The plan round the object set aside on trial (push_outcome_other_route) brought no look-ahead of the next
      // push that opens a way: the object is pushed as planned after all.
      ROS_INFO("planner: the way round object %u was not found open: pushing it as planned", trial);
      endOtherRoute();
    }
    if (set_aside_.size() != set_aside)  // no push of the next object opens a way past it: plan round it
    {
      rebuildGrid();
      return replan(pose, now);
    }
  }
  pursuit_.setPath(path_);
  plan_pub_.publish(toMsg(path_, config_.node.global_frame, now));
  return true;
}

Path PlannerRos::chooseRoute(const Eigen::Vector2d& start, Path fresh) const
{
  // Two routes of nearly the same cost (round an object, or through it) swap places with the costmap's noise and
  // with the robot's every move near the object: turned one way and then the other, it follows neither (random:53
  // turned on the spot for 20 s). The route being followed stays while it is open and not clearly dearer. A path
  // cleared for a fresh start (new goal, jam, back-off) takes the fresh plan.
  return path_.empty() ? fresh : keepRoute(grid_, route_, fresh, start, config_.node.plan_hysteresis);
}

double PlannerRos::latchedFor(uint32_t id, const ros::Time& now) const
{
  const auto latched = latched_since_.find(id);
  return latched == latched_since_.end() ? -1.0 : (now - latched->second.since).toSec();
}

std::vector<std::vector<Eigen::Vector2d>> PlannerRos::otherFootprints(uint32_t id) const
{
  std::vector<std::vector<Eigen::Vector2d>> others;
  for (const auto& o : objects_)
  {
    if (o.id != id)
    {
      others.push_back(fromMsg(o).footprint);
    }
  }
  return others;
}

std::string PlannerRos::fragileAhead(const swipebot_msgs::SemanticObject& object, const Eigen::Vector2d& heading) const
{
  const NodeParams& n = config_.node;
  if (!(n.push_fragile_lookahead > 0.0))
  {
    return "";
  }
  std::vector<std::vector<Eigen::Vector2d>> fragile, others;
  std::vector<uint32_t> ids, other_ids;
  for (const auto& o : objects_)
  {
    if (o.id == object.id)
    {
      continue;
    }
    const bool is_fragile = o.state == swipebot_msgs::SemanticObject::STATE_FRAGILE;
    (is_fragile ? fragile : others).push_back(fromMsg(o).footprint);
    (is_fragile ? ids : other_ids).push_back(o.id);
  }
  // An object standing within the clearance of a fragile one is driven into it when the pushed object runs into it
  // (random:121: a trolley pushed 1.5 m into a trash can 0.13 m from a vase moved the vase 0.17 m): it is kept away
  // from like the fragile object itself.
  const size_t fragile_count = fragile.size();
  for (const size_t i : besideFragile(others, fragile, n.push_fragile_clearance))
  {
    fragile.push_back(others[i]);
    ids.push_back(other_ids[i]);
  }
  const std::vector<Eigen::Vector2d> footprint = fromMsg(object).footprint;
  const int hit = sweepApproaches(footprint, heading, n.push_fragile_lookahead, fragile, n.push_fragile_clearance);
  if (hit < 0)
  {
    return "";
  }
  char text[192];
  std::snprintf(text, sizeof(text), "object %u pushed (%.2f, %.2f) would come within %.2f m of %s %u (%.2f m away)",
                object.id, heading.x(), heading.y(), n.push_fragile_clearance,
                static_cast<size_t>(hit) < fragile_count ? "fragile object" : "object beside a fragile one",
                ids[static_cast<size_t>(hit)], footprintGap(footprint, fragile[static_cast<size_t>(hit)]));
  return text;
}

bool PlannerRos::heldByObstacle(const swipebot_msgs::SemanticObject& object, const Eigen::Vector2d& heading) const
{
  return pushBlocked(grid_, fromMsg(object).footprint, heading, config_.node.push_block_distance,
                     config_.grid.footprint_margin, otherFootprints(object.id));
}

const swipebot_msgs::SemanticObject* PlannerRos::findObject(uint32_t id) const
{
  const auto it = std::find_if(objects_.begin(), objects_.end(),
                               [id](const swipebot_msgs::SemanticObject& o) { return id != 0 && o.id == id; });
  return it == objects_.end() ? nullptr : &*it;
}

PrePush PlannerRos::prePushFor(const MovableObject& movable, const Eigen::Vector2d& direction) const
{
  const NodeParams& n = config_.node;
  return prePushPose(grid_, pushLine(movable.footprint, direction), config_.grid.robot_radius, n.push_run_up,
                     n.push_wall_clearance);
}

bool PlannerRos::approachPrePush(const Eigen::Vector2d& robot, const PrePush& pre, Path* path, PlanStatus* status)
{
  *status = pre.free ? planPath(&approach_planner_, robot, pre.run_up, path) : PlanStatus::kGoalOccupied;
  return *status == PlanStatus::kSuccess && (path->back() - pre.run_up).norm() <= 1e-6;
}

SearchGrid PlannerRos::peekGrid() const
{
  SearchGridParams params = world_.params;
  params.allow_push = false;  // every movable object blocked, as the lethal baseline sees it: a way that pushes nothing
  // ... grown by footprint_margin: blocked with the robot's radius only, a way hugs its corners, and the pursuit cuts
  // them (a zone's push cost keeps the planner's own ways off).
  std::vector<MovableObject> movable = world_.movable;
  for (MovableObject& object : movable)
  {
    object.footprint = grownFootprint(object.footprint, config_.grid.footprint_margin);
  }
  return buildSearchGrid(world_.costs, movable, world_.blocked, params, world_.heavy);
}

bool PlannerRos::peekPath(const SearchGrid& grid, const Eigen::Vector2d& robot, const Eigen::Vector2d& from, Path* path,
                          double* length)
{
  approach_planner_.invalidate();  // its cached search is of grid_ (and this grid is gone after the call)
  const PlanStatus status = planPath(&approach_planner_, grid, robot, from, path);
  approach_planner_.invalidate();
  if (status != PlanStatus::kSuccess || path->empty() || (path->back() - from).norm() > config_.pursuit.goal_tolerance)
  {
    return false;
  }
  *length = 0.0;
  for (size_t k = 1; k < path->size(); ++k)
  {
    *length += ((*path)[k] - (*path)[k - 1]).norm();
  }
  return *length <= config_.node.push_peek_max_distance;
}

bool PlannerRos::startPeek(uint32_t id, const MovableObject& movable, const Eigen::Vector2d& direction,
                           const Eigen::Vector2d& robot)
{
  const NodeParams& n = config_.node;
  const Eigen::Vector2d goal(goal_.pose.position.x, goal_.pose.position.y);
  if (!n.push_peek || peeked_.count(id) != 0 || decision_.mode == Mode::kPushing || !world_.unseen(goal))
  {
    return false;
  }
  // From behind, the object hides what its push drives it into: the gap it jams in (random:62, 97: a light box pushed
  // along the plan, the goal unseen, into the only gap between a heavy object and the wall), a vase (random:93). From
  // beside its front face the camera sees along the push, and the look-ahead and the fragile check have it.
  peeked_.insert(id);  // looked past once per goal, whether or not a place is found
  const PeekViews views =
      peekViews(movable.footprint, direction, config_.grid.robot_radius, n.push_peek_clearance, 1.0);
  const SearchGrid grid = peekGrid();
  Path best;
  double best_length = 0.0;
  for (size_t k = 0; k < views.from.size() && best.empty(); ++k)  // the nearest pair with a place to get to
  {
    for (const Eigen::Vector2d& from : views.from[k])
    {
      Path path;
      double length = 0.0;
      if (peekPath(grid, robot, from, &path, &length) && (best.empty() || length < best_length))
      {
        best = std::move(path);
        best_length = length;
      }
    }
  }
  if (best.empty())
  {
    ROS_INFO("planner: the goal is in unseen space and no place beside object %u to look past it from", id);
    return false;
  }
  peek_ = Peek{ id, best.back(), views.look, ros::Time::now() };
  ROS_INFO("planner: the goal is in unseen space: looking past object %u from (%.2f, %.2f) before pushing it", id,
           peek_->from.x(), peek_->from.y());
  path_ = std::move(best);
  return true;
}

bool PlannerRos::continuePeek(const Eigen::Vector2d& robot)
{
  // On until the robot has looked (the goal coming into view says nothing of the cells the push would sweep).
  Path path;
  if ((ros::Time::now() - peek_->since).toSec() > config_.node.push_peek_timeout)
  {
    endPeek("push_peek_timeout");
  }
  else if (double length = 0.0; !peekPath(peekGrid(), robot, peek_->from, &path, &length))
  {
    endPeek("no push-free way there any more");
  }
  else
  {
    path_ = std::move(path);
    return true;
  }
  return false;
}

bool PlannerRos::startLook(const Eigen::Vector2d& robot)
{
  const LookRecoveryParams& p = config_.look_recovery;
  if (!p.enabled || static_cast<int>(looked_at_.size()) >= p.max_looks)
  {
    return false;
  }
  const Eigen::Vector2d goal(goal_.pose.position.x, goal_.pose.position.y);
  // The planner's own grid parameters: world_'s are the look-ahead's, whose unknown cells are blocked
  // (push_outcome_seen_only), and a goal in unseen space would be "in an obstacle" to the relaxed search.
  PlanningWorld world = world_;
  world.params = config_.grid;
  if (background_ && !background_->sameGeometry(world.costs))
  {
    ROS_WARN("planner: the background grid (%dx%d) is not on the costmap's geometry (%dx%d): no wall taken as seen",
             background_->width, background_->height, world.costs.width, world.costs.height);
  }
  const SearchGrid relaxed = relaxedGrid(world, looked_at_, p, background_ ? &*background_ : nullptr);
  Path way;
  approach_planner_.invalidate();  // its cached search is of grid_
  const PlanStatus status = planPath(&approach_planner_, relaxed, robot, goal, &way);
  approach_planner_.invalidate();
  ObstacleView view;
  if (status != PlanStatus::kSuccess || !obstacleView(world, relaxed, way, p, &view))
  {
    ROS_INFO("planner: no obstacle on a way to the goal left to look at (%zu looked at; relaxed search: %s)",
             looked_at_.size(), status == PlanStatus::kSuccess ? "no lethal cell on it" : toString(status));
    return false;
  }
  look_ = Look{ view.look, view.from, ros::Time::now(), ros::Time() };
  last_failure_ = std::string(toString(last_status_)) + ": looking at what closes the way";
  ROS_WARN("planner: %s: the obstacle at (%.2f, %.2f), from (%.2f, %.2f) (look %zu of at most %d)",
           toString(last_status_), view.look.x(), view.look.y(), view.from.x(), view.from.y(), looked_at_.size() + 1,
           p.max_looks);
  return continueLook(robot);
}

bool PlannerRos::continueLook(const Eigen::Vector2d& robot)
{
  if ((ros::Time::now() - look_->since).toSec() > config_.look_recovery.timeout)
  {
    endLook("look_recovery_timeout");
    return false;
  }
  Path path{ robot, look_->from };
  if ((robot - look_->from).norm() > config_.pursuit.goal_tolerance &&
      (planPath(&approach_planner_, robot, look_->from, &path) != PlanStatus::kSuccess ||
       (path.back() - look_->from).norm() > config_.pursuit.goal_tolerance))
  {
    endLook("no way there any more");
    return false;
  }
  path_ = std::move(path);
  pursuit_.setPath(path_);
  plan_pub_.publish(toMsg(path_, config_.node.global_frame, ros::Time::now()));
  return true;
}

void PlannerRos::endLook(const char* how)
{
  ROS_INFO("planner: looked at the obstacle at (%.2f, %.2f) (%s)", look_->look.x(), look_->look.y(), how);
  looked_at_.push_back(look_->look);
  look_.reset();
  force_replan_ = true;
  failing_since_ = ros::Time();  // the failure patience anew: the costmap takes in what the camera saw
}

double PlannerRos::turnInPlace(double error) const
{
  const PurePursuitParams& p = config_.pursuit;
  return std::clamp(p.rotate_gain * error, -p.max_angular_speed, p.max_angular_speed);
}

void PlannerRos::endPeek(const char* how)
{
  ROS_INFO("planner: looked past object %u (%s)", peek_->id, how);
  peek_.reset();
  force_replan_ = true;
}

void PlannerRos::alignPush(const Eigen::Vector2d& robot)
{
  const double radius = config_.grid.robot_radius;
  const NodeParams& n = config_.node;
  if (peek_ && continuePeek(robot))
  {
    return;
  }
  const uint32_t id = nextPushTarget(grid_, path_, radius).object_id;
  const swipebot_msgs::SemanticObject* object = findObject(id);
  if (!object)
  {
    return;
  }
  const MovableObject movable = fromMsg(*object);
  // An object the way round the one set aside on trial pushes (push_outcome_other_route) is looked at again even when
  // its push was decided before (then while the goal was unseen, as planned).
  const bool again = other_route_ != 0 && push_dirs_.count(id) != 0;
  if (push_dirs_.count(id) == 0 || again)
  {
    Eigen::Vector2d direction;
    bool decided;
    if (again)
    {
      direction = push_dirs_[id];
      decided = pushOpensWay(id, robot, &direction);
    }
    else
    {
      decided = pushDirection(grid_, path_, id, movable.footprint, n.push_snap_angle, &direction, n.push_sweep_distance,
                              config_.grid.footprint_margin, jams_.jammed(id)) &&
                !startPeek(id, movable, direction, robot) && pushOpensWay(id, robot, &direction);
    }
    if (!decided)
    {
      return;
    }
    push_dirs_[id] = direction;
    const auto latched = latched_since_.find(id);
    if (latched == latched_since_.end() || latched->second.direction.dot(direction) <= kCos45)
    {
      latched_since_[id] = { direction, ros::Time::now() };
    }
    ROS_INFO("planner: lining up behind object %u, push direction (%.2f, %.2f)", id, direction.x(), direction.y());
  }
  PrePush pre = prePushFor(movable, push_dirs_[id]);
  if (!pre.free && lined_up_.count(id) == 0 && decision_.mode != Mode::kPushing)
  {
    // Nowhere to stand behind that face (a wall or another object right behind it): push onto another face whose
    // pre-push pose is free, if one within 90 degrees of the crossing is left; that way is avoided from now on.
    std::vector<Eigen::Vector2d> excluded = jams_.jammed(id);
    excluded.push_back(push_dirs_[id]);
    Eigen::Vector2d other;
    if (pushDirection(grid_, path_, id, movable.footprint, n.push_snap_angle, &other, n.push_sweep_distance,
                      config_.grid.footprint_margin, excluded) &&
        other.dot(push_dirs_[id]) <= kCos45)
    {
      const PrePush alternative = prePushFor(movable, other);
      if (alternative.free)
      {
        ROS_INFO("planner: nowhere to stand behind object %u at (%.2f, %.2f), push direction (%.2f, %.2f) instead", id,
                 pre.run_up.x(), pre.run_up.y(), other.x(), other.y());
        jams_.avoid(id, push_dirs_[id]);
        push_dirs_[id] = other;
        latched_since_[id] = { other, ros::Time::now() };
        pre = alternative;
      }
    }
  }
  const PushLine& line = pre.line;
  const Eigen::Vector2d& d = line.direction;
  const Eigen::Vector2d normal(-d.y(), d.x());
  const Eigen::Vector2d& centre = pre.centre;
  const Eigen::Vector2d& run_up = pre.run_up;
  const Eigen::Vector2d through = centre + d * (line.front + radius);  // robot centre past the rear face
  Path rest(path_.begin() + static_cast<std::ptrdiff_t>(std::min(zoneExitIndex(grid_, path_, id), path_.size() - 1)),
            path_.end());
  const double along = (robot - centre).dot(d);
  const double lateral = std::abs((robot - centre).dot(normal));
  // Hysteresis: once lined up, centroid noise of up to twice the tolerance does not send the robot back.
  const double tolerance = n.push_lateral_tolerance * (lined_up_.count(id) ? 2.0 : 1.0);
  Path aligned;
  if (lateral <= tolerance && along >= (run_up - centre).dot(d) - 0.05)
  {
    aligned = { robot };  // lined up: push on through the (current) centroid
    lined_up_.insert(id);
  }
  else
  {
    lined_up_.erase(id);
    PlanStatus status;
    if (!approachPrePush(robot, pre, &aligned, &status))
    {
      ROS_WARN_THROTTLE(2.0, "planner: cannot line up behind object %u at (%.2f, %.2f) (%s), pushing along the plan",
                        id, run_up.x(), run_up.y(), toString(status));
      return;
    }
  }
  aligned.push_back(through);
  aligned.insert(aligned.end(), rest.begin(), rest.end());
  path_ = std::move(aligned);
  lining_up_ = id;
}

PlanningWorld PlannerRos::lookAheadWorld(const Eigen::Vector2d& robot, const Eigen::Vector2d& goal) const
{
  return config_.node.push_outcome_unveil ? world_.unveiled(robot, &goal, config_.astar.goal_escape_radius) : world_;
}

bool PlannerRos::pushOpensWay(uint32_t id, const Eigen::Vector2d& robot, Eigen::Vector2d* direction, bool keep_open)
{
  const NodeParams& n = config_.node;
  if (!(n.push_outcome_distance > 0.0) || outcome_released_.count(id) != 0 || !world_.find(id))
  {
    return true;
  }
  const Eigen::Vector2d goal(goal_.pose.position.x, goal_.pose.position.y);
  // What the objects hide is not known to be blocked (the goal is often behind the one to be pushed): the look-ahead
  // sees their shadows free, the rest of the unseen space blocked (push_outcome_seen_only).
  PlanningWorld view = lookAheadWorld(robot, goal);
  Eigen::Vector2d target = goal;  // what the look-ahead asks a way to
  const bool unseen_goal = n.push_outcome_seen_only && view.unseen(goal);
  if (unseen_goal)
  {
    // No way through seen space reaches the goal yet. With push_outcome_frontier the look-ahead asks instead for a way
    // to where the plan leaves the seen space (what tracked objects hide counted as seen): a push that drives the
    // object into the narrowing the plan runs through leaves none (random:62 and 100: a light box pushed along the
    // plan, the goal hidden, into the only gap, where it jammed). Else the object is pushed as planned.
    if (n.push_outcome_frontier)
    {
      view = world_.unveiled(robot);
    }
    if (!n.push_outcome_frontier || !lastSeenOnPath(view, path_, zoneExitIndex(grid_, path_, id), grid_.resolution,
                                                    n.push_outcome_frontier_min, &target))
    {
      ROS_INFO("planner: the goal is in unseen space: pushing object %u as planned (looked at again at its next push)",
               id);
      blind_.insert(id);
      return true;  // not released
    }
    ROS_INFO(
        "planner: the goal is in unseen space: looking ahead past object %u to (%.2f, %.2f), where the plan "
        "leaves the seen space",
        id, target.x(), target.y());
  }
  const ros::WallTime started = ros::WallTime::now();
  PushOutcomeParams params;
  params.step = n.push_outcome_step;
  params.max_distance = n.push_outcome_distance;
  params.margin = config_.grid.footprint_margin;
  // A way to where the plan leaves the seen space counts only if it pushes nothing else: through another object
  // almost every push would open one (random:62: a trash can beside a vase, which is never pushed there).
  params.alone = unseen_goal;
  const std::vector<Eigen::Vector2d>& footprint = world_.find(id)->footprint;
  const std::vector<Eigen::Vector2d> jammed = jams_.jammed(id);
  std::vector<Eigen::Vector2d> excluded = jammed, faces, looked;
  std::string tried;
  // The object as the costmap last published it (objects_ does not change during this call), and as the planner
  // prices it: for its centroid, the stand checks behind it and the directions off its faces.
  const swipebot_msgs::SemanticObject* object = findObject(id);
  const std::optional<MovableObject> movable = object ? std::optional<MovableObject>(fromMsg(*object)) : std::nullopt;
  // The pushes are looked at in the order they line up with the plan, so the first to open a way is mostly along the
  // corridor, driving the object on into what the robot cannot see. One that opens a way only after more than
  // push_outcome_soonest m is weighed against the pushes looked at after it (a short one sideways; random:97 in
  // session 31: a box pushed along the gap opened one after 0.75 m, onto another face after 0.25 m), each looked at
  // only as far as it would open one sooner, and only where the robot can stand behind it (there it could not).
  struct Soonest
  {
    Eigen::Vector2d direction;
    std::string how;
    double clears_at;
  };
  std::optional<Soonest> soonest;
  const Eigen::Vector2d first = *direction;
  // The push along candidate is the push: it opens a way after clears_at m.
  const auto take = [&](const Eigen::Vector2d& candidate, const std::string& how, double clears_at)
  {
    if (object)
    {
      way_opens_[id] = { Eigen::Vector2d(object->centroid.x, object->centroid.y), candidate, clears_at, target,
                         unseen_goal };
    }
    const double ms = (ros::WallTime::now() - started).toSec() * 1e3;
    if (soonest)
    {
      ROS_INFO(
          "planner: pushing object %u %s: the soonest a way opens is pushing it (%.2f, %.2f)%s (after %.2f m; "
          "%.0f ms)",
          id, tried.c_str(), candidate.x(), candidate.y(), how.c_str(), clears_at, ms);
    }
    else if (!tried.empty())
    {
      ROS_INFO(
          "planner: pushing object %u %s leaves no way past it; pushing it (%.2f, %.2f)%s instead (a way opens after "
          "%.2f m; %.0f ms)",
          id, tried.c_str(), candidate.x(), candidate.y(), how.c_str(), clears_at, ms);
    }
    if (candidate != first)
    {
      jams_.avoid(id, first);
      *direction = candidate;
    }
    otherRouteFound(id, "a push of it opens a way");
  };
  // Whether a push along candidate opens a way (soon enough); if so it is the push (the first way looked at is
  // avoided).
  const auto opens = [&](const Eigen::Vector2d& candidate, const char* how)
  {
    looked.push_back(candidate);
    PushOutcomeParams looking = params;
    if (soonest)
    {
      looking.max_distance = soonest->clears_at - 0.5 * params.step;  // only a way that opens sooner counts
    }
    const PushOutcome outcome = pushOutcome(view, id, candidate, robot, target, &outcome_planner_, looking);
    // Weighed against a push that opens a way later, a sooner one counts only where the robot can stand behind it.
    const bool stands = !soonest || (movable && prePushFor(*movable, candidate).free);
    char text[112];
    if (outcome.clears() && stands &&
        (!(n.push_outcome_soonest > 0.0) || outcome.clears_at <= n.push_outcome_soonest + 1e-6 ||
         (keep_open && candidate == first)))
    {
      take(candidate, how, outcome.clears_at);
      return true;
    }
    if (outcome.clears())
    {
      if (stands)
      {
        soonest = Soonest{ candidate, how, outcome.clears_at };
      }
      std::snprintf(text, sizeof(text), "%s(%.2f, %.2f)%s (a way after %.2f m%s)", tried.empty() ? "" : ", ",
                    candidate.x(), candidate.y(), how, outcome.clears_at, stands ? "" : ", nowhere to stand behind it");
    }
    else if (soonest)
    {
      std::snprintf(text, sizeof(text), "%s(%.2f, %.2f)%s (none sooner)", tried.empty() ? "" : ", ", candidate.x(),
                    candidate.y(), how);
    }
    else
    {
      std::snprintf(text, sizeof(text), "%s(%.2f, %.2f) (room %.2f m)", tried.empty() ? "" : ", ", candidate.x(),
                    candidate.y(), outcome.room);
    }
    tried += text;
    return false;
  };
  Eigen::Vector2d candidate = *direction;
  for (;;)  // the face chosen, then the others within 90 degrees of the crossing
  {
    if (opens(candidate, ""))
    {
      return true;
    }
    excluded.push_back(candidate);
    faces.push_back(candidate);
    Eigen::Vector2d next;
    if (!pushDirection(grid_, path_, id, footprint, n.push_snap_angle, &next, n.push_sweep_distance,
                       config_.grid.footprint_margin, excluded) ||
        nearJammed(next, excluded))
    {
      break;
    }
    candidate = next;
  }
  // Then off its faces: along the plan's crossing, towards the goal (random:54).
  Eigen::Vector2d crossing = Eigen::Vector2d::Zero();
  if (object && crossingDirection(grid_, path_, id, &crossing))
  {
    for (const Eigen::Vector2d& off :
         offFaceDirections(crossing, Eigen::Vector2d(object->centroid.x, object->centroid.y), goal, faces,
                           n.push_outcome_off_face_angle))
    {
      if (!nearJammed(off, jammed) && opens(off, " off its faces"))
      {
        return true;
      }
    }
  }
  // Then the faces not looked at (otherFaces) with a free pre-push pose: the loop above stops at the first face that
  // does not push clear of obstacles for push_sweep_distance, but a short push sideways, up to a wall, can open the
  // gap beside the object (random:62).
  if (object && n.push_outcome_other_faces && crossing.norm() > 0.5)
  {
    for (const Eigen::Vector2d& face :
         otherFaces(footprint, crossing, looked, jammed, std::max(n.push_outcome_off_face_angle, 0.05),
                    n.push_outcome_other_faces_max_angle))
    {
      if (prePushFor(*movable, face).free && opens(face, " onto another face"))
      {
        return true;
      }
    }
  }
  if (soonest)
  {
    take(soonest->direction, soonest->how, soonest->clears_at);
    return true;
  }
  // None opens a way with room to spare in push_outcome_step steps: pushed as planned, the object mostly runs on into
  // the gap ahead and jams there (random:62: push_solvable's witness pushes the box 0.3 m towards the wall, with 0.1 m
  // to spare past it; the look-ahead grew the pushed box by 0.1 m and swept it 0.25 m at a time). The pushes looked at
  // that the robot can stand behind are looked at again in finer steps with the pushed object not grown, and the one
  // opening a way soonest is taken. Off by default (push_outcome_tight_step 0): in session 38's runs it reached no goal
  // that was not reached without it.
  if (n.push_outcome_tight_step > 0.0 && n.push_outcome_tight_distance > 0.0)
  {
    PushOutcomeParams tight = params;
    tight.step = n.push_outcome_tight_step;
    tight.max_distance = std::min(params.max_distance, n.push_outcome_tight_distance);
    tight.clearance = 0.0;
    // A push no longer than the footprint margin proves nothing: the room check lets the object that far into what it
    // touches (the two_lanes rostest: a box wall to wall, a block right ahead of it, "opened" a way pushed 0.1 m into
    // the block).
    tight.min_distance = params.margin;
    std::optional<Soonest> tightest;
    for (const Eigen::Vector2d& candidate : looked)
    {
      if (candidate != first && !(movable && prePushFor(*movable, candidate).free))
      {
        continue;
      }
      if (tightest)
      {
        tight.max_distance = tightest->clears_at - 0.5 * tight.step;  // only a way that opens sooner counts
      }
      const PushOutcome outcome = pushOutcome(view, id, candidate, robot, target, &outcome_planner_, tight);
      if (outcome.clears())
      {
        tightest = Soonest{ candidate, " with no room to spare", outcome.clears_at };
      }
    }
    if (tightest)
    {
      tried += "; with room to spare";
      take(tightest->direction, tightest->how, tightest->clears_at);
      return true;
    }
  }
  way_opens_.erase(id);
  const double ms = (ros::WallTime::now() - started).toSec() * 1e3;
  if (unseen_goal)
  {
    ROS_INFO(
        "planner: no push of object %u opens a way to (%.2f, %.2f) (%s): pushing it as planned (looked at again "
        "at its next push; %.0f ms)",
        id, target.x(), target.y(), tried.c_str(), ms);
    blind_.insert(id);
    return true;  // a verdict on the way to where the plan leaves the seen space neither sets it aside nor releases it
  }
  std::vector<uint32_t> pushed;  // by the cheapest way round it
  if (wayAround(view, id, robot, goal, &outcome_planner_, PushOutcomeParams().clearance, true, &pushed))
  {
    ROS_INFO("planner: no push of object %u opens a way past it (%s): going round it (%.0f ms)", id, tried.c_str(), ms);
    otherRouteFound(id, "it has a way round that pushes nothing");
    setAside(id);
    return false;
  }
  if (other_route_ != 0 && other_route_ != id)
  {
    // The way round the object set aside on trial leads through this one, whose pushes open no way either: the
    // object on trial is pushed as planned after all.
    ROS_INFO(
        "planner: no push of object %u, on the way round object %u, opens a way past it (%s) either: pushing object %u "
        "as planned (%.0f ms)",
        id, other_route_, tried.c_str(), other_route_, ms);
    endOtherRoute();
    return false;
  }
  pushed.erase(std::remove(pushed.begin(), pushed.end(), id), pushed.end());
  if (n.push_outcome_other_route && other_route_ == 0 && !pushed.empty())
  {
    // Every way round pushes another object. Pushing this one as planned, where no push of it opens a way, drives it
    // into what closes its way (random:68, session 29: every push of object 7 had 0-0.25 m of room; pushed as planned,
    // it was found too heavy):
    // try the way round through the next object, kept if the look-ahead finds a push of that one that opens a way.
    ROS_INFO(
        "planner: no push of object %u opens a way past it (%s); its way round pushes object %u: trying that way (%.0f "
        "ms)",
        id, tried.c_str(), pushed.front(), ms);
    other_route_ = id;
    setAside(id);
    return false;
  }
  ROS_INFO(
      "planner: no push of object %u opens a way past it (%s) and there is no way round: pushing it as planned "
      "(%.0f ms)",
      id, tried.c_str(), ms);
  outcome_released_.insert(id);
  if (object)
  {
    released_at_[id] = Eigen::Vector2d(object->centroid.x, object->centroid.y);
  }
  return true;
}

void PlannerRos::pushReleasedAgain(const swipebot_msgs::SemanticObject& object, const Eigen::Vector2d& robot)
{
  const uint32_t id = object.id;
  const Eigen::Vector2d centroid(object.centroid.x, object.centroid.y);
  const auto released = released_at_.find(id);
  const double moved = (centroid - released->second).norm();
  const Eigen::Vector2d direction = latchedPush(id);
  if (direction.isZero())
  {
    released->second = centroid;  // not lined up by alignPush (pushing along the plan): nothing to look at again yet
    return;
  }
  ROS_INFO("planner: object %u pushed %.2f m as planned (no push of it opened a way): looking ahead again", id, moved);
  released_at_.erase(released);
  outcome_released_.erase(id);
  lookAheadAgain(id, robot, direction);
}

Eigen::Vector2d PlannerRos::latchedPush(uint32_t id) const
{
  const auto latched = push_dirs_.find(id);
  return latched != push_dirs_.end() ? latched->second : Eigen::Vector2d::Zero();
}

void PlannerRos::lookAheadAgain(uint32_t id, const Eigen::Vector2d& robot, Eigen::Vector2d direction)
{
  // A push under way that opens a way is kept, however late: another face's that opens one sooner means backing off
  // and lining up again, mid-push (paper_2, seed 2, session 34: swapped 0.25 m sooner, the box then jammed).
  const Eigen::Vector2d was = direction;
  if (!pushOpensWay(id, robot, &direction, true))
  {
    lined_up_.erase(id);  // set aside (or its way round on trial): the replan goes round it
    return;
  }
  if (direction.dot(was) < 1.0 - 1e-9)
  {
    switchPush(id, direction);
    ROS_INFO("planner: object %u: pushing it (%.2f, %.2f) instead of (%.2f, %.2f)", id, direction.x(), direction.y(),
             was.x(), was.y());
  }
}

void PlannerRos::pushOnSight(const swipebot_msgs::SemanticObject& object, const Eigen::Vector2d& robot)
{
  // Decided while the goal was unseen, the push drives the object on along the plan into what the robot has not seen,
  // and is otherwise looked at again only when it stalls (9 of 12 "no path" failures on 150-199 in sessions 31-32: a
  // blind first push that ran the object into a narrowing and jammed it). With the goal in view the look-ahead can
  // tell a push that opens a way from one that closes it; in those failures the goal stayed hidden, so this is for
  // the pushes whose object stops hiding it (it fired in 13 of the 50 runs of 50-99, session 34).
  const uint32_t id = object.id;
  blind_.erase(id);
  const Eigen::Vector2d direction = latchedPush(id);
  if (direction.isZero())
  {
    return;  // not lined up by alignPush (pushing along the plan): nothing to look at again
  }
  const Eigen::Vector2d goal(goal_.pose.position.x, goal_.pose.position.y);
  if (wayAround(lookAheadWorld(robot, goal), id, robot, goal, &outcome_planner_, PushOutcomeParams().clearance, true))
  {
    // Pushed this far, the way past it is open already (the look-ahead's pushes start one step on): go round it.
    ROS_INFO(
        "planner: the goal came into view while pushing object %u as planned, and the way past it is open: "
        "going round it",
        id);
    way_opens_.erase(id);
    lined_up_.erase(id);
    setAside(id);
    return;
  }
  ROS_INFO("planner: the goal came into view while pushing object %u as planned: looking ahead again", id);
  lookAheadAgain(id, robot, direction);
}

void PlannerRos::switchPush(uint32_t id, const Eigen::Vector2d& direction)
{
  push_dirs_[id] = direction;
  latched_since_[id] = { direction, ros::Time::now() };
  lined_up_.erase(id);
  force_replan_ = true;
}

void PlannerRos::otherRouteFound(uint32_t id, const char* why)
{
  if (other_route_ != 0 && other_route_ != id)
  {
    ROS_INFO("planner: object %u, on the way round object %u, can be got past (%s): going round object %u", id,
             other_route_, why, other_route_);
    other_route_ = 0;  // stays set aside, as any object no push of which opens a way
  }
}

void PlannerRos::setAside(uint32_t id)
{
  set_aside_.insert(id);
  grid_dirty_ = true;
  force_replan_ = true;
}

void PlannerRos::endOtherRoute()
{
  set_aside_.erase(other_route_);
  outcome_released_.insert(other_route_);
  other_route_ = 0;
  grid_dirty_ = true;
  force_replan_ = true;
}

bool PlannerRos::pushedOntoGoal(const swipebot_msgs::SemanticObject& object, const Eigen::Vector2d& heading) const
{
  const NodeParams& n = config_.node;
  const std::vector<Eigen::Vector2d> goal = { Eigen::Vector2d(goal_.pose.position.x, goal_.pose.position.y) };
  return n.push_goal_clearance > 0.0 && sweepApproaches(fromMsg(object).footprint, heading, n.push_sweep_distance,
                                                        { goal }, n.push_goal_clearance) >= 0;
}

bool PlannerRos::redirectPush(const swipebot_msgs::SemanticObject& object, const Eigen::Vector2d& ahead,
                              const Eigen::Vector2d& robot, const char* why)
{
  // The push drives the object ahead of the robot instead of out of the way (pushed push_redirect_distance with the
  // plan still through it, or onto the goal). Push it another way if another face (the side with more room, else the
  // other side) pushes clear, has push_jam_distance of room (not the wall right beside it) and a place behind it the
  // robot can get to; otherwise carry on.
  const MovableObject movable = fromMsg(object);
  std::vector<Eigen::Vector2d> excluded = jams_.jammed(object.id);
  excluded.push_back(ahead);
  Eigen::Vector2d side;
  const NodeParams& n = config_.node;
  if (!pushDirection(grid_, path_, object.id, movable.footprint, n.push_snap_angle, &side, n.push_sweep_distance,
                     config_.grid.footprint_margin, excluded))
  {
    return false;
  }
  const auto standable = [&](const Eigen::Vector2d& direction)
  {
    Path approach;
    PlanStatus status;
    return approachPrePush(robot, prePushFor(movable, direction), &approach, &status);
  };
  Eigen::Vector2d other;
  if (!redirectSide(grid_, movable.footprint, ahead, side, n.push_sweep_distance, config_.grid.footprint_margin,
                    2.0 * n.push_sweep_distance, n.push_jam_distance, otherFootprints(object.id), excluded, standable,
                    &other))
  {
    return false;
  }
  jams_.avoid(object.id, ahead);
  // The side with room is the push from now on (alignPush lines up for it). Erasing the direction for alignPush to
  // choose again took the side the plan leans to instead, and with the robot still heading the old way the next
  // cycle redirected again: random:93 (session 19) flipped between the two sides 14 times in 0.9 s, next to a vase
  // the robot then touched.
  switchPush(object.id, other);
  ROS_INFO("planner: object %u %s, pushing it (%.2f, %.2f) instead", object.id, why, other.x(), other.y());
  return true;
}

bool PlannerRos::retryHeavy(const ros::Time& now, PlanStatus status)
{
  std::vector<Eigen::Vector2d> stalls;
  const uint32_t id = heavy_verdicts_.retry(&stalls);
  if (id == 0)
  {
    return false;
  }
  for (const Eigen::Vector2d& direction : stalls)
  {
    jams_.avoid(id, direction);
  }
  heavy_.erase(id);
  publishFeedback(now, id, swipebot_msgs::SemanticObject::STATE_MOVABLE,
                  std::string(toString(status)) + " with it lethal: pushing it again another way");
  push_dirs_.erase(id);
  lined_up_.erase(id);
  grid_dirty_ = true;
  force_replan_ = true;
  planner_.invalidate();
  last_failure_ = std::string(toString(status)) + " with object " + std::to_string(id) + " too heavy (found " +
                  std::to_string(heavy_verdicts_.count(id)) + " time(s)): pushing it again another way";
  ROS_WARN("planner: %s", last_failure_.c_str());
  return true;
}

bool PlannerRos::startOver(const ros::Time& now, PlanStatus status)
{
  if (restarts_ >= config_.node.restarts)
  {
    return false;
  }
  std::set<uint32_t> keep;
  bool doubt = false;
  for (const uint32_t id : heavy_verdicts_.inForce())
  {
    if (doubtful_.count(id) != 0)
    {
      doubt = true;
    }
    else
    {
      keep.insert(id);
    }
  }
  if (!doubt)
  {
    return false;  // every verdict stands: the objects stalled the drive without moving
  }
  ++restarts_;
  const std::vector<uint32_t> withdrawn = heavy_verdicts_.startOver(keep);
  std::string ids;
  for (const uint32_t id : withdrawn)
  {
    heavy_.erase(id);
    doubtful_.erase(id);
    publishFeedback(now, id, swipebot_msgs::SemanticObject::STATE_MOVABLE,
                    std::string(toString(status)) + ": starting over, the verdict in doubt");
    ids += (ids.empty() ? "" : ", ") + std::to_string(id);
  }
  forgetGoalMemory();
  for (const auto& [id, directions] : fragile_stops_)
  {
    for (const Eigen::Vector2d& direction : directions)
    {
      jams_.avoid(id, direction);  // never pushed towards the fragile object again
    }
  }
  last_failure_ = std::string(toString(status)) + ": starting over (" + std::to_string(restarts_) + " of " +
                  std::to_string(config_.node.restarts) + "), the too-heavy verdict(s) in doubt withdrawn: object(s) " +
                  ids + " (moved by a push of this goal, or never reached)";
  ROS_WARN("planner: %s", last_failure_.c_str());
  return true;
}

void PlannerRos::publishFeedback(const ros::Time& now, uint32_t id, uint8_t state, const std::string& reason)
{
  swipebot_msgs::ObjectFeedback feedback;
  feedback.header.stamp = now;
  feedback.header.frame_id = config_.node.global_frame;
  feedback.object_id = id;
  feedback.state = state;
  feedback.reason = reason;
  feedback_pub_.publish(feedback);
}

void PlannerRos::controlCallback(const ros::TimerEvent&)
{
  const ros::Time now = ros::Time::now();
  const double dt = last_control_.isZero() ? 1.0 / config_.node.control_rate : (now - last_control_).toSec();
  last_control_ = now;
  if (!has_goal_)
  {
    if (moving_)
    {
      stopRobot();
    }
    publishState(now, false);
    return;
  }
  if (config_.node.goal_timeout > 0.0 && (now - goal_start_).toSec() > config_.node.goal_timeout)
  {
    finish(false, "timed out");
    publishState(now, true);
    return;
  }
  const std::string stale = staleInputs(now);
  Pose2D pose;
  if (!stale.empty() || !costs_ || !lookupPose(&pose))
  {
    ROS_WARN_THROTTLE(2.0, "planner: stopped, stale or missing input: %s", stale.empty() ? "tf pose" : stale.c_str());
    stopRobot();
    force_replan_ = true;  // the pursuit was reset: plan afresh when the inputs are back
    publishState(now, false);
    return;
  }
  if (grid_dirty_ || !have_grid_)
  {
    rebuildGrid();
  }
  const Eigen::Vector2d robot(pose.x, pose.y);
  const bool due = path_.empty() || force_replan_ || decision_.replan_now ||
                   (now - last_plan_time_).toSec() >= config_.node.replan_period;
  bool plan_failed = false;
  if (due && decision_.mode != Mode::kBackingOff)
  {
    if (!replan(pose, now) && !set_aside_.empty())
    {
      // Going round the objects set aside failed after all (the way round closed): push them as planned.
      ROS_INFO("planner: %s going round %zu object(s) set aside: pushing them as planned", toString(last_status_),
               set_aside_.size());
      outcome_released_.insert(set_aside_.begin(), set_aside_.end());
      set_aside_.clear();
      other_route_ = 0;
      rebuildGrid();
      replan(pose, now);
    }
    if (last_status_ == PlanStatus::kSuccess && rotate_recovery_.active())
    {
      rotate_recovery_.stop();
      ROS_INFO("planner: a path again after turning %.0f degrees in place", rotate_recovery_.turned() * 180.0 / M_PI);
    }
    if (last_status_ == PlanStatus::kSuccess && look_)
    {
      endLook("a path again");
    }
    if (last_status_ != PlanStatus::kSuccess)
    {
      path_.clear();
      pursuit_.reset();
      if (failing_since_.isZero())
      {
        failing_since_ = now;
      }
      const bool immediate = last_status_ == PlanStatus::kGoalOffMap;
      plan_failed = immediate || (now - failing_since_).toSec() >= config_.node.failure_patience;
      const bool blocked = last_status_ == PlanStatus::kNoPath || last_status_ == PlanStatus::kGoalOccupied;
      if (rotate_recovery_.active() || (look_ && continueLook(robot)))
      {
        plan_failed = false;  // still looking round, or on the way to look at what closes the way
      }
      else if (plan_failed && last_status_ == PlanStatus::kNoPath && rotate_recovery_.available(robot))
      {
        // Before giving up: turn once in place, so that the camera sees what only the LIDAR has marked round the
        // robot (lethal to the planner until it is classified: a box there is an object the plan may push). Not for
        // a goal in an obstacle: what stands on the goal is mostly an object pushed there, tracked already.
        rotate_recovery_.start(robot, pose.yaw, now.toSec());
        last_failure_ = std::string(toString(last_status_)) + ": turning in place to look round";
        ROS_WARN("planner: %s", last_failure_.c_str());
        plan_failed = false;
        failing_since_ = ros::Time();
      }
      else if (plan_failed && blocked && retryHeavy(now, last_status_))
      {
        plan_failed = false;
        failing_since_ = ros::Time();
      }
      else if (plan_failed && blocked && startLook(robot))
      {
        // Also for a goal in an obstacle: one the LIDAR alone has marked (an object beyond where the camera
        // classifies it, standing on the goal) is lethal; looked at, a box there is one to push off the goal.
        plan_failed = false;
        failing_since_ = ros::Time();
      }
      else if (plan_failed && blocked && startOver(now, last_status_))
      {
        plan_failed = false;
      }
      if (plan_failed)
      {
        last_failure_ = toString(last_status_);
      }
    }
  }

  Observation obs;
  obs.now = now.toSec();
  obs.has_goal = true;
  obs.has_path = !path_.empty();
  obs.plan_failed = plan_failed;
  obs.position = robot;
  obs.goal_reached = (robot - Eigen::Vector2d(goal_.pose.position.x, goal_.pose.position.y)).norm() <=
                         config_.pursuit.goal_tolerance &&
                     (!config_.pursuit.use_goal_yaw ||
                      std::abs(std::remainder(tf2::getYaw(goal_.pose.orientation) - pose.yaw, 2.0 * M_PI)) <=
                          config_.pursuit.yaw_tolerance);
  const size_t nearest = nearestIndex(path_, robot, 0, 1e9);
  if (obs.has_path)
  {
    const ZoneEntry entry =
        nextPushTarget(grid_, Path(path_.begin() + nearest, path_.end()), config_.grid.robot_radius);
    obs.path_object = entry.object_id;
    obs.distance_to_object = entry.distance;
    if (const swipebot_msgs::SemanticObject* o = findObject(entry.object_id))
    {
      obs.object_gap = std::max(0.0, distanceToPolygon(robot, fromMsg(*o).footprint) - config_.grid.robot_radius);
      obs.object_valid = true;
      obs.object_centroid = Eigen::Vector2d(o->centroid.x, o->centroid.y);
    }
  }
  obs.driving = std::abs(last_cmd_.linear) > 0.02;
  const Eigen::Vector2d heading(std::cos(pose.yaw), std::sin(pose.yaw));
  // At the object and driving it on (not turning in place): the pushes the fragile and goal checks look ahead of.
  const bool driving_on = last_cmd_.linear > 0.02 && obs.object_gap <= config_.supervisor.contact_distance;
  if (decision_.mode == Mode::kPushing && driving_on && obs.path_object != 0 &&
      obs.path_object == decision_.pushed_object)
  {
    // Would the next push_fragile_lookahead along the robot's heading drive it towards a fragile object?
    if (const swipebot_msgs::SemanticObject* o = findObject(obs.path_object))
    {
      obs.push_hazard = fragileAhead(*o, heading);
    }
    // A rise of the current stops a push once per way: pushed this way again (no other face was left), it goes on.
    obs.contact_step_check = !nearJammed(heading, jams_.jammed(obs.path_object));
  }
  obs.currents_valid = true;
  obs.current = std::max(std::abs(currents_.left), std::abs(currents_.right));
  obs.current_limit = currents_.limit;
  decision_ = supervisor_.update(obs);

  if (decision_.mode == Mode::kPushing)
  {
    if (const swipebot_msgs::SemanticObject* o = findObject(decision_.pushed_object))
    {
      const Eigen::Vector2d centroid(o->centroid.x, o->centroid.y);
      jams_.pushing(o->id, centroid);
      Eigen::Vector2d ahead;
      char why[64];
      const auto opens = way_opens_.find(o->id);
      const auto released = released_at_.find(o->id);
      if (config_.node.push_outcome_on_sight && blind_.count(o->id) != 0 &&
          !world_.unseen(Eigen::Vector2d(goal_.pose.position.x, goal_.pose.position.y)))
      {
        pushOnSight(*o, robot);
      }
      else if (config_.node.push_outcome_recheck > 0.0 && released != released_at_.end() &&
               (centroid - released->second).norm() >= config_.node.push_outcome_recheck)
      {
        pushReleasedAgain(*o, robot);
      }
      else if (opens != way_opens_.end() &&
               (centroid - opens->second.from).dot(opens->second.direction) >= opens->second.distance)
      {
        // As far as the look-ahead found the way past it open: go round it rather than drive it on along the plan
        // (into the next gap) -- if the costmap as it is now agrees (what the robot sees on the way changes it, and
        // the pushed object's old cells clear late) and the plan round it pushes nothing else (random:57 went on to
        // push another object into a jam); else look again one step on.
        const Eigen::Vector2d& target = opens->second.target;
        if (wayAround(opens->second.unveiled ? world_.unveiled(robot) : lookAheadWorld(robot, target), o->id, robot,
                      target, &outcome_planner_, PushOutcomeParams().clearance, true))
        {
          ROS_INFO("planner: object %u pushed %.2f m, where the way past it opens: going round it", o->id,
                   (centroid - opens->second.from).dot(opens->second.direction));
          way_opens_.erase(opens);
          setAside(o->id);
        }
        else
        {
          ROS_INFO("planner: object %u pushed %.2f m: no way round it to (%.2f, %.2f) yet, pushing on", o->id,
                   (centroid - opens->second.from).dot(opens->second.direction), target.x(), target.y());
          opens->second.distance += config_.node.push_outcome_step;
        }
      }
      else if (jams_.movedFar(o->id, centroid, config_.node.push_redirect_distance, &ahead))
      {
        std::snprintf(why, sizeof(why), "pushed %.1f m and still on the plan", config_.node.push_redirect_distance);
        redirectPush(*o, ahead, robot, why);
      }
      else if (driving_on && !(onto_goal_.count(o->id) && onto_goal_[o->id].dot(heading) > kCos45) &&
               !(push_dirs_.count(o->id) && push_dirs_[o->id].dot(heading) <= kCos45) && pushedOntoGoal(*o, heading))
      {
        // Pushed on, it would come to rest on the goal (random:51, 58, 88, 89: "goal in an obstacle" with the
        // object 0.2-0.5 m from the goal): off to the side instead, once per direction. Not while the robot still
        // turns to a direction chosen another way (the redirect's own, above): that heading is not the push.
        if (!redirectPush(*o, heading, robot, "pushed onto the goal"))
        {
          onto_goal_[o->id] = heading;
        }
      }
    }
  }
  // A back-off on the way to a pre-push pose; push_max_line_ups of them for one direction, the object not moved in
  // between, give that way in up. Counted for the object lined up behind: the way to its pre-push pose may cross
  // another's zone (random:52: the 119 kg box beside the 3 kg one to be pushed), which the supervisor then names.
  uint32_t no_way_in = 0;
  if (decision_.approached != 0 && push_dirs_.count(lining_up_))
  {
    if (const swipebot_msgs::SemanticObject* o = findObject(lining_up_))
    {
      if (line_ups_.backedOff(lining_up_, push_dirs_[lining_up_], Eigen::Vector2d(o->centroid.x, o->centroid.y)))
      {
        no_way_in = lining_up_;
      }
    }
  }
  double moved = 0.0;
  const swipebot_msgs::SemanticObject* stalled =
      decision_.report_too_heavy ? findObject(decision_.heavy_object) : nullptr;
  char jam[192] = "";
  uint32_t too_heavy = decision_.report_too_heavy ? decision_.heavy_object : 0;
  Eigen::Vector2d heavy_direction = heading;  // the way it was found too heavy
  bool unreached = false;                     // ... by never reaching its pre-push pose, not by a stall
  if (decision_.hazard)
  {
    // Stopped short of a fragile object: never that way again. Pushed that way already (no other face was left),
    // nothing pushes it clear of the fragile object from here: reported like a too-heavy one (lethal; withdrawn
    // like one when no path is left, and pushed another way).
    const uint32_t id = decision_.pushed_object;
    fragile_stops_[id].push_back(heading);
    if (nearJammed(heading, jams_.jammed(id)))
    {
      too_heavy = id;
      stalled = findObject(id);
    }
    else
    {
      jams_.avoid(id, heading);
      std::snprintf(jam, sizeof(jam), "push of object %u stopped", id);
    }
  }
  else if (decision_.contact_step)
  {
    // The current rose while the object was driven on: it met something and the robot pushes both (random:52, 58: a
    // box pushed into a neighbour it hid, then wedged there and declared too heavy; random:93: into a vase). Not
    // this way again while another is left; nothing reported.
    jams_.avoid(decision_.pushed_object, heading);
    std::snprintf(jam, sizeof(jam), "object %u ran into something", decision_.pushed_object);
  }
  else if (stalled && jams_.stalled(stalled->id, Eigen::Vector2d(stalled->centroid.x, stalled->centroid.y), &moved))
  {
    std::snprintf(jam, sizeof(jam), "object %u jammed after moving %.2f m", stalled->id, moved);
    if (push_dirs_.count(stalled->id))
    {
      jams_.avoid(stalled->id, push_dirs_[stalled->id]);  // it moved another way than pushed: not that way either
    }
  }
  else if (stalled && heldByObstacle(*stalled, heading) && jams_.blocked(stalled->id, heading))
  {
    std::snprintf(jam, sizeof(jam), "object %u blocked by an obstacle right ahead of it", stalled->id);
  }
  else if (stalled && !decision_.pressed && jams_.blocked(stalled->id, heading))
  {
    std::snprintf(jam, sizeof(jam), "object %u not pressed (the robot was held still before it)", stalled->id);
  }
  else if (stalled && jams_.wedged(stalled->id, heading))
  {
    std::snprintf(jam, sizeof(jam), "object %u wedged (it moved under an earlier push: not too heavy)", stalled->id);
  }
  else if (no_way_in != 0 || (decision_.oscillating && push_dirs_.count(decision_.pushed_object) &&
                              latchedFor(decision_.pushed_object, now) >= config_.supervisor.oscillation_timeout))
  {
    // Dithering on the way to the pre-push pose of this push for all the oscillation window, or backing off on the
    // way there push_max_line_ups times: that way in is not there. Another direction, while jams are left; then
    // nothing can push it from here and it is reported like a too-heavy one. (Dithering that began before this
    // direction was chosen is a plain back-off.)
    const uint32_t id = no_way_in != 0 ? no_way_in : decision_.pushed_object;
    stalled = findObject(id);
    if (jams_.blocked(id, push_dirs_[id]))
    {
      if (no_way_in != 0)
      {
        std::snprintf(jam, sizeof(jam), "object %u cannot be lined up behind after %d back-offs on the way in", id,
                      config_.node.push_max_line_ups);
      }
      else
      {
        std::snprintf(jam, sizeof(jam), "object %u cannot be lined up behind", id);
      }
    }
    else if (stalled)
    {
      too_heavy = id;
      heavy_direction = push_dirs_[id];
      unreached = true;
    }
  }
  if (jam[0] != '\0')
  {
    // It moved, then stalled, or something right ahead held it, or its pre-push pose cannot be reached: jammed,
    // not known to be too heavy. Back off and push it another way (the jammed direction is excluded from now on).
    push_dirs_.clear();
    lined_up_.clear();
    path_.clear();
    planner_.invalidate();
    last_failure_ = jam + (" (" + decision_.reason + "), pushing it another way");
    ROS_WARN("planner: %s", last_failure_.c_str());
  }
  else if (too_heavy != 0)
  {
    publishFeedback(now, too_heavy, swipebot_msgs::SemanticObject::STATE_TOO_HEAVY, decision_.reason);
    heavy_verdicts_.found(too_heavy, heavy_direction);
    // In doubt (startOver): never pushed at all, or a stall of an object that moved under a push of this goal.
    if (unreached || (!decision_.hazard && jams_.movedBefore(too_heavy)))
    {
      doubtful_.insert(too_heavy);
    }
    else
    {
      doubtful_.erase(too_heavy);
    }
    if (stalled)
    {
      heavy_[stalled->id] = fromMsg(*stalled);
    }
    push_dirs_.clear();
    lined_up_.clear();
    grid_dirty_ = true;
    path_.clear();
    planner_.invalidate();
    last_failure_ = "object " + std::to_string(too_heavy) +
                    (decision_.hazard ? " cannot be pushed clear: " : " too heavy: ") + decision_.reason;
    ROS_WARN("planner: %s", last_failure_.c_str());
  }
  else if (!decision_.reason.empty() && decision_.mode == Mode::kBackingOff && decision_.reason != last_failure_)
  {
    push_dirs_.clear();  // line up afresh after backing off
    lined_up_.clear();
    if (peek_)
    {
      endPeek("backing off");
    }
    last_failure_ = decision_.reason;
    ROS_WARN("planner: backing off: %s", last_failure_.c_str());
  }
  if (decision_.mode != Mode::kPushing)
  {
    jams_.notPushing();
  }

  if (decision_.mode == Mode::kSucceeded)
  {
    finish(true, "goal reached");
    publishState(now, true);
    return;
  }
  if (decision_.mode == Mode::kFailed)
  {
    finish(false, !decision_.reason.empty() ? decision_.reason : last_failure_.empty() ? "no path" : last_failure_);
    publishState(now, true);
    return;
  }

  Velocity2D cmd;
  bool has_lookahead = false;
  Eigen::Vector2d lookahead = robot;
  if (rotate_recovery_.active())
  {
    cmd.angular = rotate_recovery_.update(pose.yaw, now.toSec());  // in place: the disc sweeps nothing new
  }
  else if (decision_.reverse)
  {
    // Reverse only while the disc stays off lethal/unknown cells behind it, off fragile objects and off an obstacle
    // beside its rear (backOffRefusal; the supervisor's back_off_timeout ends a blocked back-off and the replan takes
    // over). Refused, the robot turns in place (up to back_off_turn_max) until the reverse is free.
    std::vector<std::vector<Eigen::Vector2d>> fragile;
    for (const auto& o : objects_)
    {
      if (o.state == swipebot_msgs::SemanticObject::STATE_FRAGILE)
      {
        fragile.push_back(fromMsg(o).footprint);
      }
    }
    BackOffCheck check;
    check.radius = config_.grid.robot_radius;
    check.reach = config_.grid.robot_radius + 0.1;
    check.fragile_clearance = config_.node.back_off_fragile_clearance;
    check.clearance = config_.node.back_off_clearance;
    check.pushed_object = decision_.pushed_object;
    double turn = 0.0;
    if (const char* refusal = backOffRefusal(grid_, robot, heading, fragile, check))
    {
      if (config_.node.back_off_turn_max > 0.0 &&
          backOffTurn(grid_, robot, heading, fragile, check, config_.node.back_off_turn_max, kBackOffTurnStep, &turn))
      {
        // The disc sweeps nothing new as it turns (random:55 and 117: wedged with a wall beside the rear).
        cmd.angular = turnInPlace(turn);
        ROS_WARN_THROTTLE(1.0, "planner: %s: turning %.0f degrees in place to back off", refusal, turn * 180.0 / M_PI);
      }
      else if (Eigen::Vector2d away; config_.node.back_off_face_away && escapeHeading(grid_, robot, check.reach, &away))
      {
        // Stalled where it stands (random:97: the approach's arc pressed the rim into a barrel, a wall below, every
        // back-off refused): face away from what the rim touches, in place, so that the next move leads off it.
        const double error = turnTo(away, pose.yaw);
        if (std::abs(error) > config_.pursuit.yaw_tolerance)
        {
          cmd.angular = turnInPlace(error);
          ROS_WARN_THROTTLE(1.0,
                            "planner: %s, not backing off further: turning %.0f degrees in place to face away from it",
                            refusal, error * 180.0 / M_PI);
        }
        else
        {
          ROS_WARN_THROTTLE(1.0, "planner: %s, not backing off further (facing away from it)", refusal);
        }
      }
      else
      {
        ROS_WARN_THROTTLE(1.0, "planner: %s, not backing off further", refusal);
      }
    }
    else
    {
      cmd.linear = -config_.supervisor.back_off_speed;
    }
  }
  else if (peek_ && !decision_.stop && (robot - peek_->from).norm() <= config_.pursuit.goal_tolerance)
  {
    // At the place to look from: face along the push, in place (the disc sweeps nothing new), then plan afresh.
    const Eigen::Vector2d to = peek_->look - robot;
    const double error = turnTo(to, pose.yaw);
    if (std::abs(error) > config_.pursuit.yaw_tolerance)
    {
      cmd.angular = turnInPlace(error);
    }
    else
    {
      endPeek("looked");
    }
  }
  else if (look_ && !decision_.stop && (robot - look_->from).norm() <= config_.pursuit.goal_tolerance)
  {
    // Where to look from: face the obstacle in place (the disc sweeps nothing new), hold while the camera's frames
    // reach the costmap, then plan afresh.
    const double error = turnTo(look_->look - robot, pose.yaw);
    if (look_->facing.isZero() && std::abs(error) > config_.pursuit.yaw_tolerance)
    {
      cmd.angular = turnInPlace(error);
    }
    else if (look_->facing.isZero())
    {
      look_->facing = now;
    }
    else if ((now - look_->facing).toSec() >= config_.look_recovery.dwell)
    {
      endLook("looked");
    }
  }
  else if (!decision_.stop && !path_.empty())
  {
    if (blockedAhead(grid_, path_, nearest, config_.node.collision_check_distance, decision_.pushed_object))
    {
      ROS_WARN_THROTTLE(1.0, "planner: obstacle ahead on the path, stopping and replanning");
      force_replan_ = true;
      pursuit_.reset();
    }
    else
    {
      const uint32_t pushed = decision_.pushed_object;
      const auto in_zone = [this, pushed](const Eigen::Vector2d& p)
      { return pushed != 0 && grid_.objectAt(p) == pushed; };
      const double limit = decision_.pushing ? config_.pursuit.push_speed : config_.pursuit.max_linear_speed;
      // Not while pushing: then the rim presses the object on purpose.
      const double clearance = decision_.pushing ? 0.0 : config_.node.contact_turn_clearance;
      // reverseBlocked against -direction: the obstacle cells ahead along direction, as the disc moves 0.05 m along it.
      const auto presses = [this, &robot, clearance](const Eigen::Vector2d& direction)
      { return reverseBlocked(grid_, robot, -direction, config_.grid.robot_radius, 0.05, clearance); };
      const PursuitCommand pc =
          pursuit_.compute(pose, dt, in_zone, limit, tf2::getYaw(goal_.pose.orientation),
                           clearance > 0.0 ? std::function<bool(const Eigen::Vector2d&)>(presses) : nullptr);
      if (pc.contact_turn)
      {
        ROS_INFO_THROTTLE(2.0, "planner: turning on the spot first: the arc would press the rim into what it touches");
      }
      cmd = pc.cmd;
      lookahead = pc.lookahead;
      has_lookahead = true;
    }
  }
  publishCommand(cmd);
  publishMarkers(now, lookahead, has_lookahead);
  publishState(now, false);
}

void PlannerRos::publishState(const ros::Time& now, bool force)
{
  const auto value = static_cast<uint8_t>(has_goal_ ? decision_.mode : idle_mode_);
  const bool heartbeat = (now - last_state_pub_).toSec() >= 1.0 / config_.node.state_rate;
  if (!force && value == published_mode_ && !heartbeat)
  {
    return;
  }
  swipebot_msgs::NavigationState msg;
  msg.header.stamp = now;
  msg.header.frame_id = config_.node.global_frame;
  msg.mode = value;
  msg.mode_name = modeName(static_cast<Mode>(value));
  msg.has_goal = has_goal_;
  msg.goal = goal_;
  msg.pushed_object_id = has_goal_ && decision_.pushed_object != 0 ? static_cast<int32_t>(decision_.pushed_object) : -1;
  msg.last_failure = last_failure_;
  state_pub_.publish(msg);
  published_mode_ = value;
  last_state_pub_ = now;
}

void PlannerRos::publishMarkers(const ros::Time& now, const Eigen::Vector2d& lookahead, bool has_lookahead)
{
  if ((now - last_markers_).toSec() < 1.0 / config_.node.marker_rate)
  {
    return;
  }
  last_markers_ = now;
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker point;
  point.header.frame_id = config_.node.global_frame;
  point.header.stamp = now;
  point.ns = "lookahead";
  point.id = 0;
  point.type = visualization_msgs::Marker::SPHERE;
  point.action = has_lookahead ? visualization_msgs::Marker::ADD : visualization_msgs::Marker::DELETE;
  point.pose.position.x = lookahead.x();
  point.pose.position.y = lookahead.y();
  point.pose.orientation.w = 1.0;
  point.scale.x = point.scale.y = point.scale.z = 0.12;
  point.color.g = 1.0;
  point.color.a = 1.0;
  array.markers.push_back(point);
  visualization_msgs::Marker object = point;
  object.ns = "pushed_object";
  object.type = visualization_msgs::Marker::LINE_STRIP;
  object.action = visualization_msgs::Marker::DELETE;
  object.pose.position.x = object.pose.position.y = 0.0;
  object.scale.x = 0.05;
  object.color.r = 1.0;
  object.color.g = 0.5;
  for (const auto& o : objects_)
  {
    if (decision_.pushed_object != 0 && o.id == decision_.pushed_object && !o.footprint.points.empty())
    {
      object.action = visualization_msgs::Marker::ADD;
      for (const auto& p : o.footprint.points)
      {
        geometry_msgs::Point q;
        q.x = p.x;
        q.y = p.y;
        q.z = 0.05;
        object.points.push_back(q);
      }
      object.points.push_back(object.points.front());
    }
  }
  array.markers.push_back(object);
  marker_pub_.publish(array);
}

}  // namespace swipebot_planner
