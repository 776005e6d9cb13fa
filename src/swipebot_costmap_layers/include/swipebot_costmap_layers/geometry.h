// 2D geometry helpers of the costmap core (ROS-free): convex hulls, polygon rasterisation and
// ray tracing on a CostmapGrid. All coordinates are map-frame metres.
#ifndef SWIPEBOT_COSTMAP_LAYERS_GEOMETRY_H
#define SWIPEBOT_COSTMAP_LAYERS_GEOMETRY_H

#include <functional>
#include <vector>

#include "swipebot_costmap_layers/costmap_grid.h"

namespace swipebot_costmap_layers
{
struct Point2
{
  double x{ 0.0 };
  double y{ 0.0 };
};
using Polygon = std::vector<Point2>;

/// Andrew's monotone chain: counter-clockwise hull without repeated first point. Fewer than
/// three distinct points give the distinct points themselves.
Polygon convexHull(std::vector<Point2> points);
/// Signed-area-free absolute area (m^2) of a simple polygon.
double polygonArea(const Polygon& poly);
/// Area centroid; the vertex mean for degenerate polygons.
Point2 polygonCentroid(const Polygon& poly);
bool pointInPolygon(const Polygon& poly, double x, double y);
/// Distance from (x, y) to the polygon's boundary (0 on it).
double distanceToPolygonBoundary(const Polygon& poly, double x, double y);
/// Distance from (x, y) to the polygon: 0 inside or on it (a polygon of fewer than three
/// vertices is a point or a segment).
double distanceToPolygon(const Polygon& poly, double x, double y);
/// The point of the polygon's boundary closest to (x, y).
Point2 closestPointOnBoundary(const Polygon& poly, double x, double y);
/// True when two convex polygons (as convexHull returns them) share any point (separating axes).
bool convexPolygonsOverlap(const Polygon& a, const Polygon& b);

/// Calls fn(i, j) for every grid cell whose centre lies inside the polygon or within `margin_m`
/// of it; the cells holding the vertices are always included (small objects never vanish).
/// margin_m < 0 shrinks: only cells whose centre is inside and at least -margin_m from the edges.
void rasterizePolygon(const CostmapGrid& grid, const Polygon& poly, double margin_m,
                      const std::function<void(int, int)>& fn);

/// Bresenham from cell (i0, j0) to (i1, j1); calls fn(i, j) for each in-grid cell before the end
/// cell (the end cell itself is not visited: it holds the obstacle). Stops after max_cells.
void raytraceLine(const CostmapGrid& grid, int i0, int j0, int i1, int j1, int max_cells,
                  const std::function<void(int, int)>& fn);

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_GEOMETRY_H
