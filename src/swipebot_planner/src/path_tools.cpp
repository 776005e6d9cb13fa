#include "swipebot_planner/path_tools.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace swipebot_planner
{
namespace
{
constexpr double kInf = std::numeric_limits<double>::infinity();

/** Convex polygons a and b meet: a vertex of one lies in (or on) the other. Empty ones meet nothing. */
bool convexMeet(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b)
{
  if (a.empty() || b.empty())
  {
    return false;
  }
  const auto inside = [](const std::vector<Eigen::Vector2d>& polygon)
  { return [&polygon](const Eigen::Vector2d& v) { return distanceToPolygon(v, polygon) == 0.0; }; };
  return std::any_of(b.begin(), b.end(), inside(a)) || std::any_of(a.begin(), a.end(), inside(b));
}

/** Calls fn(point, ds) at the midpoints of sub-steps of at most `step` metres along a -> b; stops on false. */
template <typename Fn>
bool sampleSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double step, Fn fn)
{
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
  const double ds = len / n;
  for (int i = 0; i < n; ++i)
  {
    if (!fn(a + (b - a) * ((i + 0.5) / n), ds))
    {
      return false;
    }
  }
  return true;
}

/** Cost of one segment; zone is the zone the line is in at a (updated to the zone at b). */
double segmentCost(const SearchGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b, uint16_t* zone)
{
  double cost = 0.0;
  const bool ok = sampleSegment(a, b, grid.resolution * 0.25,
                                [&](const Eigen::Vector2d& p, double ds)
                                {
                                  Cell c;
                                  if (!grid.worldToCell(p, &c))
                                  {
                                    return false;
                                  }
                                  const float f = grid.factorAt(c);
                                  if (!(f < kBlocked))
                                  {
                                    return false;
                                  }
                                  const uint16_t z = grid.zoneAt(c);
                                  if (z != 0 && z != *zone)
                                  {
                                    cost += grid.zone_charge[z] * grid.resolution;
                                  }
                                  *zone = z;
                                  cost += ds * f;
                                  return true;
                                });
  return ok ? cost : kInf;
}

uint16_t zoneAtPoint(const SearchGrid& grid, const Eigen::Vector2d& p)
{
  Cell c;
  return grid.worldToCell(p, &c) ? grid.zoneAt(c) : 0;
}
}  // namespace

bool nearJammed(const Eigen::Vector2d& direction, const std::vector<Eigen::Vector2d>& jammed)
{
  return std::any_of(jammed.begin(), jammed.end(),
                     [&direction](const Eigen::Vector2d& j) { return direction.dot(j) > kCos45; });
}

Path cellsToPath(const SearchGrid& grid, const std::vector<Cell>& cells)
{
  Path path;
  path.reserve(cells.size());
  for (const Cell& c : cells)
  {
    path.push_back(grid.cellCenter(c));
  }
  return path;
}

double pathCost(const SearchGrid& grid, const Path& path)
{
  if (path.empty())
  {
    return 0.0;
  }
  uint16_t zone = zoneAtPoint(grid, path.front());
  double cost = 0.0;
  for (size_t i = 1; i < path.size(); ++i)
  {
    cost += segmentCost(grid, path[i - 1], path[i], &zone);
    if (!(cost < kInf))
    {
      return kInf;
    }
  }
  return cost;
}

Path remainingPath(const Path& path, const Eigen::Vector2d& p)
{
  if (path.size() < 2)
  {
    return path.empty() ? Path() : Path{ p, path.front() };
  }
  size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < path.size(); ++i)
  {
    const Eigen::Vector2d ab = path[i + 1] - path[i];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - path[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (p - (path[i] + t * ab)).squaredNorm();
    if (d < best)
    {
      best = d;
      nearest = i;
    }
  }
  Path rest{ p };
  rest.insert(rest.end(), path.begin() + static_cast<std::ptrdiff_t>(nearest + 1), path.end());
  return rest;
}

Path keepRoute(const SearchGrid& grid, const Path& route, const Path& fresh, const Eigen::Vector2d& p,
               double hysteresis)
{
  if (route.empty() || !(hysteresis > 0.0))
  {
    return fresh;
  }
  Path rest = remainingPath(route, p);
  const double kept = pathCost(grid, rest);
  return std::isfinite(kept) && kept <= pathCost(grid, fresh) * (1.0 + hysteresis) ? rest : fresh;
}

Path shortcutPath(const SearchGrid& grid, const Path& path, double max_segment)
{
  if (path.size() < 3)
  {
    return path;
  }
  // cumulative[i]: cost from path[0] to path[i] along the original path.
  std::vector<double> cumulative(path.size(), 0.0);
  uint16_t zone = zoneAtPoint(grid, path.front());
  for (size_t i = 1; i < path.size(); ++i)
  {
    cumulative[i] = cumulative[i - 1] + segmentCost(grid, path[i - 1], path[i], &zone);
  }
  Path out{ path.front() };
  size_t i = 0;
  while (i + 1 < path.size())
  {
    size_t best = i + 1;
    for (size_t j = i + 2; j < path.size(); ++j)
    {
      if (max_segment > 0.0 && (path[j] - path[i]).norm() > max_segment)
      {
        break;
      }
      uint16_t z = zoneAtPoint(grid, path[i]);
      const double direct = segmentCost(grid, path[i], path[j], &z);
      // The shortcut must not change the zone state at its end either (its later charges stay the same).
      if (direct <= cumulative[j] - cumulative[i] + 1e-9 && z == zoneAtPoint(grid, path[j]))
      {
        best = j;
      }
      else if (!(direct < kInf))
      {
        break;
      }
    }
    out.push_back(path[best]);
    i = best;
  }
  return out;
}

ZoneEntry firstZoneEntry(const SearchGrid& grid, const Path& path)
{
  ZoneEntry entry;
  if (path.empty())
  {
    return entry;
  }
  const uint16_t start_zone = zoneAtPoint(grid, path.front());
  double travelled = 0.0;
  for (size_t i = 1; i < path.size() && entry.object_id == 0; ++i)
  {
    sampleSegment(path[i - 1], path[i], grid.resolution * 0.5,
                  [&](const Eigen::Vector2d& p, double ds)
                  {
                    travelled += ds;
                    const uint16_t z = zoneAtPoint(grid, p);
                    if (z != 0 && z != start_zone)
                    {
                      entry.object_id = grid.zone_object[z];
                      entry.distance = travelled;
                      return false;
                    }
                    return true;
                  });
  }
  return entry;
}

ZoneEntry nextPushTarget(const SearchGrid& grid, const Path& path, double min_inside)
{
  ZoneEntry entry;
  if (path.empty())
  {
    return entry;
  }
  const uint16_t start_zone = zoneAtPoint(grid, path.front());
  if (start_zone != 0)
  {
    double inside = 0.0;
    bool left = false;
    for (size_t i = 1; i < path.size() && !left && inside < min_inside; ++i)
    {
      sampleSegment(path[i - 1], path[i], grid.resolution * 0.5,
                    [&](const Eigen::Vector2d& p, double ds)
                    {
                      left = zoneAtPoint(grid, p) != start_zone;
                      inside += left ? 0.0 : ds;
                      return !left && inside < min_inside;
                    });
    }
    if (!left)
    {
      entry.object_id = grid.zone_object[start_zone];
      return entry;  // drives on into the object it touches (or the path ends inside its zone)
    }
  }
  return firstZoneEntry(grid, path);
}

bool blockedAhead(const SearchGrid& grid, const Path& path, size_t from, double distance, uint32_t pushed_object)
{
  if (grid.raw_cost.empty())
  {
    return false;
  }
  double travelled = 0.0;
  bool blocked = false;
  for (size_t i = from + 1; i < path.size() && travelled < distance && !blocked; ++i)
  {
    sampleSegment(path[i - 1], path[i], grid.resolution * 0.5,
                  [&](const Eigen::Vector2d& p, double ds)
                  {
                    travelled += ds;
                    Cell c;
                    if (travelled > distance || !grid.worldToCell(p, &c))
                    {
                      return false;
                    }
                    const uint32_t object = grid.zone_object[grid.zoneAt(c)];
                    if (obstacleAt(grid, c) && !(object != 0 && object == pushed_object))
                    {
                      blocked = true;
                      return false;
                    }
                    return true;
                  });
  }
  return blocked;
}

size_t nearestIndex(const Path& path, const Eigen::Vector2d& p, size_t hint, double window)
{
  if (path.empty())
  {
    return 0;
  }
  size_t best = std::min(hint, path.size() - 1);
  double best_d = (path[best] - p).squaredNorm();
  double travelled = 0.0;
  for (size_t i = best + 1; i < path.size() && travelled <= window; ++i)
  {
    travelled += (path[i] - path[i - 1]).norm();
    const double d = (path[i] - p).squaredNorm();
    if (d < best_d)
    {
      best_d = d;
      best = i;
    }
  }
  return best;
}

bool sweepClear(const SearchGrid& grid, const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& direction,
                double distance, double margin)
{
  if (grid.raw_cost.empty() || footprint.empty() || !(distance > 0.0))
  {
    return true;
  }
  Eigen::Vector2d lo = footprint[0], hi = footprint[0];
  for (const auto& v : footprint)
  {
    lo = lo.cwiseMin(v.cwiseMin(v + distance * direction));
    hi = hi.cwiseMax(v.cwiseMax(v + distance * direction));
  }
  Cell c0, c1;
  grid.worldToCell(lo.cwiseMax(Eigen::Vector2d(grid.origin_x, grid.origin_y)), &c0);
  if (!grid.worldToCell(hi, &c1))
  {
    c1 = Cell{ grid.width - 1, grid.height - 1 };
  }
  const int steps = std::max(1, static_cast<int>(std::ceil(distance / (0.5 * grid.resolution))));
  for (int y = c0.y; y <= c1.y; ++y)
  {
    for (int x = c0.x; x <= c1.x; ++x)
    {
      const Cell c{ x, y };
      const Eigen::Vector2d q = grid.cellCenter(c);
      if (!obstacleAt(grid, c) || distanceToPolygon(q, footprint) <= margin)
      {
        continue;  // free, or the object's own cells
      }
      for (int k = 1; k <= steps; ++k)
      {
        if (distanceToPolygon(q - direction * (distance * k / steps), footprint) == 0.0)
        {
          return false;
        }
      }
    }
  }
  return true;
}

bool sweepMeets(const SearchGrid& grid, const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& direction,
                double distance, const std::vector<std::vector<Eigen::Vector2d>>& others)
{
  if (footprint.empty() || !(distance > 0.0) || others.empty())
  {
    return false;
  }
  const int steps = std::max(1, static_cast<int>(std::ceil(distance / (0.5 * grid.resolution))));
  std::vector<Eigen::Vector2d> moved(footprint.size());
  for (int k = 0; k <= steps; ++k)
  {
    const Eigen::Vector2d shift = direction * (distance * k / steps);
    std::transform(footprint.begin(), footprint.end(), moved.begin(),
                   [&shift](const Eigen::Vector2d& v) { return Eigen::Vector2d(v + shift); });
    if (std::any_of(others.begin(), others.end(), [&moved](const auto& other) { return convexMeet(moved, other); }))
    {
      return true;
    }
  }
  return false;
}

double footprintGap(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b)
{
  if (a.empty() || b.empty())
  {
    return kInf;
  }
  if (convexMeet(a, b))
  {
    return 0.0;
  }
  double gap = kInf;
  for (const auto& v : a)
  {
    gap = std::min(gap, distanceToPolygon(v, b));
  }
  for (const auto& v : b)
  {
    gap = std::min(gap, distanceToPolygon(v, a));
  }
  return gap;
}

std::vector<size_t> besideFragile(const std::vector<std::vector<Eigen::Vector2d>>& others,
                                  const std::vector<std::vector<Eigen::Vector2d>>& fragile, double clearance)
{
  std::vector<size_t> beside;
  for (size_t i = 0; i < others.size(); ++i)
  {
    if (std::any_of(fragile.begin(), fragile.end(),
                    [&](const std::vector<Eigen::Vector2d>& f) { return footprintGap(others[i], f) < clearance; }))
    {
      beside.push_back(i);
    }
  }
  return beside;
}

int sweepApproaches(const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& direction, double distance,
                    const std::vector<std::vector<Eigen::Vector2d>>& others, double clearance)
{
  if (footprint.empty() || !(distance > 0.0))
  {
    return -1;
  }
  constexpr double kStep = 0.025;
  const int steps = std::max(1, static_cast<int>(std::ceil(distance / kStep)));
  std::vector<Eigen::Vector2d> moved(footprint.size());
  const Eigen::Vector2d centroid = pushLine(footprint, direction).centroid;
  for (size_t i = 0; i < others.size(); ++i)
  {
    const double now = footprintGap(footprint, others[i]);
    if (now == 0.0 && !others[i].empty() && direction.dot(pushLine(others[i], direction).centroid - centroid) > 0.0)
    {
      return static_cast<int>(i);  // touching it already (or the footprints overlap): any push towards it
    }
    for (int k = 1; k <= steps; ++k)
    {
      const Eigen::Vector2d shift = direction * (distance * k / steps);
      std::transform(footprint.begin(), footprint.end(), moved.begin(),
                     [&shift](const Eigen::Vector2d& v) { return Eigen::Vector2d(v + shift); });
      const double gap = footprintGap(moved, others[i]);
      if (gap < clearance && gap < now - 1e-6)
      {
        return static_cast<int>(i);
      }
    }
  }
  return -1;
}

bool reverseApproaches(const Eigen::Vector2d& position, const Eigen::Vector2d& heading, double radius, double distance,
                       const std::vector<std::vector<Eigen::Vector2d>>& fragile, double clearance)
{
  // The disc as a 16-gon around it (its faces touch the circle): never nearer to an object than the disc is.
  constexpr int kSides = 16;
  const double r = radius / std::cos(M_PI / kSides);
  std::vector<Eigen::Vector2d> disc(kSides);
  for (int i = 0; i < kSides; ++i)
  {
    const double a = 2.0 * M_PI * i / kSides;
    disc[i] = position + r * Eigen::Vector2d(std::cos(a), std::sin(a));
  }
  return sweepApproaches(disc, -heading, distance, fragile, clearance) >= 0;
}

bool reverseBlocked(const SearchGrid& grid, const Eigen::Vector2d& position, const Eigen::Vector2d& heading,
                    double radius, double step, double clearance)
{
  if (grid.raw_cost.empty() || !(step > 0.0))
  {
    return false;
  }
  // Only obstacles behind the robot's centre count (not the one it backs off from), and the nearest of them must get
  // nearer: beside a wall it stays as near.
  const double reach = radius + clearance + step;
  const auto nearest_behind = [&](const Eigen::Vector2d& p)
  {
    double nearest = std::numeric_limits<double>::infinity();
    forEachCellNear(grid, { p }, reach,
                    [&](const Cell& c, double d)
                    {
                      if ((grid.cellCenter(c) - position).dot(heading) <= 0.0 && obstacleAt(grid, c))
                      {
                        nearest = std::min(nearest, d);
                      }
                    });
    return nearest;
  };
  const double next = nearest_behind(position - step * heading);
  return next < radius + clearance && next < nearest_behind(position) - 1e-6;
}

const char* backOffRefusal(const SearchGrid& grid, const Eigen::Vector2d& position, const Eigen::Vector2d& heading,
                           const std::vector<std::vector<Eigen::Vector2d>>& fragile, const BackOffCheck& check)
{
  if (reverseApproaches(position, heading, check.radius, check.reach, fragile, check.fragile_clearance))
  {
    return "fragile object behind";
  }
  if (blockedAhead(grid, { position, position - check.reach * heading }, 0, check.reach, check.pushed_object))
  {
    return "obstacle behind";
  }
  if (check.clearance > 0.0 && reverseBlocked(grid, position, heading, check.radius, 0.1, check.clearance))
  {
    return "obstacle beside the rear of the robot";
  }
  return nullptr;
}

bool backOffTurn(const SearchGrid& grid, const Eigen::Vector2d& position, const Eigen::Vector2d& heading,
                 const std::vector<std::vector<Eigen::Vector2d>>& fragile, const BackOffCheck& check, double max_turn,
                 double step, double* turn)
{
  if (!(step > 0.0))
  {
    return false;
  }
  for (double a = step; a <= max_turn + 1e-9; a += step)
  {
    for (const double signed_turn : { a, -a })
    {
      const double c = std::cos(signed_turn), s = std::sin(signed_turn);
      const Eigen::Vector2d turned(c * heading.x() - s * heading.y(), s * heading.x() + c * heading.y());
      if (!backOffRefusal(grid, position, turned, fragile, check))
      {
        *turn = signed_turn;
        return true;
      }
    }
  }
  return false;
}

bool escapeHeading(const SearchGrid& grid, const Eigen::Vector2d& position, double reach, Eigen::Vector2d* heading)
{
  if (grid.raw_cost.empty() || !(reach > 0.0))
  {
    return false;
  }
  std::vector<double> bearings;  // of the obstacle cells near the rim, seen from the centre
  forEachCellNear(grid, { position }, reach,
                  [&](const Cell& c, double d)
                  {
                    const Eigen::Vector2d to = grid.cellCenter(c) - position;
                    if (d < reach && to.norm() > 1e-9 && obstacleAt(grid, c))
                    {
                      bearings.push_back(std::atan2(to.y(), to.x()));
                    }
                  });
  if (bearings.empty())
  {
    return false;
  }
  // The middle of the widest gap between them: the heading the farthest round from every one.
  std::sort(bearings.begin(), bearings.end());
  double widest = bearings.front() + 2.0 * M_PI - bearings.back(), middle = bearings.back() + 0.5 * widest;
  for (size_t k = 1; k < bearings.size(); ++k)
  {
    if (bearings[k] - bearings[k - 1] > widest)
    {
      widest = bearings[k] - bearings[k - 1];
      middle = bearings[k - 1] + 0.5 * widest;
    }
  }
  *heading = Eigen::Vector2d(std::cos(middle), std::sin(middle));
  return true;
}

bool pushBlocked(const SearchGrid& grid, const std::vector<Eigen::Vector2d>& footprint,
                 const Eigen::Vector2d& direction, double distance, double margin,
                 const std::vector<std::vector<Eigen::Vector2d>>& others)
{
  if (footprint.empty() || !(distance > 0.0))
  {
    return false;
  }
  return !sweepClear(grid, footprint, direction, distance, margin) ||
         sweepMeets(grid, footprint, direction, distance, others);
}

bool crossingDirection(const SearchGrid& grid, const Path& path, uint32_t object_id, Eigen::Vector2d* direction)
{
  bool inside = false, done = false;
  Eigen::Vector2d entry(0.0, 0.0), last(0.0, 0.0);
  for (size_t i = 1; i < path.size() && !done; ++i)
  {
    sampleSegment(path[i - 1], path[i], grid.resolution * 0.5,
                  [&](const Eigen::Vector2d& p, double)
                  {
                    const bool in = object_id != 0 && grid.objectAt(p) == object_id;
                    if (in && !inside)
                    {
                      entry = p;
                    }
                    if (in)
                    {
                      last = p;
                    }
                    done = inside && !in;
                    inside = in;
                    return !done;
                  });
  }
  const Eigen::Vector2d crossing = last - entry;
  if (crossing.norm() < grid.resolution)
  {
    return false;
  }
  *direction = crossing.normalized();
  return true;
}

std::vector<Eigen::Vector2d> rectangleFaces(const std::vector<Eigen::Vector2d>& footprint)
{
  // Rotating calipers over the edges: robust to hulls of many short edges, as perception delivers them.
  double best_area = std::numeric_limits<double>::infinity();
  Eigen::Vector2d axis(1.0, 0.0);
  for (size_t i = 0, j = footprint.size() - 1; footprint.size() >= 3 && i < footprint.size(); j = i++)
  {
    const Eigen::Vector2d edge = footprint[i] - footprint[j];
    if (edge.norm() < 1e-6)
    {
      continue;
    }
    const Eigen::Vector2d u = edge.normalized(), v(-u.y(), u.x());
    double u0 = kInf, u1 = -kInf, v0 = kInf, v1 = -kInf;
    for (const auto& q : footprint)
    {
      u0 = std::min(u0, q.dot(u));
      u1 = std::max(u1, q.dot(u));
      v0 = std::min(v0, q.dot(v));
      v1 = std::max(v1, q.dot(v));
    }
    if ((u1 - u0) * (v1 - v0) < best_area)
    {
      best_area = (u1 - u0) * (v1 - v0);
      axis = u;
    }
  }
  if (!std::isfinite(best_area))
  {
    return {};
  }
  const Eigen::Vector2d normal(-axis.y(), axis.x());
  return { axis, -axis, normal, -normal };
}

std::vector<Eigen::Vector2d> otherFaces(const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& crossing,
                                        const std::vector<Eigen::Vector2d>& looked,
                                        const std::vector<Eigen::Vector2d>& jammed, double min_angle, double max_angle)
{
  const double cos_min = std::cos(min_angle), cos_max = std::cos(max_angle);
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& face : rectangleFaces(footprint))
  {
    const bool seen = std::any_of(looked.begin(), looked.end(),
                                  [&](const Eigen::Vector2d& l) { return face.dot(l.normalized()) > cos_min; });
    if (face.dot(crossing.normalized()) >= cos_max - 1e-9 && !seen && !nearJammed(face, jammed))
    {
      out.push_back(face);
    }
  }
  return out;
}

bool pushDirection(const SearchGrid& grid, const Path& path, uint32_t object_id,
                   const std::vector<Eigen::Vector2d>& footprint, double snap_angle, Eigen::Vector2d* direction,
                   double sweep_distance, double margin, const std::vector<Eigen::Vector2d>& jammed)
{
  const auto excluded = [&jammed](const Eigen::Vector2d& v) { return nearJammed(v, jammed); };
  Eigen::Vector2d crossing;
  if (!crossingDirection(grid, path, object_id, &crossing))
  {
    return false;
  }
  Eigen::Vector2d d = crossing;
  const std::vector<Eigen::Vector2d> rectangle = rectangleFaces(footprint);
  if (!rectangle.empty())
  {
    const Eigen::Vector2d& along = crossing;
    std::vector<std::pair<double, Eigen::Vector2d>> faces;
    for (const Eigen::Vector2d& face : rectangle)
    {
      if (face.dot(along) > std::cos(snap_angle) && !excluded(face))
      {
        faces.emplace_back(face.dot(along), face);
      }
    }
    std::sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    // The best-aligned face whose push does not drive the object into another obstacle; the best-aligned
    // one when every push jams.
    const auto clear =
        std::find_if(faces.begin(), faces.end(),
                     [&](const auto& f) { return sweepClear(grid, footprint, f.second, sweep_distance, margin); });
    if (clear != faces.end())
    {
      d = clear->second;
    }
    else if (excluded(d) || (sweep_distance > 0.0 && !sweepClear(grid, footprint, d, sweep_distance, margin)))
    {
      // Neither a face near the crossing nor the crossing itself pushes clear (a diagonal approach
      // would drive the object into its neighbour, or it jammed that way before): the best-aligned
      // face within 90 degrees that does, else the best-aligned one not jammed.
      Eigen::Vector2d best = faces.empty() ? d : faces.front().second;
      double best_clear = -kInf, best_any = -kInf;
      for (const Eigen::Vector2d& face : rectangle)
      {
        const double dot = face.dot(along);
        if (dot <= 0.0 || excluded(face))
        {
          continue;
        }
        if (dot > best_clear && sweepClear(grid, footprint, face, sweep_distance, margin))
        {
          best = face;
          best_clear = dot;
        }
        else if (!std::isfinite(best_clear) && dot > best_any)
        {
          best = face;
          best_any = dot;
        }
      }
      d = best;
    }
    else if (!faces.empty())
    {
      d = faces.front().second;
    }
  }
  *direction = d;
  return true;
}

double pushRoom(const SearchGrid& grid, const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& direction,
                double max_distance, const std::vector<std::vector<Eigen::Vector2d>>& others)
{
  constexpr int kSteps = 10;
  double room = 0.0;
  for (int k = 1; k <= kSteps; ++k)
  {
    const double distance = max_distance * k / kSteps;
    if (!sweepClear(grid, footprint, direction, distance, 0.0) ||
        sweepMeets(grid, footprint, direction, distance, others))
    {
      break;
    }
    room = distance;
  }
  return room;
}

Eigen::Vector2d roomierSide(const SearchGrid& grid, const std::vector<Eigen::Vector2d>& footprint,
                            const Eigen::Vector2d& direction, double max_distance,
                            const std::vector<std::vector<Eigen::Vector2d>>& others,
                            const std::vector<Eigen::Vector2d>& jammed)
{
  const Eigen::Vector2d opposite = -direction;
  if (nearJammed(opposite, jammed))
  {
    return direction;
  }
  return pushRoom(grid, footprint, opposite, max_distance, others) >
                 pushRoom(grid, footprint, direction, max_distance, others)
             ? opposite
             : direction;
}

bool redirectSide(const SearchGrid& grid, const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& ahead,
                  const Eigen::Vector2d& side, double sweep_distance, double margin, double reach, double min_room,
                  const std::vector<std::vector<Eigen::Vector2d>>& others, const std::vector<Eigen::Vector2d>& jammed,
                  const std::function<bool(const Eigen::Vector2d&)>& standable, Eigen::Vector2d* out)
{
  if (side.dot(ahead) > kCos45)
  {
    return false;  // not another way
  }
  std::vector<Eigen::Vector2d> sides = { side };
  if (side.dot(ahead) >= -kCos45)  // a side face: its opposite is the other side, the roomier one first
  {
    const Eigen::Vector2d first = roomierSide(grid, footprint, side, reach, others, jammed);
    sides = { first };
    if (!nearJammed(-first, jammed))
    {
      sides.push_back(-first);
    }
  }
  for (const Eigen::Vector2d& d : sides)
  {
    if (sweepClear(grid, footprint, d, sweep_distance, margin) &&
        pushRoom(grid, footprint, d, reach, others) >= min_room && standable(d))
    {
      *out = d;
      return true;
    }
  }
  return false;
}

PeekViews peekViews(const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& direction, double radius,
                    double clearance, double look_ahead)
{
  const PushLine line = pushLine(footprint, direction);
  const Eigen::Vector2d normal(-direction.y(), direction.x());
  double left = 0.0, right = 0.0;  // the footprint's extent either side of the push line
  for (const auto& v : footprint)
  {
    left = std::max(left, (v - line.centroid).dot(normal));
    right = std::min(right, (v - line.centroid).dot(normal));
  }
  PeekViews views;
  views.look = line.centroid + direction * (line.front + look_ahead);
  const auto sees = [&](const Eigen::Vector2d& from)
  {
    const int samples = 50;
    for (int k = 0; k <= samples; ++k)
    {
      if (distanceToPolygon(from + (views.look - from) * (static_cast<double>(k) / samples), footprint) <= 0.0)
      {
        return false;
      }
    }
    return true;
  };
  for (const double along : { line.front, 0.0 })
  {
    for (const double out : { 0.0, 0.25 })
    {
      const Eigen::Vector2d level = line.centroid + direction * along;
      const std::array<Eigen::Vector2d, 2> pair = { level + normal * (left + radius + clearance + out),
                                                    level + normal * (right - radius - clearance - out) };
      if (sees(pair[0]) && sees(pair[1]))
      {
        views.from.push_back(pair);
      }
    }
  }
  return views;
}

PushLine pushLine(const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& direction)
{
  PushLine line;
  line.direction = direction;
  if (footprint.empty())
  {
    return line;
  }
  Eigen::Vector2d mean(0.0, 0.0), weighted(0.0, 0.0);
  double area2 = 0.0;
  for (size_t i = 0, j = footprint.size() - 1; i < footprint.size(); j = i++)
  {
    const double cross = footprint[j].x() * footprint[i].y() - footprint[i].x() * footprint[j].y();
    area2 += cross;
    weighted += cross * (footprint[j] + footprint[i]);
    mean += footprint[i];
  }
  mean /= static_cast<double>(footprint.size());
  line.centroid = std::abs(area2) > 1e-9 ? Eigen::Vector2d(weighted / (3.0 * area2)) : mean;
  const Eigen::Vector2d normal(-direction.y(), direction.x());
  double left = 0.0, right = 0.0;
  for (const auto& v : footprint)
  {
    const double s = (v - line.centroid).dot(direction);
    line.front = std::max(line.front, s);
    line.back = std::max(line.back, -s);
    left = std::max(left, (v - line.centroid).dot(normal));
    right = std::min(right, (v - line.centroid).dot(normal));
  }
  line.half_width = 0.5 * (left - right);
  return line;
}

PrePush prePushPose(const SearchGrid& grid, const PushLine& line, double radius, double run_up, double wall_clearance)
{
  const Eigen::Vector2d& d = line.direction;
  const Eigen::Vector2d normal(-d.y(), d.x());
  PrePush pre;
  pre.line = line;
  for (const double share : { 1.0, 0.5, 0.25 })
  {
    const Eigen::Vector2d behind = line.centroid - d * (line.back + radius + share * run_up);
    double offset = std::numeric_limits<double>::quiet_NaN();
    if (wall_clearance > 0.0)
    {
      offset =
          freeLateralOffset(grid, behind, normal, std::min(radius, 0.5 * line.half_width), radius + wall_clearance);
    }
    if (std::isnan(offset))
    {
      offset = freeLateralOffset(grid, behind, normal, radius);
    }
    if (std::isfinite(offset))
    {
      pre.free = true;
      pre.centre = line.centroid + offset * normal;
      pre.run_up = behind + offset * normal;
      return pre;
    }
    if (!(run_up > 0.0))
    {
      break;
    }
  }
  pre.centre = line.centroid;
  pre.run_up = line.centroid - d * (line.back + radius + run_up);
  return pre;
}

double freeLateralOffset(const SearchGrid& grid, const Eigen::Vector2d& p, const Eigen::Vector2d& normal,
                         double max_shift, double keep_off)
{
  const double step = 0.5 * grid.resolution;
  for (int k = 0; k * step <= max_shift + 1e-9; ++k)
  {
    for (const double o : { k * step, -k * step })
    {
      Cell c;
      if (grid.worldToCell(p + o * normal, &c) && grid.factorAt(c) < kBlocked && grid.zoneAt(c) == 0 &&
          (!(keep_off > 0.0) || clearOfLethal(grid, p + o * normal, keep_off)))
      {
        return o;
      }
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

bool clearOfLethal(const SearchGrid& grid, const Eigen::Vector2d& p, double distance)
{
  if (grid.raw_cost.empty())
  {
    return true;
  }
  bool clear = true;
  forEachCellNear(grid, { p }, distance,
                  [&](const Cell& c, double d) { clear = clear && !(d < distance && obstacleAt(grid, c)); });
  return clear;
}

size_t zoneExitIndex(const SearchGrid& grid, const Path& path, uint32_t object_id)
{
  bool entered = false;
  for (size_t i = 0; i < path.size(); ++i)
  {
    const bool in = object_id != 0 && grid.objectAt(path[i]) == object_id;
    if (entered && !in)
    {
      return i;
    }
    entered = entered || in;
    if (i + 1 < path.size() && !entered)
    {
      // A segment may cross the zone between two waypoints outside it.
      sampleSegment(path[i], path[i + 1], grid.resolution * 0.5,
                    [&](const Eigen::Vector2d& p, double)
                    {
                      entered = grid.objectAt(p) == object_id;
                      return !entered;
                    });
      if (entered && grid.objectAt(path[i + 1]) != object_id)
      {
        return i + 1;
      }
    }
  }
  return path.size();
}

}  // namespace swipebot_planner
