// ROS-free push supervisor: a pure state machine driven by (observation, now). It decides the navigation
// mode, watches the filtered wheel current and the progress while pushing, and aborts a stalled push.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace swipebot_planner
{
/** Values equal swipebot_msgs/NavigationState MODE_* (the ROS ring copies them). */
enum class Mode : uint8_t
{
  kIdle = 0,
  kFollowing = 1,
  kApproaching = 2,
  kPushing = 3,
  kBackingOff = 4,
  kReplanning = 5,
  kSucceeded = 6,
  kFailed = 7,
};
const char* modeName(Mode mode);

struct SupervisorParams
{
  double push_start_distance = 0.3;    // m along the path before an object's zone where pushing begins
  double current_ratio = 0.9;          // stall when the filtered current exceeds ratio * limit ...
  double current_hold_time = 0.5;      // s ... for longer than this
  double current_filter_tau = 0.1;     // s, first-order low-pass on max(left, right)
  double default_current_limit = 8.0;  // A, used when the message's limit is not positive
  double progress_timeout = 4.0;       // s: pushing without moving progress_distance in this time stalls too
  double progress_distance = 0.05;     // m
  double stuck_timeout = 8.0;          // s: following/approaching/pushing without moving progress_distance in this
                                       //   time, whatever was commanded (turning, stopped by the look-ahead check)
  double oscillation_timeout = 20.0;   // s: following/approaching without getting oscillation_distance away from
  double oscillation_distance = 0.5;   //   m where this began is oscillating (move_base's pair; 0 s = off)
  int max_recoveries = 8;              // back-offs while following/approaching (stuck, oscillating) without getting
  double recovery_distance = 1.0;      //   m from where the first was, nor pushing, before the goal is aborted
                                       //   (move_base's recoveries running out; 0 = never)
  double contact_distance = 0.2;       // m: a push that stalls with the robot's rim farther than this from the
                                       //   object's footprint is held by something else (a wall it scraped on the
                                       //   way to the object): a back-off as while approaching, nothing reported
  double contact_current_ratio = 0.5;  // a push that stalls for lack of progress with the filtered current never above
                                       //   this * limit during the push pressed against nothing (the robot stopped or
                                       //   turned in place): reported with Decision::pressed false
  double contact_step_current = 0.0;   // A: a push (robot at the object, driving it on) whose filtered current rises
                                       //   this far above the push's own level for current_hold_time ran the object
  double contact_step_tau = 1.5;       //   into something (a neighbour it hides): stopped, nothing reported, while
                                       //   Observation::contact_step_check. The level: the mean over the first tau
                                       //   s after the object got under way (its centroid 0.1 m from where it was
                                       //   when the rim came within contact_distance), then following the current
                                       //   with time constant tau s. 0 A = off, the default: at 0.5 A, corridors
                                       //   50-99 lost 3 runs where it fired and gained none (session 19)
  double back_off_distance = 0.4;      // m reversed after an aborted push
  double back_off_speed = 0.15;        // m/s
  double back_off_timeout = 5.0;       // s: give up reversing (e.g. blocked behind) after this
  std::string validate() const;
};

/** What the node observed this cycle. */
struct Observation
{
  double now = 0.0;  // s (ROS time, sim time in simulation)
  bool has_goal = false;
  bool goal_reached = false;
  bool has_path = false;
  bool plan_failed = false;         // the latest plan failed (the node keeps the reason)
  uint32_t path_object = 0;         // object whose zone the path enters next (or the robot is in), 0 = none
  double distance_to_object = 0.0;  // m along the path to that zone, 0 when inside
  double object_gap = 0.0;          // m from the robot's rim to that object's footprint (0 when touching)
  bool driving = false;             // the last command asked for forward/backward motion (not just turning)
  bool currents_valid = false;
  double current = 0.0;                  // A, max(left, right)
  double current_limit = 0.0;            // A, the driver's limit from the message
  Eigen::Vector2d position{ 0.0, 0.0 };  // m, map frame
  std::string push_hazard;               // non-empty while pushing: the push would drive the object towards something
                                         //   it must not touch (a fragile object); the supervisor backs off at once
  bool contact_step_check = false;       // while pushing: a rise of the current above the push's level stops it
                                         //   (the node: not when this way was stopped so before)
  bool object_valid = false;             // object_centroid is the tracked centroid of path_object
  Eigen::Vector2d object_centroid{ 0.0, 0.0 };  // m, map frame
};

struct Decision
{
  Mode mode = Mode::kIdle;
  uint32_t pushed_object = 0;  // object approached or pushed, 0 = none
  bool pushing = false;        // apply the push speed
  bool reverse = false;        // drive straight back at back_off_speed
  bool stop = false;           // command zero velocity
  bool replan_now = false;
  bool report_too_heavy = false;  // this cycle: report heavy_object as too heavy
  uint32_t heavy_object = 0;
  bool pressed = true;  // with report_too_heavy: the push pressed the object (false: a stall for lack of progress with
                        //   the current never above contact_current_ratio * limit, its weight unknown)
  bool oscillating = false;   // this cycle: the robot dithered in place approaching pushed_object (0 = none)
  bool hazard = false;        // this cycle: the push of pushed_object stopped for Observation::push_hazard (reason)
  bool contact_step = false;  // this cycle: the push of pushed_object stopped on a rise of the current (reason)
  uint32_t approached = 0;    // this cycle: a back-off (stuck, oscillating) began while approaching this object (the
                              //   next on the path; 0 = none)
  std::string reason;         // why the robot backs off, e.g. "current 9.8 A > 7.2 A for 0.6 s", or (mode failed)
                              // why it gave up, e.g. "stuck: 9 back-offs ..."; empty for a failed plan
};

class PushSupervisor
{
public:
  explicit PushSupervisor(const SupervisorParams& params = SupervisorParams());
  /** Forget everything (new goal). */
  void reset();
  Decision update(const Observation& obs);
  Mode mode() const
  {
    return mode_;
  }
  double filteredCurrent() const
  {
    return filtered_current_;
  }
  const SupervisorParams& params() const
  {
    return params_;
  }

private:
  /** Stop and reverse; report = tell the costmap the pushed object is too heavy. */
  Decision backOff(const Observation& obs, const std::string& reason, bool report);
  /** A stalled push (reason): backOff reporting the object, or recover() when the robot is not at it. */
  Decision stall(const Observation& obs, const std::string& reason);
  /** A back-off while following/approaching (reason): backOff, or mode failed once max_recoveries ran out.
   *  approached: the object the robot was on its way to (Decision::approached of the back-off; 0 = none). */
  Decision recover(const Observation& obs, const std::string& reason, uint32_t approached);
  void resetProgress(const Observation& obs);
  /** True when asked to drive but moved less than progress_distance for progress_timeout. */
  bool stalled(const Observation& obs);
  /** True when moved less than progress_distance for stuck_timeout, whatever was commanded. */
  bool stuck(const Observation& obs);
  /** True when not oscillation_distance away from where the oscillation clock started for oscillation_timeout. */
  bool oscillating(const Observation& obs);
  /** True when, at the object and driving it on, the filtered current has stood contact_step_current above the
   *  push's level for current_hold_time (reason set); takes and follows the level otherwise (from when the object,
   *  pressed, got under way: the last of contact_distance is closed at the free-driving current). dt: s since the
   *  last update. */
  bool contactStep(const Observation& obs, double dt, std::string* reason);
  /** Start time of the no-progress run that stalled (driving) or got stuck, -1 when neither. */
  double noProgressSince(const Observation& obs);
  Decision classify(const Observation& obs);

  SupervisorParams params_;
  Mode mode_ = Mode::kIdle;
  double last_now_ = -1.0;
  double filtered_current_ = 0.0;
  uint32_t pushed_object_ = 0;
  double over_since_ = -1.0;
  double over_peak_ = 0.0;
  double push_peak_current_ = 0.0;              // highest filtered current since this push began
  static constexpr double kUnderWay = 0.1;      // m the object's centroid moves once the robot presses it (contactStep)
  double contact_since_ = -1.0;                 // when the robot began driving the object on (contactStep), -1 = not
  Eigen::Vector2d contact_object_{ 0.0, 0.0 };  // the object's centroid then
  double level_since_ = -1.0;                   // when it got under way (moved kUnderWay), -1 = not yet
  double level_ = 0.0;                          // A: the push's current level (contactStep)
  double level_sum_ = 0.0;                      // ... summed over its first contact_step_tau s under way
  int level_count_ = 0;
  double step_since_ = -1.0;  // when the current rose above the level, -1 = not
  double step_peak_ = 0.0;
  Eigen::Vector2d progress_position_{ 0.0, 0.0 };
  double progress_time_ = 0.0;
  Eigen::Vector2d stuck_position_{ 0.0, 0.0 };
  double stuck_time_ = 0.0;
  Eigen::Vector2d oscillation_position_{ 0.0, 0.0 };
  double oscillation_time_ = 0.0;
  int recoveries_ = 0;                          // recover() back-offs since the robot last got anywhere
  Eigen::Vector2d recovery_start_{ 0.0, 0.0 };  // where the first of them was
  Eigen::Vector2d back_off_start_{ 0.0, 0.0 };
  double back_off_time_ = 0.0;
};

/**
 * Tells a jammed push from a too-heavy object when a push stalls. The current rises the same way in both;
 * what differs is that a light object moved before it stalled (against a wall or a neighbour the camera
 * could not see past it), while a too-heavy one never did — unless something right ahead of it held it from
 * the start (blocked). A jam is remembered as the direction the object
 * moved, so that the next push of it goes another way (pushDirection's jammed directions). A push redirected
 * because it drove the object ahead along the plan (movedFar) is remembered the same way but is no jam: it
 * does not count towards max_jams, and the push it ends keeps its start (a stall right after it moved far).
 */
class JamMemory
{
public:
  /** jam_distance: m the object's centroid must have moved since its push began for a stall to be a jam;
   *  max_jams: jams per object before a stall counts as too heavy after all (0 = every stall is too heavy);
   *  max_jams_moved: the same for an object that has moved jam_distance in a push of this goal (it is light
   *  enough: its stalls are jams, see wedged()); -1 = max_jams. */
  JamMemory(double jam_distance = 0.2, int max_jams = 2, int max_jams_moved = -1);
  void configure(double jam_distance, int max_jams, int max_jams_moved = -1);
  /** Forget everything (new goal). */
  void reset();
  /** While pushing object id: its centroid when this push began is kept (the first call since the push began);
   *  once it is jam_distance from there, the object has moved under a push of this goal (movedBefore). */
  void pushing(uint32_t id, const Eigen::Vector2d& centroid);
  /** Not pushing (any more): the next push of any object begins afresh. */
  void notPushing();
  /**
   * A push of id stalled with its centroid now at centroid: true when it is a jam (moved at least jam_distance
   * since the push began, fewer than max_jams so far), remembering the direction it moved; false when the
   * object is too heavy. Either way the next push starts afresh. moved (optional): m it moved.
   */
  bool stalled(uint32_t id, const Eigen::Vector2d& centroid, double* moved = nullptr);
  /**
   * A push of id along direction (unit) stalled without moving it, with an obstacle right ahead of it (pushBlocked):
   * true when that counts as a jam (fewer than max_jams so far), remembering direction; false when the stall
   * counts as too heavy after all — also when direction is within 45 degrees of a jam or avoided direction of id
   * (jammed()): the push went that way again because no other was left, and held again it has nowhere to go from
   * here. Call after stalled() returned false.
   */
  bool blocked(uint32_t id, const Eigen::Vector2d& direction);
  /**
   * A push of id along direction (unit) stalled without moving it, and nothing is seen right ahead of it: true when
   * it moved jam_distance under an earlier push of this goal (so it is not too heavy: something unseen holds it
   * this way, it is wedged) and jams are left (max_jams_moved), remembering direction as a jam; false when the
   * stall counts as too heavy, also when direction repeats a jammed one (as blocked()). Call after stalled() and
   * blocked() returned false.
   */
  bool wedged(uint32_t id, const Eigen::Vector2d& direction);
  /** id moved at least jam_distance within one push of this goal. */
  bool movedBefore(uint32_t id) const;
  /**
   * While pushing id: true once its centroid has moved distance since this push began (or since the last true),
   * with direction the unit direction it moved, and fewer than max_jams jams so far. The caller decides whether
   * that is a push driving the object ahead instead of out of the way (avoid) or one to carry on with. The
   * start that stalled() measures from stays where this push began.
   */
  bool movedFar(uint32_t id, const Eigen::Vector2d& centroid, double distance, Eigen::Vector2d* direction);
  /** Remember direction (unit) as a jammed push of id, like a stall after it moved (counts towards max_jams). */
  void addJam(uint32_t id, const Eigen::Vector2d& direction);
  /** Remember direction (unit) as one not to push id in again, without counting a jam (a redirected push, the
   *  push direction of a jam that moved the object another way). */
  void avoid(uint32_t id, const Eigen::Vector2d& direction);
  /** Unit directions not to push id in again: its jams and avoided directions so far (empty when none). */
  const std::vector<Eigen::Vector2d>& jammed(uint32_t id) const;

private:
  /** Fewer than max_jams (max_jams_moved once it moved) jams of id so far. */
  bool jamsLeft(uint32_t id) const;
  /** The push of id ended (a stall was classified): the next one begins afresh. */
  void endPush(uint32_t id);

  double jam_distance_;
  int max_jams_;
  int max_jams_moved_;
  std::map<uint32_t, Eigen::Vector2d> start_;              // centroid where the current push of the object began
  std::map<uint32_t, Eigen::Vector2d> lap_;                // ... or where movedFar last returned true
  std::map<uint32_t, std::vector<Eigen::Vector2d>> jams_;  // directions not to push in again
  std::map<uint32_t, int> jam_count_;                      // jams among them (addJam, stalled, blocked, wedged)
  std::set<uint32_t> moved_;                               // objects that moved jam_distance in a push
};

/**
 * Too-heavy verdicts of a goal, given another chance when they leave no way to the goal. A stall proves an object
 * too heavy only the way it was pushed: something unseen (a wall or another object beyond it, a snag) holds a light
 * object the same way. When no path is left with the objects found too heavy lethal, the one found last with retries
 * left is pushed again another way (the directions of its stalls are avoided); one found too heavy max_retries + 1
 * times stays lethal. A heavy object that blocks nothing is never retried: a way round it is planned instead.
 */
class HeavyVerdicts
{
public:
  /** max_retries: times a verdict may be withdrawn per object and goal (0 = never). */
  explicit HeavyVerdicts(int max_retries = 1);
  /** Forget everything (new goal). */
  void reset();
  /** id was found too heavy by a push along direction (unit): lethal until retry() withdraws the verdict. */
  void found(uint32_t id, const Eigen::Vector2d& direction);
  /**
   * No way is left: withdraw the verdict on the object found last that has retries left and return it, with the
   * directions (unit) it stalled in so far, to avoid; 0 (and directions untouched) when none has.
   */
  uint32_t retry(std::vector<Eigen::Vector2d>* directions);
  /** id's verdict was withdrawn by retry() and it has not been found too heavy since: treat it as movable. */
  bool withdrawn(uint32_t id) const;
  /** Times id was found too heavy this goal. */
  int count(uint32_t id) const;
  /** The verdicts in force (found, not withdrawn since), in the order found. */
  const std::vector<uint32_t>& inForce() const
  {
    return lethal_;
  }
  /**
   * The planner starts the goal over: every verdict in force but those in keep is withdrawn (withdrawn() true), and
   * every object but those has its count and retries afresh; the kept ones stay in force with their count and stall
   * directions. Returns the withdrawn ids, in the order found.
   */
  std::vector<uint32_t> startOver(const std::set<uint32_t>& keep);

private:
  int max_retries_;
  std::vector<uint32_t> lethal_;  // verdicts in force, in the order found (latest last)
  std::map<uint32_t, std::vector<Eigen::Vector2d>> directions_;
  std::set<uint32_t> withdrawn_;
};

/**
 * Back-offs on the way to an object's pre-push pose, counted per push direction. The oscillation window catches a
 * way in that is not there only while one latch of the direction spans it; stuck back-offs (8 s) in between restart
 * the window (random:52, session 23: 8 back-offs and 83 s before "cannot be lined up behind"). Counted instead, the
 * way in is given up after max_back_offs of them. A push that moved the object counts afresh; one that stalled short
 * of it (random:57: the robot 0.27 m short, held by something else) is another back-off on the way in.
 */
class LineUps
{
public:
  /** max_back_offs: back-offs per object and direction before it is given up (0 = never); moved_distance: m the
   *  object's centroid moves between two back-offs for the count to start afresh (a push got it under way). */
  explicit LineUps(int max_back_offs = 3, double moved_distance = 0.2);
  /** Forget everything (new goal). */
  void reset();
  /**
   * The robot backed off on the way to the pre-push pose of a push of id along direction (unit), id's centroid now
   * at centroid: true when that makes max_back_offs for this direction (within 45 degrees of the one counted) with
   * the object within moved_distance of where it was at the first of them; another direction, or the object moved,
   * counts afresh. Given up, the count starts again from zero.
   */
  bool backedOff(uint32_t id, const Eigen::Vector2d& direction, const Eigen::Vector2d& centroid);
  /** Back-offs counted for id's current direction. */
  int count(uint32_t id) const;

private:
  struct Tries
  {
    Eigen::Vector2d direction;  // unit
    Eigen::Vector2d centroid;   // the object's, at the first back-off counted
    int back_offs = 0;
  };
  int max_back_offs_;
  double moved_distance_;
  std::map<uint32_t, Tries> tries_;
};

}  // namespace swipebot_planner
