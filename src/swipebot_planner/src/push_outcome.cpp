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
  if (!(margin >= 0.0) || !(min_distance >= 0.0))
  {
    return "push_outcome margin and min_distance must be >= 0";
  }
  return "";
}

const MovableObject* PlanningWorld::find(uint32_t id) const
{
  const auto it = std::find_if(movable.begin(), movable.end(), [id](const MovableObject& o) { return o.id == id; });
  return it == movable.end() ? nullptr : &*it;
}

namespace
{
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return a.x() * b.y() - a.y() * b.x();
}

/** True when segments p0-p1 and q0-q1 cross (touching counts). */
bool segmentsCross(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& q0,
                   const Eigen::Vector2d& q1)
{
  const Eigen::Vector2d r = p1 - p0, t = q1 - q0;
  const double d1 = cross(r, q0 - p0), d2 = cross(r, q1 - p0), d3 = cross(t, p0 - q0), d4 = cross(t, p1 - q0);
  return d1 * d2 <= 0.0 && d3 * d4 <= 0.0;
}

/** Frees the unknown cells of costs that footprint hides from viewpoint (outside it). */
void unveil(CostGrid* costs, const std::vector<Eigen::Vector2d>& fp, const Eigen::Vector2d& viewpoint)
{
  if (fp.size() < 3 || distanceToPolygon(viewpoint, fp) == 0.0)
  {
    return;
  }
  // The angular span the footprint covers seen from the viewpoint, relative to the direction to its first vertex (a
  // convex footprint the viewpoint is outside of spans less than half a turn).
  const Eigen::Vector2d ref = fp[0] - viewpoint;
  double lo = 0.0, hi = 0.0;
  for (const Eigen::Vector2d& v : fp)
  {
    const Eigen::Vector2d d = v - viewpoint;
    const double a = std::atan2(cross(ref, d), ref.dot(d));
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  for (int y = 0; y < costs->height; ++y)
  {
    for (int x = 0; x < costs->width; ++x)
    {
      uint8_t& c = costs->cost[static_cast<size_t>(y) * costs->width + x];
      if (c != kCostUnknown)
      {
        continue;
      }
      const Eigen::Vector2d p = costs->cellCenter(Cell{ x, y });
      const Eigen::Vector2d d = p - viewpoint;
      const double a = std::atan2(cross(ref, d), ref.dot(d));
      if (a < lo || a > hi)
      {
        continue;
      }
      for (size_t i = 0, j = fp.size() - 1; i < fp.size(); j = i++)
      {
        if (segmentsCross(viewpoint, p, fp[j], fp[i]))
        {
          c = kCostFree;
          break;
        }
      }
    }
  }
}
}  // namespace

PlanningWorld PlanningWorld::unveiled(const Eigen::Vector2d& viewpoint, const Eigen::Vector2d* goal,
                                      double goal_radius) const
{
  PlanningWorld out = *this;
  for (const auto* list : { &movable, &blocked, &heavy })
  {
    for (const MovableObject& o : *list)
    {
      unveil(&out.costs, o.footprint, viewpoint);
    }
  }
  if (goal && goal_radius > 0.0)
  {
    const int r = static_cast<int>(std::ceil(goal_radius / costs.resolution));
    Cell g;
    if (costs.worldToCell(*goal, &g))
    {
      for (int y = std::max(0, g.y - r); y <= std::min(costs.height - 1, g.y + r); ++y)
      {
        for (int x = std::max(0, g.x - r); x <= std::min(costs.width - 1, g.x + r); ++x)
        {
          uint8_t& c = out.costs.cost[static_cast<size_t>(y) * costs.width + x];
          if (c == kCostUnknown && (costs.cellCenter(Cell{ x, y }) - *goal).norm() <= goal_radius)
          {
            c = kCostFree;
          }
        }
      }
    }
  }
  return out;
}

bool PlanningWorld::unseen(const Eigen::Vector2d& p) const
{
  Cell c;
  return costs.worldToCell(p, &c) && costs.at(c) == kCostUnknown;
}

bool lastSeenOnPath(const PlanningWorld& world, const Path& path, size_t from, double step, double min_distance,
                    Eigen::Vector2d* point)
{
  if (from >= path.size() || !(step > 0.0))
  {
    return false;
  }
  Eigen::Vector2d last = path[from];
  double along = 0.0;  // m along the path from path[from] to last
  if (world.unseen(last))
  {
    return false;
  }
  bool entered = false;  // the plan has entered unseen space: last is the point
  for (size_t i = from + 1; i < path.size() && !entered; ++i)
  {
    const Eigen::Vector2d segment = path[i] - path[i - 1];
    const double length = segment.norm();
    const int samples = std::max(1, static_cast<int>(std::ceil(length / step)));
    for (int k = 1; k <= samples && !entered; ++k)
    {
      const Eigen::Vector2d p = path[i - 1] + segment * (static_cast<double>(k) / samples);
      entered = world.unseen(p);
      if (!entered)
      {
        along += length / samples;
        last = p;
      }
    }
  }
  if (along < min_distance)
  {
    return false;
  }
  *point = last;
  return true;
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

/** A successful plan that enters no object's zone but id's own (its old place, in a look-ahead's grid). */
bool pushesNothingElse(const PlanResult& result, uint32_t id)
{
  return result.status == PlanStatus::kSuccess &&
         std::all_of(result.objects.begin(), result.objects.end(), [id](uint32_t o) { return o == id; });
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
    if (distance <= params.min_distance + 1e-9)
    {
      continue;
    }
    ++outcome.plans;
    const PlanResult result =
        freshPlan(world.withObjectAt(id, shifted(object->footprint, direction * distance), params.clearance), start,
                  goal, planner);
    if (params.alone ? pushesNothingElse(result, id) : result.status == PlanStatus::kSuccess)
    {
      outcome.clears_at = distance;
      break;
    }
  }
  return outcome;
}

std::vector<Eigen::Vector2d> offFaceDirections(const Eigen::Vector2d& crossing, const Eigen::Vector2d& centroid,
                                               const Eigen::Vector2d& goal, const std::vector<Eigen::Vector2d>& tried,
                                               double min_angle)
{
  std::vector<Eigen::Vector2d> out;
  if (!(min_angle > 0.0) || !(crossing.norm() > 1e-9))
  {
    return out;
  }
  const auto far_from = [](const Eigen::Vector2d& d, const std::vector<Eigen::Vector2d>& others, double angle)
  {
    const double cos_angle = std::cos(angle);
    return std::none_of(others.begin(), others.end(),
                        [&](const Eigen::Vector2d& o) { return o.norm() > 1e-9 && d.dot(o.normalized()) > cos_angle; });
  };
  constexpr double kSame = 0.05;  // rad: the goal's way this near the crossing is the crossing
  const Eigen::Vector2d along = crossing.normalized();
  std::vector<Eigen::Vector2d> candidates = { along };
  if ((goal - centroid).norm() > 1e-9)
  {
    candidates.push_back((goal - centroid).normalized());
  }
  for (const Eigen::Vector2d& d : candidates)
  {
    if (d.dot(along) > 1e-9 && far_from(d, tried, min_angle) && far_from(d, out, kSame))
    {
      out.push_back(d);
    }
  }
  return out;
}

bool wayAround(const PlanningWorld& world, uint32_t id, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
               AStarPlanner* planner, double clearance, bool without_pushing, std::vector<uint32_t>* pushed)
{
  if (pushed)
  {
    pushed->clear();
  }
  if (!world.find(id))
  {
    return false;
  }
  // without_pushing: the way the planner would then take is its cheapest plan, which must enter no other object's
  // zone (a detour that exists but costs more than pushing another object is not the way it takes).
  const PlanResult result = freshPlan(world.withObjectBlocked(id, clearance), start, goal, planner);
  if (pushed && result.status == PlanStatus::kSuccess)
  {
    *pushed = result.objects;
  }
  return without_pushing ? pushesNothingElse(result, id) : result.status == PlanStatus::kSuccess;
}

}  // namespace swipebot_planner
