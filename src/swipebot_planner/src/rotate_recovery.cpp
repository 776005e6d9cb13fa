#include "swipebot_planner/rotate_recovery.h"

#include <cmath>

namespace swipebot_planner
{
std::string RotateRecoveryParams::validate() const
{
  if (!(speed > 0.0) || !std::isfinite(speed))
  {
    return "rotate_recovery_speed must be > 0";
  }
  if (!(angle > 0.0) || !std::isfinite(angle))
  {
    return "rotate_recovery_angle must be > 0";
  }
  if (!(distance >= 0.0) || !std::isfinite(distance))
  {
    return "rotate_recovery_distance must be >= 0";
  }
  return "";
}

RotateRecovery::RotateRecovery(const RotateRecoveryParams& params) : params_(params)
{
}

bool RotateRecovery::available(const Eigen::Vector2d& position) const
{
  return params_.enabled && !active_ && (!started_once_ || (position - origin_).norm() >= params_.distance);
}

void RotateRecovery::start(const Eigen::Vector2d& position, double yaw, double now)
{
  started_at_ = now;
  active_ = true;
  started_once_ = true;
  origin_ = position;
  last_yaw_ = yaw;
  turned_ = 0.0;
}

double RotateRecovery::update(double yaw, double now)
{
  if (!active_)
  {
    return 0.0;
  }
  // Unwrapped: each cycle turns far less than half a turn. Turning back (the wheels slipping) counts against it.
  turned_ += std::remainder(yaw - last_yaw_, 2.0 * M_PI);
  last_yaw_ = yaw;
  if (turned_ >= params_.angle || now - started_at_ >= 2.0 * params_.angle / params_.speed)
  {
    active_ = false;
    return 0.0;
  }
  return params_.speed;
}

void RotateRecovery::stop()
{
  active_ = false;
}

void RotateRecovery::reset()
{
  active_ = false;
  started_once_ = false;
  turned_ = 0.0;
}

}  // namespace swipebot_planner
