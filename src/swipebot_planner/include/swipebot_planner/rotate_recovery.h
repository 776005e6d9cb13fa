#pragma once

#include <string>

#include <Eigen/Core>

// ROS-free rotate recovery (move_base's rotate_recovery, as a look-around): before a goal aborts for want of a path
// ("no path"), the robot turns once in place so that the camera sees what the LIDAR alone has marked round it. An
// obstacle the costmap knows only from LIDAR returns is lethal to the planner; seen and classified, a box or trash can
// there is a movable object the plan may push. The camera sees about 54 degrees of the LIDAR's 270, and a robot turned
// towards one object has the rest of the clutter out of view.
namespace swipebot_planner
{
struct RotateRecoveryParams
{
  bool enabled = true;
  double speed = 0.5;            // rad/s in place
  double angle = 6.283185307;    // rad turned (one full turn)
  double distance = 0.5;         // m: a new recovery only this far from where the last one began
  std::string validate() const;  // empty when valid, else the reason
};

class RotateRecovery
{
public:
  explicit RotateRecovery(const RotateRecoveryParams& params = {});
  /** Whether a recovery may begin at position: enabled, none running, none begun within distance of it. */
  bool available(const Eigen::Vector2d& position) const;
  /** Begins turning at position with heading yaw (rad) at time now (s). */
  void start(const Eigen::Vector2d& position, double yaw, double now);
  /**
   * The angular velocity (rad/s, counter-clockwise) to command with the robot at heading yaw at time now (s): speed
   * until the turn so far (yaw unwrapped between calls) reaches angle, or twice the time that takes has passed (the
   * robot held, wheels slipping), then 0, and the recovery is over.
   */
  double update(double yaw, double now);
  bool active() const
  {
    return active_;
  }
  /** The turn so far (rad) of the current or last recovery. */
  double turned() const
  {
    return turned_;
  }
  /** Stops a running recovery (a plan was found); where it began still counts for available(). */
  void stop();
  /** Forgets every recovery (a new goal). */
  void reset();

private:
  RotateRecoveryParams params_;
  bool active_ = false;
  bool started_once_ = false;
  Eigen::Vector2d origin_{ 0.0, 0.0 };
  double last_yaw_ = 0.0;
  double turned_ = 0.0;
  double started_at_ = 0.0;
};

}  // namespace swipebot_planner
