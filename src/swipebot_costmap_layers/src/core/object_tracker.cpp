#include "swipebot_costmap_layers/object_tracker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <swipebot_msgs/semantic_classes.h>

namespace swipebot_costmap_layers
{
void TrackerParams::validate() const
{
  if (!(match_distance > 0.0))
  {
    throw std::invalid_argument("tracker parameter match_distance must be > 0");
  }
  if (!(clear_fraction > 0.0 && clear_fraction <= 1.0))
  {
    throw std::invalid_argument("tracker parameter clear_fraction must be in (0, 1]");
  }
  if (!(lidar_attach >= 0.0 && lidar_growth >= 0.0 && lidar_segment_gap > 0.0))
  {
    throw std::invalid_argument("tracker parameters lidar_attach, lidar_growth must be >= 0, lidar_segment_gap > 0");
  }
}

void ObjectTracker::configure(const TrackerParams& params, const swipebot_msgs::SemanticClasses& classes)
{
  params.validate();
  params_ = params;
  classes_ = &classes;
}

void ObjectTracker::refresh(TrackedObject& obj) const
{
  const swipebot_msgs::SemanticClass* cls = classes_ ? classes_->find(obj.class_id) : nullptr;
  obj.class_name = cls ? cls->name : "unknown";
  obj.area_m2 = polygonArea(obj.footprint);  // the published footprint (camera + LIDAR)
  obj.centroid = polygonCentroid(obj.footprint);
  obj.push_cost_s = cls ? cls->push_cost.seconds(obj.area_m2) : 0.0;
  if (cls && cls->fragile)
  {
    obj.state = kStateFragile;
  }
  else if (!cls || !cls->movable)
  {
    obj.state = kStateUnmovable;
  }
  else
  {
    obj.state = obj.too_heavy ? kStateTooHeavy : kStateMovable;
  }
}

double ObjectTracker::freeFraction(const TrackedObject& obj, const CostmapGrid& grid, const WorldModel& world) const
{
  // Interior cells only (one cell in from the hull): depth rays and LIDAR rays graze the edges.
  std::size_t total = 0;
  std::size_t free = 0;
  auto count = [&](int i, int j)
  {
    ++total;
    free += world.provenFree(grid.index(i, j)) ? 1 : 0;
  };
  rasterizePolygon(grid, obj.footprint, -grid.resolution(), count);
  if (total == 0)
  {
    rasterizePolygon(grid, obj.footprint, 0.0, count);
  }
  return total == 0 ? 0.0 : static_cast<double>(free) / total;
}

void ObjectTracker::update(const std::vector<Cluster>& clusters, double stamp_s, const CostmapGrid& grid,
                           WorldModel& world)
{
  std::vector<TrackedObject>& objects = world.objects;
  // Greedy nearest-centroid association, same class only, within match_distance.
  struct Pair
  {
    double d;
    std::size_t c;
    std::size_t o;
  };
  std::vector<Pair> pairs;
  for (std::size_t c = 0; c < clusters.size(); ++c)
  {
    for (std::size_t o = 0; o < objects.size(); ++o)
    {
      if (clusters[c].class_id != objects[o].class_id)
      {
        continue;
      }
      const double d =
          std::hypot(clusters[c].centroid.x - objects[o].centroid.x, clusters[c].centroid.y - objects[o].centroid.y);
      if (d <= params_.match_distance)
      {
        pairs.push_back(Pair{ d, c, o });
      }
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
  std::vector<int> match_of_cluster(clusters.size(), -1);
  std::vector<bool> object_matched(objects.size(), false);
  for (const Pair& p : pairs)
  {
    if (match_of_cluster[p.c] >= 0 || object_matched[p.o])
    {
      continue;
    }
    match_of_cluster[p.c] = static_cast<int>(p.o);
    object_matched[p.o] = true;
  }

  std::vector<bool> remove(objects.size(), false);
  for (std::size_t c = 0; c < clusters.size(); ++c)
  {
    const Cluster& cl = clusters[c];
    if (match_of_cluster[c] < 0)
    {
      continue;
    }
    TrackedObject& obj = objects[match_of_cluster[c]];
    // The new view plus the old extent where it is not proven free now: a pushed object's
    // vacated cells are seen free and drop out, while parts out of view (too close, half out
    // of the image, the hidden far side) are kept.
    std::vector<Point2> pts = cl.hull;
    for (const Point2& v : obj.observed)
    {
      int i, j;
      if (grid.worldToMap(v.x, v.y, i, j) && !world.provenFree(grid.index(i, j)))
      {
        pts.push_back(v);
      }
    }
    obj.observed = convexHull(std::move(pts));
    obj.footprint = obj.observed;
    obj.last_seen_s = stamp_s;
    ++obj.times_seen;
    refresh(obj);
  }
  // Unseen objects stay (out of view is not gone) unless their cells are proven free, or a new
  // observation of another class now covers them (a relabelled object).
  for (std::size_t o = 0; o < objects.size(); ++o)
  {
    if (object_matched[o])
    {
      continue;
    }
    if (freeFraction(objects[o], grid, world) >= params_.clear_fraction)
    {
      remove[o] = true;
      continue;
    }
    for (std::size_t c = 0; c < clusters.size(); ++c)
    {
      if (match_of_cluster[c] < 0 && clusters[c].hull.size() >= 3 &&
          pointInPolygon(clusters[c].hull, objects[o].centroid.x, objects[o].centroid.y))
      {
        remove[o] = true;
        break;
      }
    }
  }
  std::vector<TrackedObject> kept;
  kept.reserve(objects.size() + clusters.size());
  for (std::size_t o = 0; o < objects.size(); ++o)
  {
    if (!remove[o])
    {
      kept.push_back(std::move(objects[o]));
    }
  }
  for (std::size_t c = 0; c < clusters.size(); ++c)
  {
    if (match_of_cluster[c] >= 0)
    {
      continue;
    }
    TrackedObject obj;
    obj.id = next_id_++;
    obj.class_id = clusters[c].class_id;
    obj.observed = clusters[c].hull;
    obj.footprint = obj.observed;
    obj.last_seen_s = stamp_s;
    obj.times_seen = 1;
    refresh(obj);
    kept.push_back(std::move(obj));
  }
  objects = std::move(kept);
  ++world.epoch;
  if (world.epoch == 0)
  {
    std::fill(world.free_epoch.begin(), world.free_epoch.end(), 0);
    world.epoch = 1;
  }
}

void ObjectTracker::growWithScan(const ScanObservation& scan, WorldModel& world) const
{
  if (params_.lidar_growth <= 0.0 || world.objects.empty())
  {
    return;
  }
  // Segments: runs of consecutive returns with no jump larger than lidar_segment_gap.
  std::vector<std::pair<std::size_t, std::size_t>> segments;
  std::size_t start = 0;
  for (std::size_t k = 0; k <= scan.ends.size(); ++k)
  {
    const bool breaks = k == scan.ends.size() || !scan.hit[k] ||
                        (k > start && std::hypot(scan.ends[k].x - scan.ends[k - 1].x,
                                                 scan.ends[k].y - scan.ends[k - 1].y) > params_.lidar_segment_gap);
    if (!breaks)
    {
      continue;
    }
    if (k > start && scan.hit[start])
    {
      segments.emplace_back(start, k);
    }
    start = (k < scan.ends.size() && scan.hit[k]) ? k : k + 1;
  }
  auto distance = [](const Polygon& poly, const Point2& p)
  {
    if (poly.size() >= 3 && pointInPolygon(poly, p.x, p.y))
    {
      return 0.0;
    }
    return distanceToPolygonBoundary(poly, p.x, p.y);
  };
  for (TrackedObject& obj : world.objects)
  {
    if (obj.observed.empty())
    {
      continue;
    }
    std::vector<Point2> pts = obj.observed;
    for (const auto& seg : segments)
    {
      bool touches = false;
      for (std::size_t k = seg.first; k < seg.second && !touches; ++k)
      {
        touches = distance(obj.observed, scan.ends[k]) <= params_.lidar_attach;
      }
      if (!touches)
      {
        continue;
      }
      for (std::size_t k = seg.first; k < seg.second; ++k)
      {
        if (distance(obj.observed, scan.ends[k]) <= params_.lidar_growth)
        {
          pts.push_back(scan.ends[k]);
        }
      }
    }
    obj.footprint = pts.size() > obj.observed.size() ? convexHull(std::move(pts)) : obj.observed;
    refresh(obj);
  }
}

bool ObjectTracker::setState(WorldModel& world, std::uint32_t id, std::uint8_t state, std::string& message) const
{
  if (state > kStateFragile)
  {
    message = "state " + std::to_string(state) + " is not a SemanticObject STATE_* value";
    return false;
  }
  for (TrackedObject& obj : world.objects)
  {
    if (obj.id != id)
    {
      continue;
    }
    if (state == kStateTooHeavy)
    {
      obj.too_heavy = true;
    }
    else if (state == kStateMovable)
    {
      obj.too_heavy = false;
    }
    else
    {
      message = "object " + std::to_string(id) + ": state " + std::to_string(state) + " comes from its class (" +
                obj.class_name + "), it cannot be set";
      return false;
    }
    refresh(obj);
    message = "object " + std::to_string(id) + " (" + obj.class_name + ") is now " +
              (obj.state == kStateTooHeavy  ? "too heavy (lethal)"
               : obj.state == kStateMovable ? "movable"
                                            : "lethal");
    return true;
  }
  message = "no tracked object with id " + std::to_string(id);
  return false;
}

void ObjectTracker::clear(WorldModel& world)
{
  world.objects.clear();
}

}  // namespace swipebot_costmap_layers
