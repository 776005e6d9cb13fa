// ROS-free pure pursuit controller for a differential-drive robot following a map-frame path.
#pragma once

#include <functional>
#include <string>

#include <Eigen/Core>

#include "swipebot_planner/path_tools.h"

namespace swipebot_planner
{
struct Pose2D
{
  double x = 0.0;    // m, map frame
  double y = 0.0;    // m
  double yaw = 0.0;  // rad
};

struct Velocity2D
{
  double linear = 0.0;   // m/s, base_link x
  double angular = 0.0;  // rad/s, base_link z
};

struct PurePursuitParams
{
  double max_linear_speed = 0.5;       // m/s
  double max_angular_speed = 1.0;      // rad/s
  double max_linear_accel = 0.6;       // m/s^2
  double max_angular_accel = 2.5;      // rad/s^2
  double max_lateral_accel = 0.6;      // m/s^2: curvature-limited speed v <= sqrt(a_lat / |kappa|)
  double lookahead_min = 0.3;          // m
  double lookahead_max = 1.0;          // m
  double lookahead_time = 1.0;         // s: lookahead = clamp(lookahead_time * |v|, min, max)
  double rotate_in_place_angle = 0.8;  // rad: heading error above this turns on the spot
  double rotate_gain = 2.0;            // 1/s: angular speed = gain * heading error when turning on the spot
  double goal_tolerance = 0.2;         // m
  double yaw_tolerance = 0.2;          // rad (only with use_goal_yaw)
  bool use_goal_yaw = false;           // turn to the goal's yaw after reaching its position
  double approach_decel = 0.4;         // m/s^2: slow approach v <= sqrt(2 * decel * distance to goal)
  double min_approach_speed = 0.05;    // m/s: floor of the approach speed
  double push_speed = 0.12;            // m/s: speed when the lookahead point lies in the pushed object's zone
  std::string validate() const;
};

struct PursuitCommand
{
  Velocity2D cmd;
  Eigen::Vector2d lookahead{ 0.0, 0.0 };  // m, map frame
  double curvature = 0.0;                 // 1/m of the arc to the lookahead point
  size_t nearest = 0;                     // index of the path point nearest the robot
  bool rotating_in_place = false;
  bool goal_reached = false;
  bool pushing = false;       // the push speed limit applied
  bool contact_turn = false;  // turning on the spot because the arc would press what the robot touches (presses)
};

/**
 * Pure pursuit: the arc through the lookahead point (at arc length `lookahead` along the path from the
 * nearest point), speed limited by curvature, goal distance, push zones and acceleration; turn on the spot
 * when the heading error is large. State: the progress index along the path and the last command.
 */
class PurePursuit
{
public:
  explicit PurePursuit(const PurePursuitParams& params = PurePursuitParams());
  /** Call when the path is replaced (resets the progress index, keeps the last command for smoothness). */
  void setPath(const Path& path);
  void reset();
  /**
   * One control step. dt (s) since the previous step bounds the acceleration; in_push_zone (optional) says
   * whether a map point lies in the zone of the object being pushed; speed_limit caps |v| (m/s). presses (optional)
   * says whether a short move of the robot along a direction (unit, map frame) would press its disc into an obstacle
   * it touches: where a move along the heading (the arc's start) would and one along the straight line to the
   * lookahead point would not, the robot turns on the spot towards that point first (random:97: an arc of radius
   * 0.21 m, the heading error just under rotate_in_place_angle, pressed the rim into a barrel, and the robot stalled).
   */
  PursuitCommand compute(const Pose2D& pose, double dt, const std::function<bool(const Eigen::Vector2d&)>& in_push_zone,
                         double speed_limit, double goal_yaw = 0.0,
                         const std::function<bool(const Eigen::Vector2d&)>& presses = {});
  const Path& path() const
  {
    return path_;
  }
  const PurePursuitParams& params() const
  {
    return params_;
  }

private:
  Eigen::Vector2d pointAtDistance(size_t from, const Eigen::Vector2d& robot, double distance) const;

  PurePursuitParams params_;
  Path path_;
  size_t progress_ = 0;
  Velocity2D last_;
};

}  // namespace swipebot_planner
