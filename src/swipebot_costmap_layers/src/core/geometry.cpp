#include "swipebot_costmap_layers/geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace swipebot_costmap_layers
{
namespace
{
double cross(const Point2& o, const Point2& a, const Point2& b)
{
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// The point of segment ab closest to (x, y).
Point2 closestPointOnSegment(const Point2& a, const Point2& b, double x, double y)
{
  const double vx = b.x - a.x;
  const double vy = b.y - a.y;
  const double len2 = vx * vx + vy * vy;
  double t = len2 > 0.0 ? ((x - a.x) * vx + (y - a.y) * vy) / len2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return Point2{ a.x + t * vx, a.y + t * vy };
}

double segmentDistance(const Point2& a, const Point2& b, double x, double y)
{
  const Point2 p = closestPointOnSegment(a, b, x, y);
  return std::hypot(p.x - x, p.y - y);
}
}  // namespace

Polygon convexHull(std::vector<Point2> pts)
{
  std::sort(pts.begin(), pts.end(),
            [](const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  pts.erase(
      std::unique(pts.begin(), pts.end(), [](const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }),
      pts.end());
  if (pts.size() < 3)
  {
    return pts;
  }
  Polygon hull(2 * pts.size());
  std::size_t k = 0;
  for (const Point2& p : pts)
  {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0)
    {
      --k;
    }
    hull[k++] = p;
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i)
  {
    const Point2& p = pts[i - 1];
    while (k >= t && cross(hull[k - 2], hull[k - 1], p) <= 0)
    {
      --k;
    }
    hull[k++] = p;
  }
  hull.resize(k - 1);
  return hull;
}

double polygonArea(const Polygon& poly)
{
  double a = 0.0;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i)
  {
    const Point2& p = poly[i];
    const Point2& q = poly[(i + 1) % n];
    a += p.x * q.y - q.x * p.y;
  }
  return std::abs(a) * 0.5;
}

Point2 polygonCentroid(const Polygon& poly)
{
  Point2 c;
  if (poly.empty())
  {
    return c;
  }
  double a = 0.0;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i)
  {
    const Point2& p = poly[i];
    const Point2& q = poly[(i + 1) % n];
    const double w = p.x * q.y - q.x * p.y;
    a += w;
    c.x += (p.x + q.x) * w;
    c.y += (p.y + q.y) * w;
  }
  if (std::abs(a) < 1e-12)
  {
    c = Point2{};
    for (const Point2& p : poly)
    {
      c.x += p.x / poly.size();
      c.y += p.y / poly.size();
    }
    return c;
  }
  c.x /= 3.0 * a;
  c.y /= 3.0 * a;
  return c;
}

bool pointInPolygon(const Polygon& poly, double x, double y)
{
  bool in = false;
  for (std::size_t i = 0, n = poly.size(), j = n - 1; i < n; j = i++)
  {
    const Point2& a = poly[i];
    const Point2& b = poly[j];
    if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x)
    {
      in = !in;
    }
  }
  return in;
}

double distanceToPolygonBoundary(const Polygon& poly, double x, double y)
{
  if (poly.empty())
  {
    return 1e30;
  }
  if (poly.size() == 1)
  {
    return std::hypot(poly[0].x - x, poly[0].y - y);
  }
  double d = 1e30;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i)
  {
    d = std::min(d, segmentDistance(poly[i], poly[(i + 1) % n], x, y));
  }
  return d;
}

Point2 closestPointOnBoundary(const Polygon& poly, double x, double y)
{
  Point2 best{ x, y };
  double best_d2 = 1e300;
  for (std::size_t i = 0, n = poly.size(); i < n; ++i)
  {
    const Point2 p = closestPointOnSegment(poly[i], poly[(i + 1) % n], x, y);
    const double d2 = (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y);
    if (d2 < best_d2)
    {
      best_d2 = d2;
      best = p;
    }
  }
  return best;
}

double distanceToPolygon(const Polygon& poly, double x, double y)
{
  if (poly.size() >= 3 && pointInPolygon(poly, x, y))
  {
    return 0.0;
  }
  return distanceToPolygonBoundary(poly, x, y);
}

bool convexPolygonsOverlap(const Polygon& a, const Polygon& b)
{
  if (a.empty() || b.empty())
  {
    return false;
  }
  // Separating axis theorem: the polygons are apart when some edge normal of either separates
  // their projections. Points and segments are handled as degenerate polygons.
  auto separated = [](const Polygon& p, const Polygon& q)
  {
    const std::size_t n = p.size();
    for (std::size_t k = 0; k < n; ++k)
    {
      const Point2& u = p[k];
      const Point2& v = p[(k + 1) % n];
      const double nx = -(v.y - u.y);
      const double ny = v.x - u.x;
      if (nx == 0.0 && ny == 0.0)
      {
        continue;
      }
      double pmin = 1e300, pmax = -1e300, qmin = 1e300, qmax = -1e300;
      for (const Point2& w : p)
      {
        const double d = nx * w.x + ny * w.y;
        pmin = std::min(pmin, d);
        pmax = std::max(pmax, d);
      }
      for (const Point2& w : q)
      {
        const double d = nx * w.x + ny * w.y;
        qmin = std::min(qmin, d);
        qmax = std::max(qmax, d);
      }
      if (pmax < qmin || qmax < pmin)
      {
        return true;
      }
    }
    return false;
  };
  if (a.size() == 1 && b.size() == 1)
  {
    return a[0].x == b[0].x && a[0].y == b[0].y;
  }
  return !separated(a, b) && !separated(b, a);
}

void rasterizePolygon(const CostmapGrid& grid, const Polygon& poly, double margin_m,
                      const std::function<void(int, int)>& fn)
{
  if (poly.empty() || grid.numCells() == 0)
  {
    return;
  }
  double min_x = poly[0].x, max_x = poly[0].x, min_y = poly[0].y, max_y = poly[0].y;
  for (const Point2& p : poly)
  {
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  const double grow = std::max(0.0, margin_m);
  int i0, j0, i1, j1;
  grid.worldToMap(min_x - grow, min_y - grow, i0, j0);
  grid.worldToMap(max_x + grow, max_y + grow, i1, j1);
  i0 = std::max(0, i0);
  j0 = std::max(0, j0);
  i1 = std::min(grid.sizeX() - 1, i1);
  j1 = std::min(grid.sizeY() - 1, j1);
  const bool area = poly.size() >= 3;
  bool any = false;
  for (int j = j0; j <= j1; ++j)
  {
    for (int i = i0; i <= i1; ++i)
    {
      double x, y;
      grid.mapToWorld(i, j, x, y);
      const bool in = area && pointInPolygon(poly, x, y);
      bool take;
      if (margin_m >= 0.0)
      {
        take = in || (margin_m > 0.0 && distanceToPolygonBoundary(poly, x, y) <= margin_m);
      }
      else
      {
        take = in && distanceToPolygonBoundary(poly, x, y) >= -margin_m;
      }
      if (take)
      {
        any = true;
        fn(i, j);
      }
    }
  }
  if (margin_m < 0.0 || any)
  {
    return;
  }
  for (const Point2& p : poly)
  {
    int i, j;
    if (grid.worldToMap(p.x, p.y, i, j))
    {
      fn(i, j);
    }
  }
}

void raytraceLine(const CostmapGrid& grid, int i0, int j0, int i1, int j1, int max_cells,
                  const std::function<void(int, int)>& fn)
{
  const int dx = std::abs(i1 - i0);
  const int dy = std::abs(j1 - j0);
  const int sx = i1 > i0 ? 1 : -1;
  const int sy = j1 > j0 ? 1 : -1;
  int err = dx - dy;
  int i = i0;
  int j = j0;
  for (int n = 0; n < max_cells && !(i == i1 && j == j1); ++n)
  {
    if (grid.inside(i, j))
    {
      fn(i, j);
    }
    else if (n > 0)
    {
      return;  // left the grid: nothing more to clear
    }
    const int e2 = 2 * err;
    if (e2 > -dy)
    {
      err -= dy;
      i += sx;
    }
    if (e2 < dx)
    {
      err += dx;
      j += sy;
    }
  }
}

}  // namespace swipebot_costmap_layers
