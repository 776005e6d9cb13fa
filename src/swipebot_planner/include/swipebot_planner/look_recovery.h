#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "swipebot_planner/path_tools.h"
#include "swipebot_planner/push_outcome.h"
#include "swipebot_planner/search_grid.h"

// ROS-free look recovery: when there is no path and the turn in place (rotate_recovery) is spent, the robot drives to
// look at the obstacle that closes the way. An obstacle the costmap knows only from LIDAR returns is lethal to the
// planner; a box, trash can or trolley hidden behind an unmovable one shows the camera a sliver or nothing, and stays
// lethal until the camera sees it from nearer (random:174: a trolley behind two oil barrels closed the only way; the
// robot turned in place at its start, 2.8 m away, and gave up). Where to look is where the cheapest way would go if
// those obstacles could be crossed at a price: the relaxed search below.
namespace swipebot_planner
{
struct LookRecoveryParams
{
  bool enabled = true;
  double crossing_factor = 10.0;  // a lethal or inscribed cell's step factor in the relaxed search, x the max
                                  //   non-lethal cost's: the detour a crossing is worth
  double view_distance = 1.0;     // m: the robot looks from the point of the way that far short of the obstacle
  double looked_radius = 0.5;     // m: cells this near an obstacle looked at stay lethal in later relaxed searches
  double wall_radius = 0.1;       // m: lethal cells this near one the camera saw as background (a wall: the
                                  //   costmap's /costmap/background) stay lethal; < 0: that grid is not used
  int max_looks = 3;              // per goal
  double dwell = 1.5;             // s facing the obstacle at the view point (camera frames, track confirmation)
  double timeout = 20.0;          // s: a look not done by then is given up
  std::string validate() const;   // empty when valid, else the reason
};

/**
 * The search grid of world with its costmap's lethal and inscribed cells passable at params.crossing_factor times
 * the max non-lethal cost's step factor, but for those within looked_radius of a point of looked (obstacles looked at
 * already, still lethal) and the cells buildSearchGrid blocks for a tracked object (fragile, too heavy, set aside):
 * classified, those are what they are. Unknown cells the planner may enter cost crossing_factor times their step
 * factor too: the way keeps to the seen space, not over a wall into the unseen beyond it. With background (the
 * costmap's background grid: lethal where the camera saw the background class standing, on world.costs' geometry;
 * ignored when the geometry differs or params.wall_radius < 0), lethal cells within wall_radius of a lethal
 * background cell stay lethal too: a wall the camera has seen is no object to find (10 of the 12 looks of session
 * 35's failures were at corridor walls).
 */
SearchGrid relaxedGrid(const PlanningWorld& world, const std::vector<Eigen::Vector2d>& looked,
                       const LookRecoveryParams& params, const CostGrid* background = nullptr);

struct ObstacleView
{
  Eigen::Vector2d look;  // centre of the first lethal cell the way crosses (outside any object's zone)
  Eigen::Vector2d from;  // where to look from: on the way, before it enters a lethal, inscribed or zone cell
};

/**
 * Along path (planned on relaxed = relaxedGrid(world, ...) from the robot at path.front()): the first lethal cell of
 * world.costs it crosses outside any object zone -- or, where it crosses only inscribed cells (a gap narrower than
 * the robot), the lethal cell within looked_radius nearest to where it enters them -- and the point of the path
 * before its first lethal, inscribed or zone cell that lies view_distance from it, or the nearest to that the path
 * has before that cell (path.front() when the robot starts inside one). That prefix is open in the planner's own
 * grid. False when there is no such lethal cell.
 */
bool obstacleView(const PlanningWorld& world, const SearchGrid& relaxed, const Path& path,
                  const LookRecoveryParams& params, ObstacleView* view);

}  // namespace swipebot_planner
