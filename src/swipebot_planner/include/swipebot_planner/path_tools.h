// ROS-free helpers on world-frame paths over a SearchGrid: cost evaluation, cost-safe shortcutting, the first
// object zone along a path, and the look-ahead collision check.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "swipebot_planner/search_grid.h"

namespace swipebot_planner
{
using Path = std::vector<Eigen::Vector2d>;  // waypoints, m, map frame

/** cos(45 degrees): two push directions closer than 45 degrees are the same push (jams, latched directions). */
constexpr double kCos45 = 0.70710678118654752;

/** direction (unit) is within 45 degrees of one of jammed (unit vectors): a push that way is that push again. */
bool nearJammed(const Eigen::Vector2d& direction, const std::vector<Eigen::Vector2d>& jammed);

/** Cell centres of an A* result, in the map frame. */
Path cellsToPath(const SearchGrid& grid, const std::vector<Cell>& cells);

/**
 * Cost (m) of a polyline: the integral of the step factor along it, sampled every quarter cell, plus each
 * zone's charge when the line enters it. Infinite when it crosses a blocked cell or leaves the grid.
 */
double pathCost(const SearchGrid& grid, const Path& path);

/**
 * What is left of path for a robot at p: p, then the waypoints after the segment of path nearest to p (path's only
 * point after p when it has one). Empty when path is empty.
 */
Path remainingPath(const Path& path, const Eigen::Vector2d& p);

/**
 * Route hysteresis: what is left of route for a robot at p (remainingPath) while it is open (finite pathCost) and
 * costs no more than (1 + hysteresis) times fresh; otherwise fresh. Two routes of nearly the same cost then do not
 * swap with every small change of the costs. fresh when route is empty or hysteresis is 0.
 */
Path keepRoute(const SearchGrid& grid, const Path& route, const Path& fresh, const Eigen::Vector2d& p,
               double hysteresis);

/**
 * Greedy shortcutting: from each kept waypoint, the farthest later waypoint reachable by a straight
 * segment whose cost (pathCost) is no higher than the sub-path it replaces. Never raises pathCost, never
 * crosses a blocked cell. max_segment (m) bounds a shortcut's length (0 = unbounded).
 */
Path shortcutPath(const SearchGrid& grid, const Path& path, double max_segment = 0.0);

/** Where the path first enters an object zone it did not start in. */
struct ZoneEntry
{
  uint32_t object_id = 0;  // 0 = the path enters no zone
  double distance = 0.0;   // m along the path from its first point to the zone
};
ZoneEntry firstZoneEntry(const SearchGrid& grid, const Path& path);

/**
 * The object the robot at path.front() is pushing or about to push: the zone it starts in when the path
 * stays in that zone for at least min_inside metres (it drives into the object; distance 0), otherwise the
 * first other zone the path enters (a zone the path only grazes at its start is contact, not a push).
 */
ZoneEntry nextPushTarget(const SearchGrid& grid, const Path& path, double min_inside);

/**
 * Look-ahead collision check: true when, within `distance` metres along the path from point index `from`,
 * a lethal or unknown cell of the raw costmap lies on the path, ignoring cells of pushed_object's zone.
 */
bool blockedAhead(const SearchGrid& grid, const Path& path, size_t from, double distance, uint32_t pushed_object);

/** A straight push of a movable object through its centroid. */
struct PushLine
{
  Eigen::Vector2d centroid{ 0.0, 0.0 };   // m, map frame: area centroid of the footprint
  Eigen::Vector2d direction{ 1.0, 0.0 };  // unit push direction
  double back = 0.0;                      // m from the centroid to the footprint's rear along -direction
  double front = 0.0;                     // m from the centroid to the footprint's front along direction
  double half_width = 0.0;                // m, half the footprint's extent across direction
};

/** The unit direction in which the path crosses object_id's zone (first entry -> last point of that first crossing);
 *  false when it does not cross it (or by less than a cell). */
bool crossingDirection(const SearchGrid& grid, const Path& path, uint32_t object_id, Eigen::Vector2d* direction);

/** The four face normals (unit, map frame) of the footprint's minimum-area bounding rectangle; empty for fewer than
 *  three points. */
std::vector<Eigen::Vector2d> rectangleFaces(const std::vector<Eigen::Vector2d>& footprint);

/**
 * The faces of footprint's bounding rectangle (rectangleFaces) a look-ahead has still to look at after the pushes
 * looked (unit vectors): each more than min_angle (rad) from every one looked at (the first is the plan's crossing,
 * often 40 degrees off every face: a 45-degree test would hide the face beside it), not within 45 degrees of a jammed
 * one (nearJammed), and at most max_angle (rad) from crossing: a face pushed farther back towards where the plan comes
 * from has its pre-push pose on the object's far side, rarely reachable (the planner passes
 * push_outcome_other_faces_max_angle).
 */
std::vector<Eigen::Vector2d> otherFaces(const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& crossing,
                                        const std::vector<Eigen::Vector2d>& looked,
                                        const std::vector<Eigen::Vector2d>& jammed, double min_angle, double max_angle);

/**
 * The direction in which the path crosses object_id's zone (crossingDirection), snapped to the nearest face normal of
 * the footprint's minimum-area bounding rectangle when within snap_angle (rad): pushing square onto a face keeps a box
 * from turning. Among the faces within snap_angle the best aligned whose push over sweep_distance (m) stays clear
 * (sweepClear, margin m) wins; when none does and the crossing itself does not push clear either, the best-aligned face
 * within 90 degrees that does (a diagonal approach must not drive the object into its neighbour). Directions within 45
 * degrees of a jammed one (unit vectors: pushes of this object that stalled after it had moved, JamMemory) are never
 * chosen while another face within 90 degrees of the crossing is left. False when the path does not cross.
 */
bool pushDirection(const SearchGrid& grid, const Path& path, uint32_t object_id,
                   const std::vector<Eigen::Vector2d>& footprint, double snap_angle, Eigen::Vector2d* direction,
                   double sweep_distance = 0.0, double margin = 0.1, const std::vector<Eigen::Vector2d>& jammed = {});

/**
 * True when the footprint pushed sweep distance (m) along direction covers no lethal cell of the raw costmap
 * farther than margin from the footprint (another obstacle it would be driven into). True without raw costs.
 */
bool sweepClear(const SearchGrid& grid, const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& direction,
                double distance, double margin);

/**
 * True when the footprint, pushed up to distance (m) along direction (unit), meets one of others (convex footprints,
 * checked every half cell, from where it is now on). False for distance 0.
 */
bool sweepMeets(const SearchGrid& grid, const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& direction,
                double distance, const std::vector<std::vector<Eigen::Vector2d>>& others);

/** Distance (m) between two convex polygons: 0 when they meet, else the least distance from a vertex of one to the
 *  other (exact for convex polygons; a polygon of one point is that point). Infinite when either is empty. */
double footprintGap(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b);

/**
 * The indices of others (convex footprints) standing nearer than clearance (m, footprintGap) to one of fragile: a
 * pushed object that runs into one of them drives it into the fragile object, so a push keeps away from them as from
 * the fragile objects themselves.
 */
std::vector<size_t> besideFragile(const std::vector<std::vector<Eigen::Vector2d>>& others,
                                  const std::vector<std::vector<Eigen::Vector2d>>& fragile, double clearance);

/**
 * The first of others (convex footprints: the fragile objects) that the footprint, pushed up to distance (m) along
 * direction (unit), comes nearer than clearance (m) to, and nearer than it is now (a push away from or past one it
 * already stands near approaches nothing); checked every 2.5 cm. Touching one already (footprintGap 0), any push with
 * a component towards its centroid (pushLine's) approaches it. -1 when none (or distance 0).
 */
int sweepApproaches(const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& direction, double distance,
                    const std::vector<std::vector<Eigen::Vector2d>>& others, double clearance);

/**
 * True when the robot's disc (radius m, centred at position), reversed up to distance (m) against heading (unit),
 * comes nearer than clearance (m) to one of fragile (convex footprints) and nearer than it is now (sweepApproaches):
 * a back-off is unplanned motion, and the ray behind the robot's centre that keeps it off obstacles misses a fragile
 * object beside the rear of the disc (random:66: a vase grazed while backing off from a heavy box).
 */
bool reverseApproaches(const Eigen::Vector2d& position, const Eigen::Vector2d& heading, double radius, double distance,
                       const std::vector<std::vector<Eigen::Vector2d>>& fragile, double clearance);

/**
 * True when the robot's disc (radius m, centred at position), reversed step (m) against heading (unit), would bring the
 * nearest obstacle cell behind its centre (obstacleAt: lethal, or unknown where blocked) nearer than clearance (m) to
 * its rim, and nearer than the nearest one behind it is now: the ray behind the robot's centre misses an obstacle
 * beside the rear of the disc (random:66, session 20: backing off from a heavy box, the robot reversed into a vase not
 * tracked as fragile then, a LIDAR blob 0.26 m to the side of that ray). A wall along the robot gets no nearer, the
 * object it backs off from is in front: neither stops it. False without raw costs.
 */
bool reverseBlocked(const SearchGrid& grid, const Eigen::Vector2d& position, const Eigen::Vector2d& heading,
                    double radius, double step, double clearance);

/** What a back-off (the robot reversing against its heading) is checked against: the node's back_off_* parameters. */
struct BackOffCheck
{
  double radius = 0.25;            // m, the robot's disc
  double reach = 0.35;             // m behind the centre kept off obstacles (blockedAhead) and fragile objects
  double fragile_clearance = 0.1;  // m kept from fragile objects (reverseApproaches)
  double clearance = 0.05;         // m kept from an obstacle beside the rear that gets nearer (reverseBlocked; 0 = off)
  uint32_t pushed_object = 0;      // the object backed off from: its zone does not stop the ray behind
};

/**
 * Why the robot at position, reversing against heading (unit), must stop: "fragile object behind"
 * (reverseApproaches with fragile, the tracked fragile footprints), "obstacle behind" (a lethal or blocked unknown cell
 * on the ray of check.reach behind its centre) or "obstacle beside the rear of the robot" (reverseBlocked over 0.1 m);
 * nullptr when it may reverse.
 */
const char* backOffRefusal(const SearchGrid& grid, const Eigen::Vector2d& position, const Eigen::Vector2d& heading,
                           const std::vector<std::vector<Eigen::Vector2d>>& fragile, const BackOffCheck& check);

/**
 * The robot may not reverse against heading (backOffRefusal): the smallest turn in place (rad, counter-clockwise
 * positive; multiples of step up to max_turn, left before right) after which it may, in *turn, and true; false when
 * every one is refused too. The disc sweeps nothing new as it turns, and within 90 degrees the reverse still leads away
 * from what is in front (random:55 and 117: wedged with a wall beside the rear, every back-off refused until "stuck").
 */
bool backOffTurn(const SearchGrid& grid, const Eigen::Vector2d& position, const Eigen::Vector2d& heading,
                 const std::vector<std::vector<Eigen::Vector2d>>& fragile, const BackOffCheck& check, double max_turn,
                 double step, double* turn);

/**
 * The heading (unit, in *heading) the farthest round from the bearing of every obstacle cell (obstacleAt: lethal, or
 * unknown where blocked) whose centre lies within reach (m) of position: the middle of the widest gap between them,
 * seen from the robot's centre. Where that gap is wider than 180 degrees, the heading lies more than 90 degrees from
 * each, and a move forward leads off all of them. A back-off refused at every turn leaves the robot where it stalled;
 * turned to this heading in place (the disc sweeps nothing new), it moves off what it touches (random:97, sessions
 * 28-29: stalled against a barrel with a wall below, the approach's arc pressed the rim into the barrel again after
 * every refused back-off, for 50-60 s). False when no such cell is within reach, or without raw costs.
 */
bool escapeHeading(const SearchGrid& grid, const Eigen::Vector2d& position, double reach, Eigen::Vector2d* heading);

/**
 * True when the footprint, pushed up to distance (m) along direction (unit), runs into an obstacle: a lethal cell of
 * the raw costmap farther than margin from it (as sweepClear) or one of others (other objects' footprints, which
 * the raw costmap does not make lethal when they are movable). A push that stalls without moving such an object is
 * blocked in that direction; the object is not known to be too heavy.
 */
bool pushBlocked(const SearchGrid& grid, const std::vector<Eigen::Vector2d>& footprint,
                 const Eigen::Vector2d& direction, double distance, double margin,
                 const std::vector<std::vector<Eigen::Vector2d>>& others);

/**
 * How far (m, in steps of a tenth of max_distance, at most max_distance) the footprint can be pushed along direction
 * (unit) before it covers a lethal cell of the raw costmap outside it: sweepClear without a margin, so that the
 * wall right beside a box (a one-cell lethal row inside footprint_margin, which sweepClear forgives because
 * perceived hulls take in wall points) leaves it no room that way; nor does meeting one of others (sweepMeets).
 * max_distance without raw costs and others.
 */
double pushRoom(const SearchGrid& grid, const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& direction,
                double max_distance, const std::vector<std::vector<Eigen::Vector2d>>& others = {});

/**
 * Of direction (unit) and its opposite, the one with more room (pushRoom up to max_distance, meeting none of others):
 * a sideways push goes into the open corridor, not into the wall or the object right beside it. direction when the
 * opposite is within 45 degrees of a jammed one, or has no more room.
 */
Eigen::Vector2d roomierSide(const SearchGrid& grid, const std::vector<Eigen::Vector2d>& footprint,
                            const Eigen::Vector2d& direction, double max_distance,
                            const std::vector<std::vector<Eigen::Vector2d>>& others,
                            const std::vector<Eigen::Vector2d>& jammed = {});

/**
 * The push that takes footprint off the way once driving it on along ahead (unit) is a mistake (pushed
 * push_redirect_distance with the plan still through it, or onto the goal): side, another face (unit, not within 45
 * degrees of ahead), or for a side face the other side, the roomier first (roomierSide up to reach m, meeting none of
 * others). A side is taken when it sweeps clear for sweep_distance (sweepClear, margin), has min_room (m) of room
 * (pushRoom) and standable(direction) holds: the robot can get to where it stands behind it (random:98, session 19:
 * the side with room needed the robot beyond the wall, the line-up found no path to it four times and the robot
 * pushed the box on along the plan, onto the goal). The other side is not tried within 45 degrees of one of jammed.
 * False when neither side is taken (the push carries on).
 */
bool redirectSide(const SearchGrid& grid, const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& ahead,
                  const Eigen::Vector2d& side, double sweep_distance, double margin, double reach, double min_room,
                  const std::vector<std::vector<Eigen::Vector2d>>& others, const std::vector<Eigen::Vector2d>& jammed,
                  const std::function<bool(const Eigen::Vector2d&)>& standable, Eigen::Vector2d* out);

/** The push of footprint through its centroid along direction (unit). */
PushLine pushLine(const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& direction);

/** Where the robot looks past an object before pushing it into what the object hides (push_peek). */
struct PeekViews
{
  Eigen::Vector2d look{ 0.0, 0.0 };  // m, map frame: on the push line, look_ahead past the front face (to face)
  std::vector<std::array<Eigen::Vector2d, 2>> from;  // robot centres, left of the push line then right, nearest first
};

/**
 * The places beside footprint from which a robot of radius (m) sees past the object along direction (unit): from
 * behind it the object hides what lies in front of its front face (the gap it would be driven into, a vase; random:62,
 * 93). In pairs, left and right of the push line: level with the front face, the robot's rim clearance (m) off the
 * side, then 0.25 m farther out, then both level with the centroid (a wall or a neighbour beside the front face); a
 * place from which the segment to look crosses the footprint is left out.
 */
PeekViews peekViews(const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& direction, double radius,
                    double clearance, double look_ahead);

/** Where the robot stands to push along a PushLine. */
struct PrePush
{
  PushLine line;
  Eigen::Vector2d run_up{ 0.0, 0.0 };  // m, map frame: robot centre at the start of the straight run-up
  Eigen::Vector2d centre{ 0.0, 0.0 };  // m: the push line's point level with the centroid, after the sideways slide
  bool free = false;                   // false: nowhere free (run_up is then the full run-up's, centre the centroid)
};

/**
 * The pre-push pose of line for a robot of radius (m): run_up (m) behind the rear face, slid sideways off blocked
 * cells and zones (freeLateralOffset: the perceived footprint of a box along a wall takes in wall points, which pulls
 * its centroid into the wall's inscribed band) and, where it can within a quarter of the object's width so that the
 * push stays on its face, wall_clearance (m) off lethal cells (turning in behind a box that stands against a wall, the
 * robot scraped it). Where the full run-up is blocked, half of it, then a quarter, is tried (a neighbour or a wall
 * right behind the object).
 */
PrePush prePushPose(const SearchGrid& grid, const PushLine& line, double radius, double run_up, double wall_clearance);

/**
 * The smallest lateral offset o (|o| <= max_shift, half-cell steps) that puts p + o * normal on a traversable
 * cell outside every zone: slides a pre-push pose off a wall's inscribed band. With keep_off > 0 (m) the point
 * must also be at least keep_off from every lethal cell of the raw costmap (the robot's rim a margin off the wall
 * beside a box, which it would scrape turning in behind it). NaN when there is none.
 */
double freeLateralOffset(const SearchGrid& grid, const Eigen::Vector2d& p, const Eigen::Vector2d& normal,
                         double max_shift, double keep_off = 0.0);

/** True when no lethal cell of the raw costmap has its centre within distance (m) of p (true without raw costs). */
bool clearOfLethal(const SearchGrid& grid, const Eigen::Vector2d& p, double distance);

/**
 * Index of the first waypoint after the path has entered object_id's zone and left it again (path.size()
 * when it ends inside, or never enters).
 */
size_t zoneExitIndex(const SearchGrid& grid, const Path& path, uint32_t object_id);

/** Index of the path point nearest to p, searched from `hint` on for at most `window` metres. */
size_t nearestIndex(const Path& path, const Eigen::Vector2d& p, size_t hint, double window);

}  // namespace swipebot_planner
