// ROS ring of the planner: message <-> core conversions, parameter loading and the PlannerRos node class
// (move_base action server, control loop, state/markers/feedback publishing).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <swipebot_msgs/NavigationState.h>
#include <swipebot_msgs/SemanticObjectArray.h>
#include <swipebot_msgs/WheelCurrents.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "swipebot_planner/astar_planner.h"
#include "swipebot_planner/look_recovery.h"
#include "swipebot_planner/path_tools.h"
#include "swipebot_planner/pure_pursuit.h"
#include "swipebot_planner/push_outcome.h"
#include "swipebot_planner/push_supervisor.h"
#include "swipebot_planner/rotate_recovery.h"
#include "swipebot_planner/search_grid.h"

namespace swipebot_planner
{
/** The node's own parameters (config/planner_node.yaml documents every key). */
struct NodeParams
{
  std::string global_frame = "map";
  std::string robot_frame = "base_link";
  double control_rate = 20.0;             // Hz
  double replan_period = 1.0;             // s between replans while following (pushing replans every cycle)
  double state_rate = 2.0;                // Hz, /planner/state heartbeat (also published on every change)
  double marker_rate = 10.0;              // Hz
  double costmap_timeout = 1.0;           // s without /costmap/combined -> stop
  double odom_timeout = 1.0;              // s without /odom -> stop
  double currents_timeout = 1.0;          // s without /wheel_currents -> stop
  double goal_timeout = 300.0;            // s per goal, 0 = none ("timed out")
  double failure_patience = 1.0;          // s a plan may keep failing (costmap catching up) before the goal aborts
  double collision_check_distance = 0.6;  // m of path ahead checked for lethal cells
  double shortcut_max_segment = 2.0;      // m, longest straight segment of path post-processing
  double plan_hysteresis = 0.1;           // a replan keeps the route still open unless a fresh one costs this fraction
                                          //   less than what is left of it (0 = always the fresh one)
  bool align_push = true;                 // approach a pushed object from behind, push through its centroid
  double push_run_up = 0.5;               // m of straight run-up on the push line before the object's zone
  double push_lateral_tolerance = 0.1;    // m off the push line still counted as lined up
  double push_wall_clearance = 0.15;      // m: the pre-push pose slides sideways (at most a quarter of the object's
                                          //   width) to keep the robot's rim this far off lethal cells (0 = off)
  double push_snap_angle = 0.5;           // rad: push directions this close to a face normal push square onto it
  double push_sweep_distance = 0.5;       // m: a face whose push drives the object into an obstacle this soon loses
  double push_jam_distance = 0.2;         // m: a stalled push after the object moved this far is a jam, not too heavy
  int push_max_jams = 2;                  // jams per object (each pushes it another way next) before too heavy
  int push_max_jams_moved = 4;            // the same for an object that moved push_jam_distance in a push
  int push_max_line_ups = 3;              // back-offs on the way to one pre-push pose (one direction) before that way
                                          //   in is given up like one dithered at for oscillation_timeout (0 = off)
  double push_redirect_distance = 1.0;    // m pushed along one direction, plan still through it: push another way
  double push_block_distance = 0.15;      // m: an obstacle this close ahead of an object that stalled unmoved blocks it
  int push_heavy_retries = 1;             // times per object a verdict that blocks the goal is withdrawn
  int restarts = 0;                       // times per goal the planner starts over when no path is left and a
                                          //   too-heavy verdict is in doubt (startOver); 0 = off (no measured gain)
  double push_fragile_clearance = 0.15;   // m a pushed object is kept from fragile objects' footprints ...
  double push_fragile_lookahead = 0.2;    // m ... checked this far ahead along the push (0 = off)
  double push_goal_clearance = 0.3;       // m: a push bringing the object this near the goal is redirected (0 = off)
  double back_off_fragile_clearance = 0.1;  // m: a back-off stops before the robot's disc comes this near a fragile
                                            //   object (and nearer than it is); 0 = off
  double back_off_clearance = 0.05;  // m: nor nearer than this to an obstacle cell behind the disc's centre that gets
                                     //   nearer (reverseBlocked: what the ray behind the centre misses); 0 = off
  double back_off_turn_max = 1.05;   // rad: a refused back-off turns the robot in place up to this far, the smallest
                                     //   turn that frees the reverse (backOffTurn); 0 = off (wait for the timeout)
  bool back_off_face_away = true;    // refused at every turn too, the robot turns in place to face away from what
                                     //   its rim touches (escapeHeading) and then replans; false: it waits still
  double contact_turn_clearance = 0.05;  // m: a move along the heading bringing the rim nearer than this to an
                                         //   obstacle cell that gets nearer, where one along the line to the lookahead
                                         //   point does not, turns the robot on the spot first (PurePursuit::compute's
                                         //   presses); 0 = off
  double push_outcome_distance = 3.0;    // m: a new push is looked ahead this far for a way past the object (0 = off)
  double push_outcome_step = 0.25;       // m between the pushed places looked at
  bool push_outcome_seen_only = true;    // the look-ahead counts only ways through space the costmap has seen
                                         //   (unknown cells blocked; none looked for while the goal is unseen)
  bool push_outcome_unveil = false;      // ... except what tracked objects hide and the goal's neighbourhood
  bool push_outcome_frontier = false;    // while the goal is unseen: look ahead (what tracked objects hide free) to
                                         //   where the plan leaves the seen space instead of pushing as planned
  double push_outcome_frontier_min = 0.5;  // m of plan past the object's zone that must be seen to look ahead so
  bool push_outcome_on_sight = true;   // a push decided while the goal was unseen (as planned) is looked ahead again,
                                       //   from where the object is, once the goal comes into view during it
  double push_outcome_recheck = 0.25;  // m: a push released as planned (no push of the object opens a way and there is
                                       //   no way round) is looked ahead again each time the object has been pushed
                                       //   this far on from where it was last looked at, on the costmap as it is then
                                       //   (0 = off: never looked at again for the goal)
  double push_outcome_off_face_angle = 0.26;  // rad: when no face opens a way, pushes along the plan's crossing and
                                              //   towards the goal this far from every face tried are (0 = off)
  bool push_outcome_other_faces = true;  // then the faces not looked at yet (a short push sideways, against a wall)
                                         //   whose pre-push pose is free
  double push_outcome_other_faces_max_angle = 2.1;  // rad: those at most this far from the plan's crossing (about
                                                    //   120 degrees; in (pi/2, pi])
  double push_outcome_soonest = 0.5;  // m: a push that opens a way only after more than this is weighed against the
                                      //   pushes looked at after it; the one opening a way soonest is taken (0 = off)
  double push_outcome_tight_step = 0.0;      // m: when no push opens a way, the pushes looked at are looked at again in
                                             //   these finer steps with no room to spare (the pushed object not grown)
                                             //   before the object is released (0 = off, the default: no measured gain)
  double push_outcome_tight_distance = 1.0;  // m: the farthest push that second look sweeps the object
  bool push_outcome_other_route = true;      // when no push opens a way and every way round pushes another object: go
                                             //   round through the first of them if a push of it opens a way
  bool push_peek = true;                     // while the goal is unseen, look past an object from beside its front face
                                             //   before its first push (peekViews): what it hides comes into view first
  double push_peek_clearance = 0.15;         // m: the robot's rim off the object's side there
  double push_peek_max_distance = 3.0;       // m: the longest drive there that is made (a push-free one only)
  double push_peek_timeout = 20.0;           // s: a look not done by then is given up
  std::string validate() const;
};

/** All parameters of planner_node, grouped as the core structs. */
struct PlannerConfig
{
  NodeParams node;
  SearchGridParams grid;
  AStarParams astar;
  PurePursuitParams pursuit;
  SupervisorParams supervisor;
  RotateRecoveryParams rotate_recovery;
  LookRecoveryParams look_recovery;
  std::map<uint8_t, double> keep_out;  // m by class id: keep_out_m of the fragile classes (~semantic_classes)
  std::string validate() const;
};

/**
 * Load ~parameters into a config (defaults for missing keys), and the fragile classes' keep-outs from the
 * ~semantic_classes file (swipebot_msgs' by default; a SemanticClassesError names a bad one).
 */
PlannerConfig loadConfig(const ros::NodeHandle& pnh);

/** OccupancyGrid (costmap_2d publisher scale) -> CostGrid; false (with reason) when malformed or rotated. */
bool fromMsg(const nav_msgs::OccupancyGrid& msg, CostGrid* grid, std::string* reason);
MovableObject fromMsg(const swipebot_msgs::SemanticObject& msg);
nav_msgs::Path toMsg(const Path& path, const std::string& frame, const ros::Time& stamp);

class PlannerRos
{
public:
  /** Topics resolve in nh's namespace (the node runs in the root one); config comes from loadConfig(~). */
  PlannerRos(ros::NodeHandle nh, const PlannerConfig& config);

private:
  using ActionServer = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

  void costmapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void backgroundCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void objectsCallback(const swipebot_msgs::SemanticObjectArray::ConstPtr& msg);
  void odomCallback(const nav_msgs::Odometry::ConstPtr& msg);
  void currentsCallback(const swipebot_msgs::WheelCurrents::ConstPtr& msg);
  void simpleGoalCallback(const geometry_msgs::PoseStamped::ConstPtr& msg);
  void goalCallback();
  void preemptCallback();
  void controlCallback(const ros::TimerEvent& event);

  void rebuildGrid();
  bool lookupPose(Pose2D* pose);
  /** Plan from the robot to the goal; false when the plan failed (status in last_status_). */
  bool replan(const Pose2D& pose, const ros::Time& now);
  /** A* from start to goal, shortcut, from the exact start (and goal unless it escaped); status on failure. */
  PlanStatus planPath(AStarPlanner* planner, const Eigen::Vector2d& start, const Eigen::Vector2d& goal, Path* path);
  /** The same on another grid than grid_ (a cached search of planner must not be of grid_: invalidate it). */
  PlanStatus planPath(AStarPlanner* planner, const SearchGrid& grid, const Eigen::Vector2d& start,
                      const Eigen::Vector2d& goal, Path* path);
  /** The latest /costmap/objects entry with this id; nullptr when none (or id 0). */
  const swipebot_msgs::SemanticObject* findObject(uint32_t id) const;
  /** The fresh plan, or what is left of route_ from start while it is open and within plan_hysteresis of it. */
  Path chooseRoute(const Eigen::Vector2d& start, Path fresh) const;
  /** Seconds since the push direction of object id was latched (latched_since_); -1 when none is. */
  double latchedFor(uint32_t id, const ros::Time& now) const;
  /** Footprints of the tracked objects other than id (pushDirection, pushBlocked, pushRoom). */
  std::vector<std::vector<Eigen::Vector2d>> otherFootprints(uint32_t id) const;
  /** A stalled push of object by the robot facing heading (unit): an obstacle within push_block_distance ahead of
   *  the object along heading (pushBlocked: lethal cells, other tracked objects) held it. */
  bool heldByObstacle(const swipebot_msgs::SemanticObject& object, const Eigen::Vector2d& heading) const;
  /** Pushing object with the robot facing heading (unit): why the next push_fragile_lookahead would bring it nearer
   *  than push_fragile_clearance to a fragile tracked object (sweepApproaches), empty when it would not. */
  std::string fragileAhead(const swipebot_msgs::SemanticObject& object, const Eigen::Vector2d& heading) const;
  /** The pre-push pose behind movable for a push along direction (prePushPose with the node's run-up, wall
   *  clearance and the robot's radius). */
  PrePush prePushFor(const MovableObject& movable, const Eigen::Vector2d& direction) const;
  /** A* from robot to pre's run-up into *path (status in *status): true when pre is free and the path ends on the
   *  run-up itself (not on a free cell the goal escaped to). */
  bool approachPrePush(const Eigen::Vector2d& robot, const PrePush& pre, Path* path, PlanStatus* status);
  /**
   * Replace the crossing of the next pushed object's zone in path_ by a straight push through its centroid,
   * reached via a pre-push pose behind it (A* to the start of the run-up) unless the robot is on the line
   * already. Leaves path_ as it is when there is no such object or no way to line up.
   */
  void alignPush(const Eigen::Vector2d& robot);
  /** The push drives the object ahead of the robot along ahead instead of out of the way (why: it moved
   *  push_redirect_distance with the plan still through it, or it is being pushed onto the goal): push it another
   *  way when another face pushes clear, has room and a place behind it the robot (at robot) can get to (redirectSide;
   *  ahead avoided from now on) and return true, else carry on. */
  bool redirectPush(const swipebot_msgs::SemanticObject& object, const Eigen::Vector2d& ahead,
                    const Eigen::Vector2d& robot, const char* why);
  /** Pushing object with the robot facing heading (unit): its footprint swept push_sweep_distance on comes nearer
   *  than push_goal_clearance to the goal point, and nearer than it is now. */
  bool pushedOntoGoal(const swipebot_msgs::SemanticObject& object, const Eigen::Vector2d& heading) const;
  /** The look-ahead's world: world_, with push_outcome_unveil what tracked objects hide from robot and goal's
   *  neighbourhood free (PlanningWorld::unveiled). */
  PlanningWorld lookAheadWorld(const Eigen::Vector2d& robot, const Eigen::Vector2d& goal) const;
  /**
   * A new push of object id along *direction, with the robot at robot: does some push of up to push_outcome_distance
   * open a way past it to the goal (pushOutcome)? If not, the other faces within 90 degrees of the crossing are looked
   * at; the first that does replaces *direction (the first way is avoided), and how far it must go is kept
   * (way_opens_: pushed that far, the object is set aside and the robot goes round it). When none does and the
   * planner's cheapest way round the object pushes nothing else, it is set aside (set_aside_: blocked for the planner,
   * so that the replan goes round it) and the result is false; otherwise it is pushed as planned and not looked at
   * again for this goal. While the goal is unseen it is pushed as planned, or with push_outcome_frontier the way looked
   * for leads to where the plan leaves the seen space (lastSeenOnPath; what tracked objects hide counted as seen) and
   * pushes nothing else, and a verdict neither sets the object aside nor releases it. With keep_open a first direction
   * that opens a way is taken however far it must go (not weighed against later ones, push_outcome_soonest).
   */
  bool pushOpensWay(uint32_t id, const Eigen::Vector2d& robot, Eigen::Vector2d* direction, bool keep_open = false);
  /** Pushing object (pushed as planned while the goal was unseen) with the robot at robot, the goal now in view: the
   *  push looked ahead again (pushOpensWay) from where the object is; another direction it finds is the push from now
   *  on (alignPush lines up for it), and one it sets aside is gone round (push_outcome_on_sight). */
  void pushOnSight(const swipebot_msgs::SemanticObject& object, const Eigen::Vector2d& robot);
  /** Pushing object, released as planned (no push of it opened a way, no way round; its id in released_at_),
   *  push_outcome_recheck on from where it was last looked at: the push looked ahead again (pushOpensWay, keep_open)
   * from where the object is, on the costmap as it is now, with what the robot saw while lining up and pushing
   * (random:97, session 37: 0.26 m on, a way round through the next object was found). Another direction it finds is
   * the push from now on, one it sets aside is gone round, and none releases it again from where it is. */
  void pushReleasedAgain(const swipebot_msgs::SemanticObject& object, const Eigen::Vector2d& robot);
  /** The push of object id latched for the goal (push_dirs_), zero when none is (pushed along the plan). */
  Eigen::Vector2d latchedPush(uint32_t id) const;
  /** Pushing object id along direction with the robot at robot: pushOpensWay again, keeping a push under way that
   *  opens a way however late (keep_open); another direction it finds is the push from now on (switchPush), and one it
   *  sets aside is gone round (pushOnSight, pushReleasedAgain). */
  void lookAheadAgain(uint32_t id, const Eigen::Vector2d& robot, Eigen::Vector2d direction);
  /** Object id is pushed along direction (unit) from now on, latched anew: alignPush lines up for it at the next
   *  replan, which is due (redirectPush, pushOnSight). */
  void switchPush(uint32_t id, const Eigen::Vector2d& direction);
  /** The look-ahead of object id found a way past it (why, for the log): an object set aside on trial, whose way round
   *  leads through id (push_outcome_other_route), stays set aside. */
  void otherRouteFound(uint32_t id, const char* why);
  /** Object id blocked for the planner (set_aside_), the grid rebuilt and a replan due: the plan goes round it. */
  void setAside(uint32_t id);
  /** The object set aside on trial is pushed as planned after all (released; the next replan plans through it). */
  void endOtherRoute();
  /**
   * Before the first push of movable (id) along direction, with the goal in unseen space and the robot at robot: a
   * drive to the nearer of the places beside its front face (peekViews) that the robot reaches within
   * push_peek_max_distance without pushing anything, to face along the push there (push_peek). True (path_ leads
   * there) when one starts; otherwise, or once it has been looked past, false.
   */
  bool startPeek(uint32_t id, const MovableObject& movable, const Eigen::Vector2d& direction,
                 const Eigen::Vector2d& robot);
  /** At a replan during a look past an object: path_ to its place again and true; false when the look ended
   *  (push_peek_timeout, no push-free way there any more). */
  bool continuePeek(const Eigen::Vector2d& robot);
  /** The search grid with every movable object blocked (allow_push off), grown by footprint_margin: the ways that
   *  push nothing. */
  SearchGrid peekGrid() const;
  /** A* on grid (peekGrid) to a place to look from (its length in *length), no longer than push_peek_max_distance,
   *  ending within the goal tolerance of it. */
  bool peekPath(const SearchGrid& grid, const Eigen::Vector2d& robot, const Eigen::Vector2d& from, Path* path,
                double* length);
  /** The look past peek_'s object is over (how says why, for the log): it is pushed as decided from now on. */
  void endPeek(const char* how);
  /** No path (the turn in place spent) or a goal in an obstacle: drive to look at the obstacle that closes the way
   *  or stands on the goal (look_recovery): the first lethal cell of the relaxed way to the goal (relaxedGrid,
   *  obstacleView), none looked at this goal. True (path_ leads to where to look from) when a look starts. */
  bool startLook(const Eigen::Vector2d& robot);
  /** At a failed replan during a look: path_ to where to look from again and true; false when the look ended
   *  (look_recovery_timeout, no way there any more). */
  bool continueLook(const Eigen::Vector2d& robot);
  /** The look is over (how says why, for the log): its obstacle counts as looked at, and a replan is due. */
  void endLook(const char* how);
  /** The angular speed that turns the robot on the spot by error (rad), as the pursuit turns on the spot. */
  double turnInPlace(double error) const;
  /** No path is left, or the goal lies in an obstacle (status says which; an object found too heavy beside the
   *  goal puts it in its lethal zone): withdraw the latest too-heavy verdict with retries left
   *  (HeavyVerdicts::retry), tell the costmap the object is movable again and push it another way next. False
   *  when no verdict can be withdrawn. */
  bool retryHeavy(const ros::Time& now, PlanStatus status);
  /**
   * The last recovery, after retryHeavy and the look (move_base's aggressive reset, for what the planner learned):
   * no path is left (status), and a too-heavy verdict in force is in doubt -- its object moved under a push of this
   * goal (so it is light: something held it), or the robot never reached its pre-push pose (nothing pushed it at
   * all). Then, restarts times per goal, the goal starts over from where the robot is: the doubtful verdicts are
   * withdrawn (the costmap hears STATE_MOVABLE) and this goal's jams, ways in given up, objects set aside or released
   * and obstacles looked at are forgotten. Verdicts of objects that stalled the drive without ever moving stay, and so
   * do the fragile stops (the directions a push was stopped short of a fragile object are never pushed again).
   * False when no verdict is in doubt or the restarts ran out.
   */
  bool startOver(const ros::Time& now, PlanStatus status);
  /** Forget what this goal taught the planner (the pushes, jams, looks, recoveries; not the too-heavy verdicts). */
  void forgetGoalMemory();
  void publishFeedback(const ros::Time& now, uint32_t id, uint8_t state, const std::string& reason);
  void finish(bool success, const std::string& text);
  void stopRobot();
  void publishCommand(const Velocity2D& cmd);
  void publishState(const ros::Time& now, bool force);
  void publishMarkers(const ros::Time& now, const Eigen::Vector2d& lookahead, bool has_lookahead);
  std::string staleInputs(const ros::Time& now) const;

  PlannerConfig config_;
  ros::NodeHandle nh_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber costmap_sub_, background_sub_, objects_sub_, odom_sub_, currents_sub_, simple_goal_sub_;
  ros::Publisher cmd_pub_, plan_pub_, state_pub_, marker_pub_, feedback_pub_, action_goal_pub_;
  std::unique_ptr<ActionServer> server_;
  ros::Timer timer_;

  AStarPlanner planner_;
  AStarPlanner approach_planner_;  // to pre-push poses (keeps planner_'s search for the goal)
  AStarPlanner outcome_planner_;   // look-ahead of pushes (pushOpensWay)
  PlanningWorld world_;            // what grid_ was built from (hypothetical grids of pushes)
  std::set<uint32_t> set_aside_;   // blocked while a way round exists: no push opens a way past them,
                                   //   or pushed as far as the look-ahead found the way open
  struct WayOpens
  {
    Eigen::Vector2d from;       // centroid when the push was looked at
    Eigen::Vector2d direction;  // unit
    double distance = 0.0;      // m along direction after which the way past it is open
    Eigen::Vector2d target;     // to the goal, or (push_outcome_frontier) to where the plan left the seen space ...
    bool unveiled = false;      // ... looked at with what tracked objects hide counted as seen
  };
  std::map<uint32_t, WayOpens> way_opens_;           // the current push of each object, as looked ahead
  std::set<uint32_t> outcome_released_;              // pushed as planned (no way round): not looked at again ...
  std::map<uint32_t, Eigen::Vector2d> released_at_;  // ... until pushed push_outcome_recheck on from this centroid
  std::set<uint32_t> blind_;  // pushed as planned while the goal was unseen (push_outcome_on_sight)
  uint32_t other_route_ = 0;  // set aside on trial (push_outcome_other_route): kept if the next replan's look-ahead
                              //   finds a way past the object its way round pushes first, else pushed as planned
  std::map<uint32_t, Eigen::Vector2d> push_dirs_;  // push direction per object, latched for the goal
  std::map<uint32_t, Eigen::Vector2d> onto_goal_;  // a push onto the goal that could not be redirected: carry on
  struct LatchedSince
  {
    Eigen::Vector2d direction;  // unit
    ros::Time since;            // first latched (again within 45 degrees of it after back-offs since)
  };
  std::map<uint32_t, LatchedSince> latched_since_;  // how long the robot has tried this way in (oscillation)
  LineUps line_ups_;                                // back-offs on the way to each pre-push pose (push_max_line_ups)
  JamMemory jams_;                                  // stalled pushes of objects that had moved: push another way
  std::set<uint32_t> lined_up_;                     // objects the robot is lined up behind (hysteresis)
  uint32_t lining_up_ = 0;                          // the object whose pre-push pose path_ leads to (alignPush)
  struct Peek
  {
    uint32_t id = 0;       // the object looked past
    Eigen::Vector2d from;  // robot centre there (the end of the push-free path to it)
    Eigen::Vector2d look;  // what the robot turns to face there
    ros::Time since;
  };
  std::optional<Peek> peek_;   // a look past an object before its first push (push_peek)
  std::set<uint32_t> peeked_;  // looked past this goal (or no place to look from): pushed as decided
  PurePursuit pursuit_;
  PushSupervisor supervisor_;
  RotateRecovery rotate_recovery_;  // a turn in place to look round before a goal aborts for want of a path
  struct Look
  {
    Eigen::Vector2d look;  // the obstacle cell faced
    Eigen::Vector2d from;  // robot centre there
    ros::Time since;
    ros::Time facing;  // zero until the robot faces it at from
  };
  std::optional<Look> look_;                // a drive to look at the obstacle that closes the way (look_recovery)
  std::vector<Eigen::Vector2d> looked_at_;  // this goal's obstacles looked at (lethal in later relaxed searches)

  std::optional<CostGrid> costs_;
  std::optional<CostGrid> background_;  // /costmap/background: where the camera saw walls (look_recovery_wall_radius)
  std::vector<swipebot_msgs::SemanticObject> objects_;
  std::map<uint32_t, MovableObject> heavy_;  // found too heavy by us, blocked until the costmap agrees
  HeavyVerdicts heavy_verdicts_;             // this goal's too-heavy verdicts, withdrawn when they leave no path
  std::set<uint32_t> doubtful_;              // ... those in doubt: the object moved, or was never reached (startOver)
  std::map<uint32_t, std::vector<Eigen::Vector2d>> fragile_stops_;  // push directions stopped short of a fragile object
  int restarts_ = 0;                                                // times this goal started over
  SearchGrid grid_;
  bool grid_dirty_ = false;
  bool have_grid_ = false;

  ros::Time last_costmap_, last_odom_, last_currents_;
  nav_msgs::Odometry odom_;
  swipebot_msgs::WheelCurrents currents_;

  bool has_goal_ = false;
  geometry_msgs::PoseStamped goal_;
  ros::Time goal_start_, last_plan_time_, last_control_, last_state_pub_, last_markers_;
  ros::Time failing_since_;  // first of the current run of failed plans, zero while plans succeed
  Path path_;   // what the pursuit follows: route_ from the robot, lined up behind the next push (alignPush)
  Path route_;  // the planner's route to the goal, kept across replans while a fresh one is not clearly cheaper
  bool force_replan_ = false;
  PlanStatus last_status_ = PlanStatus::kSuccess;
  std::string last_failure_;
  Decision decision_;
  uint8_t published_mode_ = 255;
  Mode idle_mode_ = Mode::kIdle;  // shown while there is no goal: idle, or how the last goal ended
  bool moving_ = false;
  Velocity2D last_cmd_;
};

}  // namespace swipebot_planner
