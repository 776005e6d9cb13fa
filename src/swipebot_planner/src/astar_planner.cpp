#include "swipebot_planner/astar_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace swipebot_planner
{
namespace
{
constexpr float kSqrt2 = 1.41421356f;

}  // namespace

const char* toString(PlanStatus status)
{
  switch (status)
  {
    case PlanStatus::kSuccess:
      return "success";
    case PlanStatus::kStartOffMap:
      return "start off the map";
    case PlanStatus::kGoalOffMap:
      return "goal off the map";
    case PlanStatus::kStartOccupied:
      return "start occupied";
    case PlanStatus::kGoalOccupied:
      return "goal in an obstacle";
    case PlanStatus::kNoPath:
      return "no path";
    case PlanStatus::kTimeout:
      return "planner timed out";
    case PlanStatus::kCancelled:
      return "cancelled";
  }
  return "unknown";
}

std::string AStarParams::validate() const
{
  if (!(timeout >= 0.0))
  {
    return "timeout must be >= 0";
  }
  if (!(start_escape_radius >= 0.0) || !(goal_escape_radius >= 0.0))
  {
    return "start_escape_radius and goal_escape_radius must be >= 0";
  }
  return "";
}

AStarPlanner::AStarPlanner(const AStarParams& params) : params_(params)
{
}

void AStarPlanner::invalidate()
{
  cached_version_ = 0;
  cached_goal_ = -1;
}

float AStarPlanner::stepCost(const SearchGrid& grid, StepCost model, int u, int v, bool diagonal)
{
  const float fu = grid.factor[u];
  const float fv = grid.factor[v];
  if (!(fu < kBlocked) || !(fv < kBlocked))
  {
    return kBlocked;
  }
  const float len = diagonal ? kSqrt2 : 1.0f;
  float cost = 0.0f;
  switch (model)
  {
    case StepCost::kLengthTimesTarget:
      cost = len * fv;
      break;
    case StepCost::kTarget:
      cost = fv;
      break;
    case StepCost::kLengthTimesMean:
      cost = len * (fu + fv) * 0.5f;
      break;
  }
  const uint16_t zv = grid.zone[v];
  if (zv != 0 && grid.zone[u] != zv)
  {
    cost += grid.zone_charge[zv];
  }
  return cost;
}

float AStarPlanner::heuristic(const SearchGrid& grid, int idx, int start) const
{
  const int dx = std::abs(idx % grid.stride - start % grid.stride);
  const int dy = std::abs(idx / grid.stride - start / grid.stride);
  const int lo = std::min(dx, dy), hi = std::max(dx, dy);
  if (params_.step_cost == StepCost::kTarget)
  {
    return static_cast<float>(hi);
  }
  return static_cast<float>(hi - lo) + kSqrt2 * static_cast<float>(lo);
}

void AStarPlanner::beginSearch(const SearchGrid& grid, int goal)
{
  g_.assign(grid.factor.size(), kBlocked);
  work_ = grid.factor;
  open_.clear();
  g_[goal] = 0.0f;
  open_.push(0, goal);
  cached_goal_ = goal;
}

void AStarPlanner::rekey(const SearchGrid& grid, int start)
{
  for (const RadixHeap::Item& e : open_.drain())
  {
    open_.push(RadixHeap::keyOf(g_[e.idx] + heuristic(grid, e.idx, start)), e.idx);
  }
}

template <StepCost M>
PlanStatus AStarPlanner::search(const SearchGrid& grid, int start, const CancelChecker& cancel, size_t* expansions)
{
  const int s = grid.stride;
  const int offsets[8] = { 1, -1, s, -s, s + 1, s - 1, -s + 1, -s - 1 };
  const int step_x[8] = { 1, -1, 0, 0, 1, -1, 1, -1 };
  const int step_y[8] = { 0, 0, 1, -1, 1, 1, -1, -1 };
  float* work = work_.data();
  float* g = g_.data();
  const uint16_t* zone = grid.zone.data();
  const float* charge = grid.zone_charge.data();
  const int sx = start % s, sy = start / s;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(params_.timeout);
  size_t count = 0;
  while (!open_.empty())
  {
    const RadixHeap::Item e = open_.pop();
    const int v = e.idx;
    const float fv = work[v];
    if (!(fv < kBlocked))
    {
      continue;  // closed already: the first pop of a cell carries its best g (a better g has a smaller key)
    }
    work[v] = kBlocked;  // closed
    ++count;
    if (v == start)
    {
      *expansions += count;
      return PlanStatus::kSuccess;
    }
    if ((count & 4095) == 0)
    {
      if (cancel && cancel())
      {
        *expansions += count;
        return PlanStatus::kCancelled;
      }
      if (params_.timeout > 0.0 && std::chrono::steady_clock::now() > deadline)
      {
        *expansions += count;
        return PlanStatus::kTimeout;
      }
    }
    const float gv = g[v];
    const int vx = v % s - sx, vy = v / s - sy;  // v relative to the start
    const uint16_t zv = zone[v];
    const float zone_charge = charge[zv];
    // Predecessors u of v (the search runs backwards): the step u -> v is priced.
    for (int d = 0; d < 8; ++d)
    {
      const int u = v + offsets[d];
      const float fu = work[u];
      if (!(fu < kBlocked))
      {
        continue;  // blocked or closed
      }
      const bool diagonal = d >= 4;
      float cost;
      if (M == StepCost::kLengthTimesTarget)
      {
        cost = diagonal ? kSqrt2 * fv : fv;
      }
      else if (M == StepCost::kTarget)
      {
        cost = fv;
      }
      else
      {
        cost = (diagonal ? kSqrt2 * 0.5f : 0.5f) * (fu + fv);
      }
      if (zv != 0 && zone[u] != zv)
      {
        cost += zone_charge;
      }
      const float ng = gv + cost;
      if (ng < g[u])
      {
        g[u] = ng;
        const int dx = std::abs(vx + step_x[d]), dy = std::abs(vy + step_y[d]);
        const int lo = std::min(dx, dy), hi = std::max(dx, dy);
        const float h = M == StepCost::kTarget ? static_cast<float>(hi)
                                               : static_cast<float>(hi - lo) + kSqrt2 * static_cast<float>(lo);
        open_.push(RadixHeap::keyOf(ng + h), u);
      }
    }
  }
  *expansions += count;
  return PlanStatus::kNoPath;
}

void AStarPlanner::tracePath(const SearchGrid& grid, int start, PlanResult* result) const
{
  const int s = grid.stride;
  const int offsets[8] = { 1, -1, s, -s, s + 1, s - 1, -s + 1, -s - 1 };
  uint16_t zone = grid.zone[start];
  int idx = start;
  result->cells.push_back(grid.cellOf(idx));
  while (idx != cached_goal_)
  {
    int best = -1;
    float best_cost = kBlocked;
    for (int d = 0; d < 8; ++d)
    {
      const int v = idx + offsets[d];
      if (!isClosed(v))
      {
        continue;
      }
      const float c = g_[v] + stepCost(grid, params_.step_cost, idx, v, d >= 4);
      if (c < best_cost)
      {
        best_cost = c;
        best = v;
      }
    }
    if (best < 0 || !(g_[best] < g_[idx]))
    {
      break;  // cannot happen for a closed start (every step descends by >= 1)
    }
    idx = best;
    result->cells.push_back(grid.cellOf(idx));
    const uint16_t z = grid.zone[idx];
    if (z != 0 && z != zone)
    {
      result->objects.push_back(grid.zone_object[z]);
    }
    zone = z;
  }
}

bool AStarPlanner::findEscape(const SearchGrid& grid, const Cell& from, double radius, Cell* out) const
{
  const int r = static_cast<int>(std::floor(radius / grid.resolution));
  double best = std::numeric_limits<double>::infinity();
  for (int dy = -r; dy <= r; ++dy)
  {
    for (int dx = -r; dx <= r; ++dx)
    {
      const Cell c{ from.x + dx, from.y + dy };
      const double d2 = static_cast<double>(dx) * dx + static_cast<double>(dy) * dy;
      if (d2 > static_cast<double>(r) * r || d2 >= best || !grid.contains(c) || !(grid.factorAt(c) < kBlocked))
      {
        continue;
      }
      best = d2;
      *out = c;
    }
  }
  return best < std::numeric_limits<double>::infinity();
}

PlanResult AStarPlanner::plan(const SearchGrid& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                              const CancelChecker& cancel)
{
  Cell s, g;
  PlanResult result;
  if (!grid.worldToCell(start, &s))
  {
    result.status = PlanStatus::kStartOffMap;
    return result;
  }
  if (!grid.worldToCell(goal, &g))
  {
    result.status = PlanStatus::kGoalOffMap;
    return result;
  }
  return plan(grid, s, g, cancel);
}

PlanResult AStarPlanner::plan(const SearchGrid& grid, const Cell& start_in, const Cell& goal_in,
                              const CancelChecker& cancel)
{
  PlanResult result;
  if (!grid.contains(start_in))
  {
    result.status = PlanStatus::kStartOffMap;
    return result;
  }
  if (!grid.contains(goal_in))
  {
    result.status = PlanStatus::kGoalOffMap;
    return result;
  }
  Cell start = start_in, goal = goal_in;
  if (!(grid.factorAt(goal) < kBlocked))
  {
    const bool lethal =
        !grid.raw_cost.empty() && grid.raw_cost[static_cast<size_t>(goal.y) * grid.width + goal.x] >= kCostLethal;
    if (lethal || !findEscape(grid, goal_in, params_.goal_escape_radius, &goal))
    {
      result.status = PlanStatus::kGoalOccupied;
      return result;
    }
    result.goal_escaped = true;
  }
  if (!(grid.factorAt(start) < kBlocked))
  {
    if (!findEscape(grid, start_in, params_.start_escape_radius, &start))
    {
      result.status = PlanStatus::kStartOccupied;
      return result;
    }
    result.start_escaped = true;
  }
  const int s = grid.index(start), g = grid.index(goal);
  const bool same = cached_version_ != 0 && cached_version_ == grid.version && cached_goal_ == g &&
                    cached_grid_ == static_cast<const void*>(&grid) && g_.size() == grid.factor.size();
  PlanStatus status;
  if (same && isClosed(s))
  {
    status = PlanStatus::kSuccess;
    result.reused = true;
  }
  else if (same && !open_.empty())
  {
    rekey(grid, s);
    status = PlanStatus::kNoPath;  // replaced below
  }
  else
  {
    beginSearch(grid, g);
  }
  if (!result.reused)
  {
    switch (params_.step_cost)
    {
      case StepCost::kLengthTimesTarget:
        status = search<StepCost::kLengthTimesTarget>(grid, s, cancel, &result.expansions);
        break;
      case StepCost::kTarget:
        status = search<StepCost::kTarget>(grid, s, cancel, &result.expansions);
        break;
      default:
        status = search<StepCost::kLengthTimesMean>(grid, s, cancel, &result.expansions);
        break;
    }
  }
  if (status == PlanStatus::kTimeout || status == PlanStatus::kCancelled)
  {
    invalidate();
  }
  else
  {
    cached_version_ = grid.version;
    cached_grid_ = &grid;
  }
  result.status = status;
  if (status != PlanStatus::kSuccess)
  {
    return result;
  }
  result.cost = static_cast<double>(g_[s]) * grid.resolution;
  tracePath(grid, s, &result);
  return result;
}

}  // namespace swipebot_planner
