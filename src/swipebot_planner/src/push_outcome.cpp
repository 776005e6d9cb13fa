#include "swipebot_planner/push_outcome.h"

#include <algorithm>
#include <cmath>

#include "swipebot_planner/path_tools.h"

namespace swipebot_planner
{
std::string PushOutcomeParams::validate() const
{
  if (!(step > 0.0))
  {
    return "push_outcome step must be > 0";
  }
  if (!(max_distance >= 0.0))
  {
    return "push_outcome max_distance must be >= 0";
  }
  if (!(margin >= 0.0))
  {
    return "push_outcome margin must be >= 0";
  }
  return "";
}

const MovableObject* PlanningWorld::find(uint32_t id) const
{
  const auto it = std::find_if(movable.begin(), movable.end(), [id](const MovableObject& o) { return o.id == id; });
  return it == movable.end() ? nullptr : &*it;
}

std::vector<Eigen::Vector2d> grownFootprint(const std::vector<Eigen::Vector2d>& footprint, double distance)
{
  const size_t n = footprint.size();
  if (n < 3 || !(distance > 0.0))
  {
    return footprint;  // a point or segment stays (buildSearchGrid dilates it by the robot radius anyway)
  }
  double area2 = 0.0;  // twice the signed area: > 0 counter-clockwise
  for (size_t i = 0, j = n - 1; i < n; j = i++)
  {
    area2 += footprint[j].x() * footprint[i].y() - footprint[i].x() * footprint[j].y();
  }
  const double side = area2 >= 0.0 ? 1.0 : -1.0;
  const auto outward = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b)
  {
    const Eigen::Vector2d e = b - a;
    const double len = e.norm();
    return len > 1e-12 ? Eigen::Vector2d(side * e.y() / len, -side * e.x() / len) : Eigen::Vector2d(0.0, 0.0);
  };
  std::vector<Eigen::Vector2d> out(n);
  for (size_t i = 0; i < n; ++i)
  {
    // Each face moves out by distance: the vertex along the bisector of its two faces' normals.
    const Eigen::Vector2d n1 = outward(footprint[(i + n - 1) % n], footprint[i]);
    const Eigen::Vector2d n2 = outward(footprint[i], footprint[(i + 1) % n]);
    const double c = 1.0 + n1.dot(n2);
    out[i] = c > 1e-6 ? Eigen::Vector2d(footprint[i] + distance * (n1 + n2) / c) : footprint[i];
  }
  return out;
}

SearchGrid PlanningWorld::withObjectAt(uint32_t id, const std::vector<Eigen::Vector2d>& footprint, double grow) const
{
  std::vector<MovableObject> others = movable;
  for (MovableObject& o : others)
  {
    if (o.id == id)
    {
      o.push_cost = 0.0;  // gone from here: free to cross
    }
  }
  std::vector<MovableObject> blocked_there = blocked;
  MovableObject moved;
  moved.id = id;
  moved.footprint = grownFootprint(footprint, grow);
  blocked_there.push_back(moved);
  return buildSearchGrid(costs, others, blocked_there, params, heavy);
}

SearchGrid PlanningWorld::withObjectBlocked(uint32_t id, double grow) const
{
  std::vector<MovableObject> others, blocked_here = blocked;
  for (const MovableObject& o : movable)
  {
    if (o.id == id)
    {
      MovableObject grown = o;
      grown.footprint = grownFootprint(o.footprint, grow);
      blocked_here.push_back(grown);
    }
    else
    {
      others.push_back(o);
    }
  }
  return buildSearchGrid(costs, others, blocked_here, params, heavy);
}

namespace
{
std::vector<Eigen::Vector2d> shifted(const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& shift)
{
  std::vector<Eigen::Vector2d> out(footprint.size());
  std::transform(footprint.begin(), footprint.end(), out.begin(),
                 [&shift](const Eigen::Vector2d& v) { return Eigen::Vector2d(v + shift); });
  return out;
}

/** A search from scratch (the planner's cached one belongs to another grid). */
PlanResult freshPlan(const SearchGrid& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                     AStarPlanner* planner)
{
  planner->invalidate();
  return planner->plan(grid, start, goal);
}
}  // namespace

PushOutcome pushOutcome(const PlanningWorld& world, uint32_t id, const Eigen::Vector2d& direction,
                        const Eigen::Vector2d& start, const Eigen::Vector2d& goal, AStarPlanner* planner,
                        const PushOutcomeParams& params)
{
  PushOutcome outcome;
  const MovableObject* object = world.find(id);
  if (!object || object->footprint.empty() || !(params.step > 0.0))
  {
    return outcome;
  }
  // Room: how far it slides before it covers a lethal cell that is not its own, or meets another object it does not
  // touch already (perceived hulls of neighbours overlap; those it already touches are the costmap's business).
  SearchGrid raw;
  raw.reset(world.costs);
  raw.raw_cost = world.costs.cost;
  std::vector<std::vector<Eigen::Vector2d>> others;
  for (const auto* list : { &world.movable, &world.blocked, &world.heavy })
  {
    for (const MovableObject& o : *list)
    {
      if (o.id != id && !o.footprint.empty() && footprintGap(object->footprint, o.footprint) > 0.0)
      {
        others.push_back(o.footprint);
      }
    }
  }
  const int steps = static_cast<int>(std::floor(params.max_distance / params.step + 1e-9));
  for (int k = 1; k <= steps; ++k)
  {
    const double distance = params.step * k;
    if (!sweepClear(raw, object->footprint, direction, distance, params.margin) ||
        sweepMeets(raw, object->footprint, direction, distance, others))
    {
      break;
    }
    outcome.room = distance;
  }
  // The shortest of those pushes after which a way past it is open.
  for (int k = 1; params.step * k <= outcome.room + 1e-9; ++k)
  {
    const double distance = params.step * k;
    ++outcome.plans;
    if (freshPlan(world.withObjectAt(id, shifted(object->footprint, direction * distance), params.clearance), start,
                  goal, planner)
            .status == PlanStatus::kSuccess)
    {
      outcome.clears_at = distance;
      break;
    }
  }
  return outcome;
}

bool wayAround(const PlanningWorld& world, uint32_t id, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
               AStarPlanner* planner, double clearance, bool without_pushing)
{
  if (!world.find(id))
  {
    return false;
  }
  // without_pushing: the way the planner would then take is its cheapest plan, which must enter no other object's
  // zone (a detour that exists but costs more than pushing another object is not the way it takes).
  const PlanResult result = freshPlan(world.withObjectBlocked(id, clearance), start, goal, planner);
  return result.status == PlanStatus::kSuccess && (!without_pushing || result.objects.empty());
}

}  // namespace swipebot_planner
