#include "swipebot_planner/push_supervisor.h"

#include "swipebot_planner/path_tools.h"

#include <algorithm>
#include <cstdio>
#include <iterator>

namespace swipebot_planner
{
const char* modeName(Mode mode)
{
  switch (mode)
  {
    case Mode::kIdle:
      return "idle";
    case Mode::kFollowing:
      return "following";
    case Mode::kApproaching:
      return "approaching";
    case Mode::kPushing:
      return "pushing";
    case Mode::kBackingOff:
      return "backing_off";
    case Mode::kReplanning:
      return "replanning";
    case Mode::kSucceeded:
      return "succeeded";
    case Mode::kFailed:
      return "failed";
  }
  return "unknown";
}

std::string SupervisorParams::validate() const
{
  if (!(push_start_distance >= 0.0))
  {
    return "push_start_distance must be >= 0";
  }
  if (!(current_ratio > 0.0) || !(current_hold_time >= 0.0) || !(current_filter_tau >= 0.0))
  {
    return "current_ratio must be > 0, current_hold_time and current_filter_tau >= 0";
  }
  if (!(contact_current_ratio >= 0.0))
  {
    return "contact_current_ratio must be >= 0";
  }
  if (!(default_current_limit > 0.0))
  {
    return "default_current_limit must be > 0";
  }
  if (!(progress_timeout > 0.0) || !(progress_distance >= 0.0) || !(stuck_timeout > 0.0))
  {
    return "progress_timeout and stuck_timeout must be > 0, progress_distance >= 0";
  }
  if (!(oscillation_timeout >= 0.0) || !(oscillation_distance > 0.0))
  {
    return "oscillation_timeout must be >= 0 (0 = off), oscillation_distance > 0";
  }
  if (max_recoveries < 0 || !(recovery_distance > 0.0))
  {
    return "max_recoveries must be >= 0 (0 = never give up), recovery_distance > 0";
  }
  if (!(contact_distance >= 0.0))
  {
    return "contact_distance must be >= 0";
  }
  if (!(contact_step_current >= 0.0) || !(contact_step_tau > 0.0))
  {
    return "contact_step_current must be >= 0, contact_step_tau > 0";
  }
  if (!(back_off_distance >= 0.0) || !(back_off_speed > 0.0) || !(back_off_timeout > 0.0))
  {
    return "back_off_distance must be >= 0, back_off_speed and back_off_timeout > 0";
  }
  return "";
}

PushSupervisor::PushSupervisor(const SupervisorParams& params) : params_(params)
{
}

void PushSupervisor::reset()
{
  mode_ = Mode::kIdle;
  last_now_ = -1.0;
  filtered_current_ = 0.0;
  pushed_object_ = 0;
  over_since_ = -1.0;
  recoveries_ = 0;
  contact_since_ = -1.0;
  step_since_ = -1.0;
}

void PushSupervisor::resetProgress(const Observation& obs)
{
  progress_position_ = obs.position;
  progress_time_ = obs.now;
}

bool PushSupervisor::stuck(const Observation& obs)
{
  if ((obs.position - stuck_position_).norm() >= params_.progress_distance)
  {
    stuck_position_ = obs.position;
    stuck_time_ = obs.now;
    return false;
  }
  return obs.now - stuck_time_ >= params_.stuck_timeout;
}

bool PushSupervisor::oscillating(const Observation& obs)
{
  if (!(params_.oscillation_timeout > 0.0) ||
      (obs.position - oscillation_position_).norm() >= params_.oscillation_distance)
  {
    oscillation_position_ = obs.position;
    oscillation_time_ = obs.now;
    return false;
  }
  return obs.now - oscillation_time_ >= params_.oscillation_timeout;
}

bool PushSupervisor::stalled(const Observation& obs)
{
  if (!obs.driving || (obs.position - progress_position_).norm() >= params_.progress_distance)
  {
    resetProgress(obs);  // moving, or not asked to move (turning on the spot, stopped)
    return false;
  }
  return obs.now - progress_time_ >= params_.progress_timeout;
}

bool PushSupervisor::contactStep(const Observation& obs, double dt, std::string* reason)
{
  if (!(params_.contact_step_current > 0.0) || !obs.currents_valid || !obs.driving || !obs.object_valid ||
      obs.object_gap > params_.contact_distance)
  {
    contact_since_ = -1.0;  // not driving the object on: its level is measured afresh when that begins
    step_since_ = -1.0;
    return false;
  }
  if (contact_since_ < 0.0)
  {
    contact_since_ = obs.now;
    contact_object_ = obs.object_centroid;
    level_since_ = -1.0;
  }
  if (level_since_ < 0.0)
  {
    // Closing the last of contact_distance at the free-driving current: the object is pressed once it moves.
    if ((obs.object_centroid - contact_object_).norm() < kUnderWay)
    {
      return false;
    }
    level_since_ = obs.now;
    level_sum_ = 0.0;
    level_count_ = 0;
  }
  if (obs.now - level_since_ < params_.contact_step_tau)
  {
    level_sum_ += filtered_current_;  // the push's level: the mean of its first stretch under way
    level_ = level_sum_ / ++level_count_;
    return false;
  }
  if (filtered_current_ <= level_ + 0.5 * params_.contact_step_current)
  {
    // A slow rise is no step: within half a step of the level, the level follows. Beyond, it stands, so that the
    // climb of a step does not carry it along.
    level_ += dt / (params_.contact_step_tau + dt) * (filtered_current_ - level_);
  }
  if (filtered_current_ <= level_ + params_.contact_step_current)
  {
    step_since_ = -1.0;
    return false;
  }
  if (step_since_ < 0.0)
  {
    step_since_ = obs.now;
    step_peak_ = 0.0;
  }
  step_peak_ = std::max(step_peak_, filtered_current_);
  if (!obs.contact_step_check || obs.now - step_since_ < params_.current_hold_time)
  {
    return false;
  }
  char text[128];
  std::snprintf(text, sizeof(text), "current rose from %.1f A to %.1f A for %.1f s", level_, step_peak_,
                obs.now - step_since_);
  *reason = text;
  return true;
}

double PushSupervisor::noProgressSince(const Observation& obs)
{
  if (stalled(obs))
  {
    return progress_time_;
  }
  return stuck(obs) ? stuck_time_ : -1.0;
}

Decision PushSupervisor::backOff(const Observation& obs, const std::string& reason, bool report)
{
  Decision d;
  d.mode = mode_ = Mode::kBackingOff;
  d.report_too_heavy = report;
  d.heavy_object = report ? pushed_object_ : 0;
  d.pushed_object = pushed_object_;
  d.reason = reason;
  d.reverse = true;
  back_off_start_ = obs.position;
  back_off_time_ = obs.now;
  stuck_position_ = obs.position;
  stuck_time_ = obs.now;
  over_since_ = -1.0;
  contact_since_ = -1.0;
  step_since_ = -1.0;
  return d;
}

Decision PushSupervisor::recover(const Observation& obs, const std::string& reason, uint32_t approached)
{
  if (recoveries_ == 0)
  {
    recovery_start_ = obs.position;
  }
  ++recoveries_;
  if (params_.max_recoveries > 0 && recoveries_ > params_.max_recoveries)
  {
    // Every way out tried from here has ended where it began (move_base aborts when its recovery behaviours
    // are exhausted): stop and fail the goal instead of dithering until its timeout.
    Decision d;
    d.mode = mode_ = Mode::kFailed;
    d.stop = true;
    char text[200];
    std::snprintf(text, sizeof(text), "stuck: %d back-offs within %.1f m of (%.2f, %.2f) without progress, last: %s",
                  recoveries_ - 1, params_.recovery_distance, recovery_start_.x(), recovery_start_.y(), reason.c_str());
    d.reason = text;
    pushed_object_ = 0;
    return d;
  }
  Decision d = backOff(obs, reason, false);
  d.approached = d.mode == Mode::kBackingOff ? approached : 0;
  return d;
}

Decision PushSupervisor::stall(const Observation& obs, const std::string& reason)
{
  if (obs.object_gap > params_.contact_distance)
  {
    // The robot is not at the object: what holds it is something else (the wall beside a box it scraped while
    // turning in behind it). Nothing is known about the object; back off as from a stuck approach.
    char text[64];
    std::snprintf(text, sizeof(text), ", %.2f m short of object %u", obs.object_gap, pushed_object_);
    const uint32_t approached = pushed_object_;  // still on the way to it (random:57: 0.27 m short, twice)
    pushed_object_ = 0;
    return recover(obs, reason + text, approached);
  }
  return backOff(obs, reason, true);
}

Decision PushSupervisor::classify(const Observation& obs)
{
  Decision d;
  const bool was_driving_on = mode_ == Mode::kFollowing || mode_ == Mode::kApproaching;
  if (!obs.has_path || obs.path_object == 0)
  {
    if (!was_driving_on)
    {
      resetProgress(obs);
    }
    d.mode = mode_ = obs.has_path ? Mode::kFollowing : Mode::kReplanning;
    d.stop = !obs.has_path;
    pushed_object_ = 0;
    return d;
  }
  d.pushed_object = obs.path_object;
  if (obs.distance_to_object > params_.push_start_distance)
  {
    if (!was_driving_on)
    {
      resetProgress(obs);
    }
    d.mode = mode_ = Mode::kApproaching;
    pushed_object_ = obs.path_object;
    return d;
  }
  if (mode_ != Mode::kPushing || pushed_object_ != obs.path_object)
  {
    resetProgress(obs);
    over_since_ = -1.0;
    over_peak_ = 0.0;
    push_peak_current_ = 0.0;
    contact_since_ = -1.0;
    step_since_ = -1.0;
  }
  pushed_object_ = obs.path_object;
  d.mode = mode_ = Mode::kPushing;
  d.pushing = true;
  d.replan_now = true;  // replan every cycle while pushing: take a free path as soon as it opens
  return d;
}

Decision PushSupervisor::update(const Observation& obs)
{
  const double dt = last_now_ < 0.0 ? 0.0 : std::max(0.0, obs.now - last_now_);
  last_now_ = obs.now;
  const bool moving_mode = mode_ == Mode::kFollowing || mode_ == Mode::kApproaching || mode_ == Mode::kPushing;
  if (!moving_mode || dt > 1.0)
  {
    // Not trying to move, or the node held the robot (stale inputs) between two observations: the stuck
    // clock starts afresh.
    stuck_position_ = obs.position;
    stuck_time_ = obs.now;
  }
  if ((mode_ == Mode::kPushing && obs.object_gap <= params_.contact_distance) ||
      (recoveries_ > 0 && (obs.position - recovery_start_).norm() >= params_.recovery_distance))
  {
    recoveries_ = 0;  // got somewhere (or an object is being pushed): the recoveries so far worked
  }
  if (mode_ == Mode::kIdle || mode_ == Mode::kPushing || dt > 1.0)
  {
    // The oscillation clock runs through back-offs and replans (coming back to the same place after each is
    // the oscillation), not through a push (supervised by its own progress) or a hold.
    oscillation_position_ = obs.position;
    oscillation_time_ = obs.now;
  }
  if (obs.currents_valid)
  {
    const double alpha = params_.current_filter_tau > 0.0 ? dt / (params_.current_filter_tau + dt) : 1.0;
    filtered_current_ =
        mode_ == Mode::kIdle && dt == 0.0 ? obs.current : filtered_current_ + alpha * (obs.current - filtered_current_);
  }
  Decision d;
  if (!obs.has_goal)
  {
    reset();
    last_now_ = obs.now;
    d.mode = mode_;
    d.stop = true;
    return d;
  }
  if (obs.goal_reached)
  {
    d.mode = mode_ = Mode::kSucceeded;
    d.stop = true;
    return d;
  }
  if (mode_ == Mode::kBackingOff)
  {
    const bool done = (obs.position - back_off_start_).norm() >= params_.back_off_distance ||
                      obs.now - back_off_time_ >= params_.back_off_timeout;
    if (!done)
    {
      d.mode = mode_;
      d.reverse = true;
      d.pushed_object = pushed_object_;
      return d;
    }
    d.mode = mode_ = Mode::kReplanning;
    d.stop = true;
    d.replan_now = true;
    pushed_object_ = 0;
    return d;
  }
  if (obs.plan_failed)
  {
    d.mode = mode_ = Mode::kFailed;
    d.stop = true;
    return d;
  }
  if (mode_ == Mode::kPushing && obs.has_path && obs.path_object == pushed_object_ &&
      obs.distance_to_object <= params_.push_start_distance)
  {
    if (!obs.push_hazard.empty())
    {
      // Pushed on, the object would hit something it must not touch: stop now and back off, whatever the current
      // says. Nothing is known about its weight.
      Decision d = backOff(obs, obs.push_hazard, false);
      d.hazard = true;
      return d;
    }
    const double limit = obs.current_limit > 0.0 ? obs.current_limit : params_.default_current_limit;
    const double threshold = params_.current_ratio * limit;
    if (obs.currents_valid && filtered_current_ > threshold)
    {
      if (over_since_ < 0.0)
      {
        over_since_ = obs.now;
        over_peak_ = 0.0;
      }
      over_peak_ = std::max(over_peak_, filtered_current_);
      step_since_ = -1.0;  // a stall in the making: the limit's business
      if (obs.now - over_since_ >= params_.current_hold_time)
      {
        char reason[128];
        std::snprintf(reason, sizeof(reason), "current %.1f A > %.1f A for %.1f s", over_peak_, threshold,
                      obs.now - over_since_);
        return stall(obs, reason);
      }
    }
    else
    {
      over_since_ = -1.0;
      std::string reason;
      if (contactStep(obs, dt, &reason))
      {
        // Driven on, the object met something and the robot now pushes both (a neighbour it hid from the camera,
        // a vase behind a box): stop before it is wedged there. Nothing is known about its weight.
        Decision d = backOff(obs, reason, false);
        d.contact_step = true;
        return d;
      }
    }
    push_peak_current_ = std::max(push_peak_current_, filtered_current_);
    const double since = noProgressSince(obs);
    if (since >= 0.0)
    {
      char reason[128];
      std::snprintf(reason, sizeof(reason), "no progress: moved < %.2f m in %.1f s while pushing",
                    params_.progress_distance, obs.now - since);
      Decision d = stall(obs, reason);
      if (d.report_too_heavy && obs.currents_valid && push_peak_current_ <= params_.contact_current_ratio * limit)
      {
        // Never pressed against anything in this push (the look-ahead check kept stopping the robot, or it turned
        // in place): the object's weight is unknown. The node takes it as a jam while jams are left.
        d.pressed = false;
        char text[64];
        std::snprintf(text, sizeof(text), ", current at most %.1f A", push_peak_current_);
        d.reason += text;
      }
      return d;
    }
  }
  else if ((mode_ == Mode::kFollowing || mode_ == Mode::kApproaching) && obs.has_path)
  {
    // Stuck against something that is not an object being pushed (e.g. a corner cut too close), or turning /
    // stopped in place without getting anywhere: back off and replan, reporting nothing.
    const double since = noProgressSince(obs);
    if (since >= 0.0)
    {
      char reason[128];
      std::snprintf(reason, sizeof(reason), "no progress: moved < %.2f m in %.1f s while %s", params_.progress_distance,
                    obs.now - since, modeName(mode_));
      const uint32_t approached = mode_ == Mode::kApproaching ? obs.path_object : 0;
      pushed_object_ = 0;
      return recover(obs, reason, approached);
    }
    if (oscillating(obs))
    {
      // Back and forth (or round in circles) near one place, each wiggle enough to defeat the stuck check: the
      // node gives up the way it was trying (the pre-push pose of the object approached).
      char reason[128];
      std::snprintf(reason, sizeof(reason), "oscillating: not %.2f m away from where it was %.1f s ago while %s",
                    params_.oscillation_distance, obs.now - oscillation_time_, modeName(mode_));
      if (mode_ != Mode::kApproaching)
      {
        pushed_object_ = 0;
      }
      oscillation_position_ = obs.position;
      oscillation_time_ = obs.now;
      Decision d = recover(obs, reason, mode_ == Mode::kApproaching ? obs.path_object : 0);
      d.oscillating = d.mode == Mode::kBackingOff;
      return d;
    }
  }
  return classify(obs);
}

JamMemory::JamMemory(double jam_distance, int max_jams, int max_jams_moved)
{
  configure(jam_distance, max_jams, max_jams_moved);
}

void JamMemory::configure(double jam_distance, int max_jams, int max_jams_moved)
{
  jam_distance_ = jam_distance;
  max_jams_ = max_jams;
  max_jams_moved_ = max_jams_moved < 0 ? max_jams : max_jams_moved;
  reset();
}

void JamMemory::reset()
{
  start_.clear();
  lap_.clear();
  jams_.clear();
  jam_count_.clear();
  moved_.clear();
}

void JamMemory::pushing(uint32_t id, const Eigen::Vector2d& centroid)
{
  const auto start = start_.emplace(id, centroid).first;
  lap_.emplace(id, centroid);
  if ((centroid - start->second).norm() >= jam_distance_)
  {
    moved_.insert(id);
  }
}

void JamMemory::endPush(uint32_t id)
{
  start_.erase(id);
  lap_.erase(id);
}

void JamMemory::notPushing()
{
  start_.clear();
  lap_.clear();
}

bool JamMemory::stalled(uint32_t id, const Eigen::Vector2d& centroid, double* moved)
{
  const auto start = start_.find(id);
  const Eigen::Vector2d shift =
      start == start_.end() ? Eigen::Vector2d::Zero() : Eigen::Vector2d(centroid - start->second);
  if (moved)
  {
    *moved = shift.norm();
  }
  if (start == start_.end())
  {
    return false;
  }
  endPush(id);
  if (shift.norm() >= jam_distance_)
  {
    moved_.insert(id);
  }
  if (!(shift.norm() >= jam_distance_) || !jamsLeft(id))
  {
    return false;
  }
  addJam(id, shift.normalized());
  return true;
}

bool JamMemory::blocked(uint32_t id, const Eigen::Vector2d& direction)
{
  endPush(id);
  if (!jamsLeft(id) || nearJammed(direction, jammed(id)))
  {
    return false;
  }
  addJam(id, direction);
  return true;
}

bool JamMemory::wedged(uint32_t id, const Eigen::Vector2d& direction)
{
  endPush(id);
  if (!movedBefore(id) || !jamsLeft(id) || nearJammed(direction, jammed(id)))
  {
    return false;
  }
  addJam(id, direction);
  return true;
}

bool JamMemory::movedBefore(uint32_t id) const
{
  return moved_.count(id) > 0;
}

bool JamMemory::movedFar(uint32_t id, const Eigen::Vector2d& centroid, double distance, Eigen::Vector2d* direction)
{
  const auto lap = lap_.find(id);
  if (lap == lap_.end() || !(distance > 0.0) || !jamsLeft(id))
  {
    return false;
  }
  const Eigen::Vector2d shift = centroid - lap->second;
  if (!(shift.norm() >= distance))
  {
    return false;
  }
  *direction = shift.normalized();
  lap->second = centroid;
  return true;
}

bool JamMemory::jamsLeft(uint32_t id) const
{
  const auto count = jam_count_.find(id);
  return (count == jam_count_.end() ? 0 : count->second) < (movedBefore(id) ? max_jams_moved_ : max_jams_);
}

void JamMemory::addJam(uint32_t id, const Eigen::Vector2d& direction)
{
  jams_[id].push_back(direction);
  ++jam_count_[id];
}

void JamMemory::avoid(uint32_t id, const Eigen::Vector2d& direction)
{
  jams_[id].push_back(direction);
}

const std::vector<Eigen::Vector2d>& JamMemory::jammed(uint32_t id) const
{
  static const std::vector<Eigen::Vector2d> kNone;
  const auto it = jams_.find(id);
  return it == jams_.end() ? kNone : it->second;
}

HeavyVerdicts::HeavyVerdicts(int max_retries) : max_retries_(max_retries)
{
}

void HeavyVerdicts::reset()
{
  lethal_.clear();
  directions_.clear();
  withdrawn_.clear();
}

void HeavyVerdicts::found(uint32_t id, const Eigen::Vector2d& direction)
{
  withdrawn_.erase(id);
  lethal_.erase(std::remove(lethal_.begin(), lethal_.end(), id), lethal_.end());
  lethal_.push_back(id);
  directions_[id].push_back(direction);
}

uint32_t HeavyVerdicts::retry(std::vector<Eigen::Vector2d>* directions)
{
  for (auto it = lethal_.rbegin(); it != lethal_.rend(); ++it)
  {
    const uint32_t id = *it;
    if (count(id) <= max_retries_)
    {
      lethal_.erase(std::next(it).base());
      withdrawn_.insert(id);
      *directions = directions_[id];
      return id;
    }
  }
  return 0;
}

bool HeavyVerdicts::withdrawn(uint32_t id) const
{
  return withdrawn_.count(id) > 0;
}

int HeavyVerdicts::count(uint32_t id) const
{
  const auto it = directions_.find(id);
  return it == directions_.end() ? 0 : static_cast<int>(it->second.size());
}

std::vector<uint32_t> HeavyVerdicts::startOver(const std::set<uint32_t>& keep)
{
  std::vector<uint32_t> withdrawn, kept;
  for (const uint32_t id : lethal_)
  {
    (keep.count(id) != 0 ? kept : withdrawn).push_back(id);
  }
  withdrawn_.insert(withdrawn.begin(), withdrawn.end());
  for (auto it = directions_.begin(); it != directions_.end();)
  {
    it = keep.count(it->first) != 0 ? std::next(it) : directions_.erase(it);  // retries afresh
  }
  lethal_ = kept;
  return withdrawn;
}

LineUps::LineUps(int max_back_offs, double moved_distance)
  : max_back_offs_(max_back_offs), moved_distance_(moved_distance)
{
}

void LineUps::reset()
{
  tries_.clear();
}

bool LineUps::backedOff(uint32_t id, const Eigen::Vector2d& direction, const Eigen::Vector2d& centroid)
{
  Tries& tries = tries_[id];
  if (tries.back_offs == 0 || tries.direction.dot(direction) <= kCos45 ||
      (centroid - tries.centroid).norm() >= moved_distance_)
  {
    tries = { direction, centroid, 0 };
  }
  if (max_back_offs_ <= 0 || ++tries.back_offs < max_back_offs_)
  {
    return false;
  }
  tries.back_offs = 0;
  return true;
}

int LineUps::count(uint32_t id) const
{
  const auto it = tries_.find(id);
  return it == tries_.end() ? 0 : it->second.back_offs;
}

}  // namespace swipebot_planner
