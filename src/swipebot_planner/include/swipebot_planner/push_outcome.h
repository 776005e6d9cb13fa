#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "swipebot_planner/astar_planner.h"
#include "swipebot_planner/path_tools.h"
#include "swipebot_planner/search_grid.h"

// ROS-free look-ahead of where a push leaves the way: the object is swept along the push direction and, at each
// step, blocked where it would stand, and the planner asked whether the robot then gets past it to the goal. A push
// along a corridor that runs the object into the only gap (a barrel, a heavy box, a narrowing) before the way past
// it opens is a dead end: the robot cannot pull it back (the recurring random-corridor failure of sessions 7-12).
namespace swipebot_planner
{
struct PushOutcomeParams
{
  double step = 0.25;            // m between the pushed places tried
  double max_distance = 3.0;     // m: farthest push looked at
  double margin = 0.1;           // m: lethal cells this near the footprint are the object's own (footprint_margin)
  double clearance = 0.1;        // m: the object is blocked grown by this, so that a way past it has room to spare (a
                                 //   one-cell gap closes at the next costmap update)
  bool alone = false;            // a way counts only if it pushes no other object (enters no other object's zone)
  double min_distance = 0.0;     // m: a way that opens after a push no longer than this counts for nothing (within
                                 //   margin the room check lets the object into what it touches: a wall beside it)
  std::string validate() const;  // empty when valid, else the reason
};

/** The world as the planner prices it (SearchGrid's inputs), so that hypothetical grids can be built from it. */
struct PlanningWorld
{
  CostGrid costs;
  SearchGridParams params;
  std::vector<MovableObject> movable;
  std::vector<MovableObject> blocked;
  std::vector<MovableObject> heavy;
  /**
   * The search grid with movable object id moved to footprint: its own place free (a zone with no push cost, so
   * that the lethal cells of its points are passable), footprint blocked like an object found too heavy.
   */
  SearchGrid withObjectAt(uint32_t id, const std::vector<Eigen::Vector2d>& footprint, double grow = 0.0) const;
  /** The search grid with object id blocked where it stands (not a zone; grown by grow m): as the planner sees it
   *  set aside. */
  SearchGrid withObjectBlocked(uint32_t id, double grow = 0.0) const;
  const MovableObject* find(uint32_t id) const;
  /**
   * This world with the unknown cells a tracked object (movable, blocked or heavy) hides from viewpoint free (its
   * shadow: the segment from viewpoint to the cell's centre crosses the footprint): what an object hides is not known
   * to be blocked, and it comes into view as the object moves or the robot goes round it. Other unknown cells (beyond
   * walls, behind the robot, behind unexplained LIDAR obstacles) stay unknown. An object whose footprint holds the
   * viewpoint hides nothing. With goal, the unknown cells within goal_radius of it are free too: the goal's
   * neighbourhood is where the robot is sent (a cell there can lie in the thin shadow of a trolley's leg).
   */
  PlanningWorld unveiled(const Eigen::Vector2d& viewpoint, const Eigen::Vector2d* goal = nullptr,
                         double goal_radius = 0.0) const;
  /** True when p is on the grid in an unknown cell. */
  bool unseen(const Eigen::Vector2d& p) const;
};

struct PushOutcome
{
  double room = 0.0;        // m the object can be pushed along the direction before it runs into an obstacle or
                            // another tracked object (at most max_distance, in steps)
  double clears_at = -1.0;  // m: the shortest push tried (step, 2 step, ... up to room) after which the robot has a
                            // path to the goal with the object blocked there; negative when none does
  int plans = 0;            // A* searches it took
  bool clears() const
  {
    return clears_at >= 0.0;
  }
};

/**
 * Where pushing object id along direction (unit) leaves the way from start to goal (map frame, m). The object's place
 * is free in every grid tried (it has been pushed away), its pushed place blocked with the robot-radius dilation,
 * every other object as the planner prices it. planner is used for the searches (its cached search is dropped).
 */
PushOutcome pushOutcome(const PlanningWorld& world, uint32_t id, const Eigen::Vector2d& direction,
                        const Eigen::Vector2d& start, const Eigen::Vector2d& goal, AStarPlanner* planner,
                        const PushOutcomeParams& params = {});

/** True when the robot has a path from start to goal with object id blocked where it stands (withObjectBlocked: a
 *  way round it as the planner sees it once it is set aside); without_pushing: the cheapest such path pushes no
 *  other object (enters no zone). pushed, when given, receives the objects that cheapest path pushes, in the order it
 *  reaches them (empty when there is none, or it pushes nothing). */
bool wayAround(const PlanningWorld& world, uint32_t id, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
               AStarPlanner* planner, double clearance = 0.1, bool without_pushing = false,
               std::vector<uint32_t>* pushed = nullptr);

/**
 * The pushes off an object's faces that the look-ahead tries once no push onto a face opens a way (random:54,
 * session 18: a box standing 32 degrees askew beside a wall could leave its corner only along the corridor, and both
 * faces within 90 degrees of the plan drove it into the wall or its neighbour): the direction the plan crosses it
 * (crossing, unit), then from its centroid towards the goal -- each within 90 degrees of the crossing and more than
 * min_angle (rad) from every direction in tried (the faces looked at); the second only when it is not the first
 * (3 degrees apart: a plan crossing 5 degrees into the wall runs the object into it, the goal's way may not). Empty
 * with min_angle <= 0.
 */
std::vector<Eigen::Vector2d> offFaceDirections(const Eigen::Vector2d& crossing, const Eigen::Vector2d& centroid,
                                               const Eigen::Vector2d& goal, const std::vector<Eigen::Vector2d>& tried,
                                               double min_angle);

/**
 * Where path leaves the space world has seen, from index from on (the pushed object's zone exit): sampled every step
 * m, the last point before the first unknown cell (PlanningWorld::unseen), or the path's end when it has none. False
 * when that point lies less than min_distance m along the path after path[from] (nothing ahead to look to), or from is
 * past the end (*point then left as it is). The push look-ahead's target while the goal itself is unseen
 * (push_outcome_frontier).
 */
bool lastSeenOnPath(const PlanningWorld& world, const Path& path, size_t from, double step, double min_distance,
                    Eigen::Vector2d* point);

/** A convex footprint grown by distance (m): every face moved out by distance (a polygon offset with mitred corners);
 *  fewer than three points stay as they are. */
std::vector<Eigen::Vector2d> grownFootprint(const std::vector<Eigen::Vector2d>& footprint, double distance);

}  // namespace swipebot_planner
