#include "swipebot_planner/pure_pursuit.h"

#include <algorithm>
#include <cmath>

namespace swipebot_planner
{
namespace
{
constexpr double kContactTurnAngle = 0.1;  // rad: a heading error below this arcs on (compute's presses)

double wrapAngle(double a)
{
  return std::atan2(std::sin(a), std::cos(a));
}

double rampTo(double current, double target, double max_step)
{
  return current + std::clamp(target - current, -max_step, max_step);
}
}  // namespace

std::string PurePursuitParams::validate() const
{
  if (!(max_linear_speed > 0.0) || !(max_angular_speed > 0.0))
  {
    return "max_linear_speed and max_angular_speed must be > 0";
  }
  if (!(max_linear_accel > 0.0) || !(max_angular_accel > 0.0) || !(max_lateral_accel > 0.0))
  {
    return "accelerations must be > 0";
  }
  if (!(lookahead_min > 0.0) || !(lookahead_max >= lookahead_min) || !(lookahead_time >= 0.0))
  {
    return "need 0 < lookahead_min <= lookahead_max and lookahead_time >= 0";
  }
  if (!(rotate_in_place_angle > 0.0) || !(rotate_gain > 0.0))
  {
    return "rotate_in_place_angle and rotate_gain must be > 0";
  }
  if (!(goal_tolerance > 0.0) || !(yaw_tolerance > 0.0))
  {
    return "goal_tolerance and yaw_tolerance must be > 0";
  }
  if (!(approach_decel > 0.0) || !(min_approach_speed >= 0.0) || !(push_speed > 0.0))
  {
    return "approach_decel and push_speed must be > 0, min_approach_speed >= 0";
  }
  return "";
}

PurePursuit::PurePursuit(const PurePursuitParams& params) : params_(params)
{
}

void PurePursuit::setPath(const Path& path)
{
  path_ = path;
  progress_ = 0;
}

void PurePursuit::reset()
{
  path_.clear();
  progress_ = 0;
  last_ = Velocity2D();
}

Eigen::Vector2d PurePursuit::pointAtDistance(size_t from, const Eigen::Vector2d& robot, double distance) const
{
  // The first path point beyond `distance` from the robot, interpolated on the segment that crosses the circle.
  for (size_t i = from + 1; i < path_.size(); ++i)
  {
    if ((path_[i] - robot).norm() >= distance)
    {
      const Eigen::Vector2d a = path_[i - 1], d = path_[i] - path_[i - 1];
      const Eigen::Vector2d f = a - robot;
      const double qa = d.squaredNorm(), qb = 2.0 * f.dot(d), qc = f.squaredNorm() - distance * distance;
      const double disc = qb * qb - 4.0 * qa * qc;
      if (qa > 0.0 && disc >= 0.0)
      {
        const double t = std::clamp((-qb + std::sqrt(disc)) / (2.0 * qa), 0.0, 1.0);
        return a + t * d;
      }
      return path_[i];
    }
  }
  return path_.back();
}

PursuitCommand PurePursuit::compute(const Pose2D& pose, double dt,
                                    const std::function<bool(const Eigen::Vector2d&)>& in_push_zone, double speed_limit,
                                    double goal_yaw, const std::function<bool(const Eigen::Vector2d&)>& presses)
{
  PursuitCommand out;
  const double step = std::max(dt, 0.0);
  const Eigen::Vector2d robot(pose.x, pose.y);
  Velocity2D target;
  if (path_.empty())
  {
    out.goal_reached = false;
  }
  else
  {
    progress_ = nearestIndex(path_, robot, progress_, params_.lookahead_max + 1.0);
    out.nearest = progress_;
    const double goal_distance = (path_.back() - robot).norm();
    if (goal_distance <= params_.goal_tolerance)
    {
      const double yaw_error = wrapAngle(goal_yaw - pose.yaw);
      out.lookahead = path_.back();
      if (!params_.use_goal_yaw || std::abs(yaw_error) <= params_.yaw_tolerance)
      {
        out.goal_reached = true;
      }
      else
      {
        target.angular =
            std::clamp(params_.rotate_gain * yaw_error, -params_.max_angular_speed, params_.max_angular_speed);
        out.rotating_in_place = true;
      }
    }
    else
    {
      const double lookahead =
          std::clamp(params_.lookahead_time * std::abs(last_.linear), params_.lookahead_min, params_.lookahead_max);
      out.lookahead = pointAtDistance(progress_, robot, lookahead);
      const Eigen::Vector2d rel = out.lookahead - robot;
      const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
      const double lx = c * rel.x() + s * rel.y();
      const double ly = -s * rel.x() + c * rel.y();
      const double l2 = std::max(lx * lx + ly * ly, 1e-9);
      out.curvature = 2.0 * ly / l2;
      const double heading_error = std::atan2(ly, lx);
      const auto arc_presses = [&]
      {
        // The arc sets off along the heading, the line to the lookahead point heading_error off it (below
        // kContactTurnAngle the two are all but one).
        return presses && std::abs(heading_error) > kContactTurnAngle &&
               presses(Eigen::Vector2d(std::cos(pose.yaw), std::sin(pose.yaw))) && !presses(rel.normalized());
      };
      out.contact_turn = std::abs(heading_error) <= params_.rotate_in_place_angle && arc_presses();
      if (std::abs(heading_error) > params_.rotate_in_place_angle || out.contact_turn)
      {
        out.rotating_in_place = true;
        target.angular =
            std::clamp(params_.rotate_gain * heading_error, -params_.max_angular_speed, params_.max_angular_speed);
      }
      else
      {
        double v = std::min(params_.max_linear_speed, std::max(0.0, speed_limit));
        const double k = std::abs(out.curvature);
        if (k > 1e-9)
        {
          v = std::min({ v, params_.max_angular_speed / k, std::sqrt(params_.max_lateral_accel / k) });
        }
        v = std::min(v, std::max(params_.min_approach_speed, std::sqrt(2.0 * params_.approach_decel * goal_distance)));
        if (in_push_zone && (in_push_zone(out.lookahead) || in_push_zone(robot)))
        {
          v = std::min(v, params_.push_speed);
          out.pushing = true;
        }
        target.linear = v;
        target.angular = v * out.curvature;
      }
    }
  }
  out.cmd.linear = rampTo(last_.linear, target.linear, params_.max_linear_accel * step);
  out.cmd.angular = rampTo(last_.angular, target.angular, params_.max_angular_accel * step);
  if (!out.rotating_in_place && std::abs(out.cmd.linear) > 1e-9 && std::abs(target.linear) > 1e-9)
  {
    // Keep the commanded arc while the linear speed ramps: w = v * kappa, within the angular limit.
    out.cmd.angular = std::clamp(out.cmd.linear * out.curvature, -params_.max_angular_speed, params_.max_angular_speed);
  }
  last_ = out.cmd;
  return out;
}

}  // namespace swipebot_planner
