// ROS-free cost-weighted A* on a SearchGrid (8-connected), with per-object push costs charged once on
// entering an object's zone, typed failures, a cancel checker and plan reuse on an unchanged grid.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "swipebot_planner/radix_heap.h"
#include "swipebot_planner/search_grid.h"

namespace swipebot_planner
{
/** How a step u -> v (length 1 or sqrt 2 cells) is priced; the zone charge is added in every model. */
enum class StepCost
{
  kLengthTimesTarget,  // length * factor[v]: the planner's own model
  kTarget,             // factor[v] regardless of length: pyastar2d's model (Chebyshev heuristic)
  kLengthTimesMean,    // length * (factor[u] + factor[v]) / 2: scikit-image MCP_Geometric's model
};

enum class PlanStatus
{
  kSuccess,
  kStartOffMap,
  kGoalOffMap,
  kStartOccupied,
  kGoalOccupied,
  kNoPath,
  kTimeout,
  kCancelled,
};

/** Text of a status as the action result reports it ("goal in an obstacle", "no path", ...). */
const char* toString(PlanStatus status);

struct AStarParams
{
  StepCost step_cost = StepCost::kLengthTimesTarget;
  double timeout = 0.5;               // s of wall time per plan() call, 0 = none
  double start_escape_radius = 0.35;  // m: a blocked start searches from the nearest free cell this close
  double goal_escape_radius = 0.2;    // m: a goal in an inscribed (not lethal) cell moves this far at most
  std::string validate() const;
};

struct PlanResult
{
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<Cell> cells;        // start (the escaped start when the start was blocked) ... goal
  double cost = 0.0;              // path cost in metres (cells * resolution), zone charges included
  std::vector<uint32_t> objects;  // ids of the object zones the path enters, in order
  size_t expansions = 0;
  bool reused = false;  // answered from the previous search (same grid version and goal)
  bool start_escaped = false;
  bool goal_escaped = false;
};

/** Returns true when the caller wants the search abandoned (checked every few thousand expansions). */
using CancelChecker = std::function<bool()>;

/**
 * The search runs backwards, from the goal towards the start, with the octile (or Chebyshev) distance to
 * the start as heuristic: admissible because every factor is >= 1 and zone charges are >= 0. Closed cells
 * hold their exact cost-to-goal, so a replan on the same grid version with the same goal answers from the
 * previous search when the new start is closed, and otherwise resumes it with the open list re-keyed to the
 * new start.
 *
 * Zone charges are on the transition into zone k from a cell outside it, so a path that leaves and
 * re-enters the same zone pays twice (an over-estimate; with convex footprints dilated by the robot radius
 * an optimal path has no reason to leave and re-enter).
 */
class AStarPlanner
{
public:
  explicit AStarPlanner(const AStarParams& params = AStarParams());

  PlanResult plan(const SearchGrid& grid, const Cell& start, const Cell& goal, const CancelChecker& cancel = {});
  /** World-coordinate convenience: off-grid start/goal give kStartOffMap / kGoalOffMap. */
  PlanResult plan(const SearchGrid& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                  const CancelChecker& cancel = {});
  /** Forget the previous search (the next plan() searches from scratch). */
  void invalidate();
  const AStarParams& params() const
  {
    return params_;
  }

  /** Cost (cells) of the step from u to v under the configured model, kBlocked when not traversable. */
  static float stepCost(const SearchGrid& grid, StepCost model, int u, int v, bool diagonal);

private:
  template <StepCost M>
  PlanStatus search(const SearchGrid& grid, int start, const CancelChecker& cancel, size_t* expansions);
  bool findEscape(const SearchGrid& grid, const Cell& from, double radius, Cell* out) const;
  void beginSearch(const SearchGrid& grid, int goal);
  void rekey(const SearchGrid& grid, int start);
  float heuristic(const SearchGrid& grid, int idx, int start) const;
  /** Closed cells hold their exact cost-to-goal; blocked cells never get a finite g. */
  bool isClosed(int idx) const
  {
    return g_[idx] < kBlocked && !(work_[idx] < kBlocked);
  }
  /** Start -> goal by descending the closed cells' cost-to-goal (no parent pointers are stored). */
  void tracePath(const SearchGrid& grid, int start, PlanResult* result) const;

  AStarParams params_;
  // Search state, indexed like the padded grid: g_ = cost-to-goal (infinite = not reached); work_ = the grid's
  // step factors with closed cells set to infinity, so one load tells "blocked or closed" in the inner loop.
  std::vector<float> g_;
  std::vector<float> work_;
  RadixHeap open_;
  uint64_t cached_version_ = 0;  // 0 = no reusable search
  int cached_goal_ = -1;
  const void* cached_grid_ = nullptr;
};

}  // namespace swipebot_planner
