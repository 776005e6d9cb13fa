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
  if (!(trim_min_area >= 0.0))
  {
    throw std::invalid_argument("tracker parameter trim_min_area must be >= 0");
  }
  if (!(lidar_attach >= 0.0 && lidar_growth >= 0.0 && lidar_segment_gap > 0.0))
  {
    throw std::invalid_argument("tracker parameters lidar_attach, lidar_growth must be >= 0, lidar_segment_gap > 0");
  }
  if (!(lidar_post_size >= 0.0 && lidar_post_reach >= 0.0))
  {
    throw std::invalid_argument("tracker parameters lidar_post_size, lidar_post_reach must be >= 0");
  }
  if (lidar_attach_hits < 1)
  {
    throw std::invalid_argument("tracker parameter lidar_attach_hits must be >= 1");
  }
  if (!(part_ratio >= 0.0 && part_ratio < 1.0 && part_gap >= 0.0))
  {
    throw std::invalid_argument("tracker parameters part_ratio must be in [0, 1), part_gap >= 0");
  }
  if (confirm_frames < 1 || !(confirm_window > 0.0))
  {
    throw std::invalid_argument("tracker parameters confirm_frames must be >= 1, confirm_window > 0");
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

bool ObjectTracker::lidarTransparent(const TrackedObject& obj) const
{
  const swipebot_msgs::SemanticClass* cls = classes_ ? classes_->find(obj.class_id) : nullptr;
  return cls && cls->lidar_transparent;
}

double ObjectTracker::maxSize(const TrackedObject& obj) const
{
  const swipebot_msgs::SemanticClass* cls = classes_ ? classes_->find(obj.class_id) : nullptr;
  return cls ? cls->max_size_m : 0.0;
}

void keepRemembered(std::vector<Point2>& view, std::vector<Point2> remembered, double max_size)
{
  if (!(max_size > 0.0) || view.empty())
  {
    view.insert(view.end(), remembered.begin(), remembered.end());
    return;
  }
  Point2 mean{ 0.0, 0.0 };
  for (const Point2& p : view)
  {
    mean.x += p.x / static_cast<double>(view.size());
    mean.y += p.y / static_cast<double>(view.size());
  }
  std::sort(remembered.begin(), remembered.end(),
            [&](const Point2& a, const Point2& b)
            { return std::hypot(a.x - mean.x, a.y - mean.y) < std::hypot(b.x - mean.x, b.y - mean.y); });
  for (const Point2& r : remembered)
  {
    const bool fits = std::all_of(view.begin(), view.end(),
                                  [&](const Point2& p) { return std::hypot(r.x - p.x, r.y - p.y) <= max_size; });
    if (fits)
    {
      view.push_back(r);
    }
  }
}

bool ObjectTracker::trimToUnproven(TrackedObject& obj, const CostmapGrid& grid, const WorldModel& world) const
{
  const bool lidar = !lidarTransparent(obj);
  const double h = 0.5 * grid.resolution();
  std::vector<Point2> corners;
  std::size_t cells = 0;
  // The camera hull, not the footprint: the footprint's LIDAR growth (a wall beside a vase) is never
  // proven free, and taken into the camera hull it would grow again by lidar_growth every scan.
  rasterizePolygon(
      grid, obj.observed, 0.0,
      [&](int i, int j)
      {
        if (world.provenFree(grid.index(i, j), lidar))
        {
          return;
        }
        ++cells;
        double x, y;
        grid.mapToWorld(i, j, x, y);
        corners.insert(corners.end(), { { x - h, y - h }, { x + h, y - h }, { x + h, y + h }, { x - h, y + h } });
      });
  if (static_cast<double>(cells) * grid.resolution() * grid.resolution() < params_.trim_min_area)
  {
    return false;
  }
  obj.observed = convexHull(std::move(corners));
  obj.footprint = obj.observed;
  refresh(obj);
  return true;
}

double ObjectTracker::freeFraction(const TrackedObject& obj, const CostmapGrid& grid, const WorldModel& world) const
{
  // Interior cells only (one cell in from the hull): depth rays and LIDAR rays graze the edges.
  std::size_t total = 0;
  std::size_t free = 0;
  const bool lidar = !lidarTransparent(obj);
  auto count = [&](int i, int j)
  {
    ++total;
    free += world.provenFree(grid.index(i, j), lidar) ? 1 : 0;
  };
  rasterizePolygon(grid, obj.footprint, -grid.resolution(), count);
  if (total == 0)
  {
    rasterizePolygon(grid, obj.footprint, 0.0, count);
  }
  return total == 0 ? 0.0 : static_cast<double>(free) / total;
}

namespace
{
double hullGap(const Polygon& a, const Polygon& b)
{
  if (convexPolygonsOverlap(a, b))
  {
    return 0.0;
  }
  double d = 1e300;
  for (const Point2& v : a)
  {
    d = std::min(d, distanceToPolygon(b, v.x, v.y));
  }
  for (const Point2& v : b)
  {
    d = std::min(d, distanceToPolygon(a, v.x, v.y));
  }
  return d;
}

/// Greedy association, same class only: a cluster overlapping a track's camera hull first (a close object is seen in
/// part, its view's centroid far from the whole object's), then the nearest camera-hull centroid within
/// match_distance; each cluster and each track at most once. Only clusters with eligible[c]. Returns each cluster's
/// track index, -1 for none. Camera against camera: the LIDAR growth of a published footprint would shift the centroid.
std::vector<int> associate(const std::vector<Cluster>& clusters, const std::vector<bool>& eligible,
                           const std::vector<TrackedObject>& tracks, double match_distance)
{
  struct Pair
  {
    bool overlap;
    double d;
    std::size_t c;
    std::size_t o;
  };
  std::vector<Pair> pairs;
  for (std::size_t c = 0; c < clusters.size(); ++c)
  {
    for (std::size_t o = 0; o < tracks.size() && eligible[c]; ++o)
    {
      if (clusters[c].class_id != tracks[o].class_id)
      {
        continue;
      }
      const Point2 oc = polygonCentroid(tracks[o].observed);
      const double d = std::hypot(clusters[c].centroid.x - oc.x, clusters[c].centroid.y - oc.y);
      const bool overlap = convexPolygonsOverlap(clusters[c].hull, tracks[o].observed);
      if (overlap || d <= match_distance)
      {
        pairs.push_back(Pair{ overlap, d, c, o });
      }
    }
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& a, const Pair& b) { return a.overlap != b.overlap ? a.overlap : a.d < b.d; });
  std::vector<int> track_of_cluster(clusters.size(), -1);
  std::vector<bool> taken(tracks.size(), false);
  for (const Pair& p : pairs)
  {
    if (track_of_cluster[p.c] >= 0 || taken[p.o])
    {
      continue;
    }
    track_of_cluster[p.c] = static_cast<int>(p.o);
    taken[p.o] = true;
  }
  return track_of_cluster;
}

std::size_t findRoot(std::vector<std::size_t>& parent, std::size_t k)
{
  while (parent[k] != k)
  {
    parent[k] = parent[parent[k]];
    k = parent[k];
  }
  return k;
}
}  // namespace

void ObjectTracker::mergeMislabelledParts(std::vector<Cluster>& clusters) const
{
  if (params_.part_ratio <= 0.0 || clusters.size() < 2)
  {
    return;
  }
  // A cluster P is a mislabelled part when the clusters of one other class C that touch it (hulls
  // within part_gap: the network's patch splits the object's own clusters) hold more than
  // 1 / part_ratio times its voxels and their joint hull contains P's centroid (a real object
  // beside them lies outside it). P and those clusters become one object of class C.
  std::vector<std::size_t> parent(clusters.size());
  for (std::size_t k = 0; k < parent.size(); ++k)
  {
    parent[k] = k;
  }
  for (std::size_t p = 0; p < clusters.size(); ++p)
  {
    const Cluster& part = clusters[p];
    std::vector<std::uint8_t> classes;
    for (std::size_t q = 0; q < clusters.size(); ++q)
    {
      if (clusters[q].class_id != part.class_id &&
          std::find(classes.begin(), classes.end(), clusters[q].class_id) == classes.end())
      {
        classes.push_back(clusters[q].class_id);
      }
    }
    for (const std::uint8_t c : classes)
    {
      std::vector<std::size_t> touching;
      std::vector<Point2> joint;
      std::size_t voxels = 0;
      for (std::size_t q = 0; q < clusters.size(); ++q)
      {
        if (clusters[q].class_id == c && hullGap(part.hull, clusters[q].hull) <= params_.part_gap)
        {
          touching.push_back(q);
          joint.insert(joint.end(), clusters[q].hull.begin(), clusters[q].hull.end());
          voxels += clusters[q].num_voxels;
        }
      }
      if (touching.empty() || static_cast<double>(part.num_voxels) >= params_.part_ratio * static_cast<double>(voxels))
      {
        continue;
      }
      const Polygon hull = convexHull(std::move(joint));
      if (hull.size() < 3 || !pointInPolygon(hull, part.centroid.x, part.centroid.y))
      {
        continue;
      }
      for (const std::size_t q : touching)
      {
        parent[findRoot(parent, q)] = findRoot(parent, p);
      }
      break;
    }
  }
  std::vector<Cluster> merged;
  std::vector<int> slot(clusters.size(), -1);
  for (std::size_t k = 0; k < clusters.size(); ++k)
  {
    const std::size_t r = findRoot(parent, k);
    if (slot[r] < 0)
    {
      slot[r] = static_cast<int>(merged.size());
      merged.emplace_back();
    }
  }
  // Class of each merged object: the class with the most voxels in it.
  std::vector<std::vector<std::pair<std::uint8_t, std::size_t>>> votes(merged.size());
  std::vector<std::vector<Point2>> points(merged.size());
  for (std::size_t k = 0; k < clusters.size(); ++k)
  {
    const int m = slot[findRoot(parent, k)];
    auto& v = votes[m];
    auto it = std::find_if(v.begin(), v.end(), [&](const auto& e) { return e.first == clusters[k].class_id; });
    if (it == v.end())
    {
      v.emplace_back(clusters[k].class_id, clusters[k].num_voxels);
    }
    else
    {
      it->second += clusters[k].num_voxels;
    }
    points[m].insert(points[m].end(), clusters[k].hull.begin(), clusters[k].hull.end());
    merged[m].num_voxels += clusters[k].num_voxels;
  }
  for (std::size_t m = 0; m < merged.size(); ++m)
  {
    merged[m].class_id = std::max_element(votes[m].begin(), votes[m].end(),
                                          [](const auto& a, const auto& b) { return a.second < b.second; })
                             ->first;
    merged[m].hull = convexHull(std::move(points[m]));
    merged[m].area_m2 = polygonArea(merged[m].hull);
    merged[m].centroid = polygonCentroid(merged[m].hull);
  }
  clusters = std::move(merged);
}

void ObjectTracker::update(const std::vector<Cluster>& clusters, double stamp_s, const CostmapGrid& grid,
                           WorldModel& world)
{
  std::vector<TrackedObject>& objects = world.objects;
  constexpr int kUnmatched = -1;      // a new object
  constexpr int kPartOfMatched = -2;  // joins the object that another cluster matched (extra_parts)
  std::vector<int> match_of_cluster =
      associate(clusters, std::vector<bool>(clusters.size(), true), objects, params_.match_distance);
  std::vector<bool> object_matched(objects.size(), false);
  for (const int o : match_of_cluster)
  {
    if (o >= 0)
    {
      object_matched[o] = true;
    }
  }
  // Objects do not interpenetrate: a further cluster of the same class whose centroid lies inside
  // an object's camera hull is another part of that object (a close box seen in two pieces), not a
  // new object beside it.
  std::vector<std::vector<std::size_t>> extra_parts(objects.size());
  for (std::size_t c = 0; c < clusters.size(); ++c)
  {
    for (std::size_t o = 0; o < objects.size() && match_of_cluster[c] == kUnmatched; ++o)
    {
      if (object_matched[o] && clusters[c].class_id == objects[o].class_id && objects[o].observed.size() >= 3 &&
          pointInPolygon(objects[o].observed, clusters[c].centroid.x, clusters[c].centroid.y))
      {
        extra_parts[o].push_back(c);
        match_of_cluster[c] = kPartOfMatched;
      }
    }
  }

  // The tracked analogue of mergeMislabelledParts: a small cluster of another class whose centroid
  // lies inside the camera hull of an object seen this frame is a mislabelled patch of it (close up
  // the frame shows only the near face, so the patch on the top or far edge does not touch that
  // face's cluster, but the object's tracked hull still holds it). Small: fewer than part_ratio of
  // the voxels the object's own clusters have this frame. A real object beside it lies outside.
  if (params_.part_ratio > 0.0)
  {
    std::vector<std::size_t> own_voxels(objects.size(), 0);
    for (std::size_t c = 0; c < clusters.size(); ++c)
    {
      if (match_of_cluster[c] >= 0)
      {
        own_voxels[match_of_cluster[c]] += clusters[c].num_voxels;
      }
    }
    for (std::size_t o = 0; o < objects.size(); ++o)
    {
      for (const std::size_t part : extra_parts[o])
      {
        own_voxels[o] += clusters[part].num_voxels;
      }
    }
    for (std::size_t c = 0; c < clusters.size(); ++c)
    {
      for (std::size_t o = 0; o < objects.size() && match_of_cluster[c] == kUnmatched; ++o)
      {
        if (object_matched[o] && clusters[c].class_id != objects[o].class_id && objects[o].observed.size() >= 3 &&
            static_cast<double>(clusters[c].num_voxels) < params_.part_ratio * static_cast<double>(own_voxels[o]) &&
            pointInPolygon(objects[o].observed, clusters[c].centroid.x, clusters[c].centroid.y))
        {
          extra_parts[o].push_back(c);
          match_of_cluster[c] = kPartOfMatched;
        }
      }
    }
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
    // of the image, the hidden far side) are kept. A hull vertex is a corner: its own cell and
    // its neighbours are part floor (seen free beside the object), so the test is 1.5 cells inwards.
    std::vector<Point2> pts = cl.hull;
    for (const std::size_t part : extra_parts[match_of_cluster[c]])
    {
      pts.insert(pts.end(), clusters[part].hull.begin(), clusters[part].hull.end());
    }
    const Point2 inner = polygonCentroid(obj.observed);
    const bool lidar = !lidarTransparent(obj);
    std::vector<Point2> remembered;
    for (const Point2& v : obj.observed)
    {
      const double dx = inner.x - v.x;
      const double dy = inner.y - v.y;
      const double len = std::hypot(dx, dy);
      const double step = len > 1.5 * grid.resolution() ? 1.5 * grid.resolution() / len : 0.0;
      int i, j;
      if (grid.worldToMap(v.x + step * dx, v.y + step * dy, i, j) && !world.provenFree(grid.index(i, j), lidar))
      {
        remembered.push_back(v);
      }
    }
    keepRemembered(pts, std::move(remembered), maxSize(obj));
    obj.observed = convexHull(std::move(pts));
    obj.footprint = obj.observed;
    obj.last_seen_s = stamp_s;
    ++obj.times_seen;
    refresh(obj);
  }
  // A cluster no tracked object took is a candidate until it has been seen confirm_frames times: only a
  // confirmed one becomes an object, or replaces one of another class.
  std::vector<bool> unmatched(clusters.size());
  for (std::size_t c = 0; c < clusters.size(); ++c)
  {
    unmatched[c] = match_of_cluster[c] == kUnmatched;
  }
  std::vector<int> times_seen;
  const std::vector<bool> confirmed = confirm(clusters, unmatched, stamp_s, times_seen);
  // Unseen objects stay (out of view is not gone) unless their cells are proven free, or a new
  // (confirmed) observation of another class now covers them (a relabelled object).
  for (std::size_t o = 0; o < objects.size(); ++o)
  {
    if (object_matched[o])
    {
      continue;
    }
    if (freeFraction(objects[o], grid, world) >= params_.clear_fraction &&
        !(params_.trim_min_area > 0.0 && trimToUnproven(objects[o], grid, world)))
    {
      remove[o] = true;
      continue;
    }
    for (std::size_t c = 0; c < clusters.size(); ++c)
    {
      if (confirmed[c] && clusters[c].hull.size() >= 3 &&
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
    if (!confirmed[c])
    {
      continue;
    }
    TrackedObject obj;
    obj.id = next_id_++;
    obj.class_id = clusters[c].class_id;
    obj.observed = clusters[c].hull;
    obj.footprint = obj.observed;
    obj.last_seen_s = stamp_s;
    obj.times_seen = times_seen[c];
    refresh(obj);
    kept.push_back(std::move(obj));
  }
  objects = std::move(kept);
  noteSeenApart(objects, stamp_s);
  mergeInterpenetrating(objects);
  ++world.epoch;
  if (world.epoch == 0)
  {
    world.resetFreeEvidence(world.free_epoch.size());
    world.epoch = 1;
  }
}

std::vector<bool> ObjectTracker::confirm(const std::vector<Cluster>& clusters, const std::vector<bool>& unmatched,
                                         double stamp_s, std::vector<int>& times_seen)
{
  std::vector<bool> confirmed(clusters.size(), false);
  times_seen.assign(clusters.size(), 1);
  candidates_.erase(
      std::remove_if(candidates_.begin(), candidates_.end(),
                     [&](const TrackedObject& k) { return stamp_s - k.last_seen_s > params_.confirm_window; }),
      candidates_.end());
  // Each unmatched cluster takes a candidate as clusters take tracked objects (associate); a promoted candidate
  // leaves the list, a cluster that took none starts one.
  const std::vector<int> candidate_of = associate(clusters, unmatched, candidates_, params_.match_distance);
  std::vector<bool> promoted(candidates_.size(), false);
  std::vector<TrackedObject> started;
  for (std::size_t c = 0; c < clusters.size(); ++c)
  {
    if (!unmatched[c])
    {
      continue;
    }
    TrackedObject seen;
    seen.class_id = clusters[c].class_id;
    seen.observed = clusters[c].hull;
    seen.footprint = clusters[c].hull;
    seen.centroid = clusters[c].centroid;
    seen.last_seen_s = stamp_s;
    seen.times_seen = candidate_of[c] >= 0 ? candidates_[candidate_of[c]].times_seen + 1 : 1;
    times_seen[c] = seen.times_seen;
    confirmed[c] = seen.times_seen >= params_.confirm_frames;
    if (candidate_of[c] >= 0)
    {
      promoted[candidate_of[c]] = confirmed[c];
      candidates_[candidate_of[c]] = std::move(seen);
    }
    else if (!confirmed[c])
    {
      started.push_back(std::move(seen));
    }
  }
  std::vector<TrackedObject> kept;
  for (std::size_t k = 0; k < candidates_.size(); ++k)
  {
    if (!promoted[k])
    {
      kept.push_back(std::move(candidates_[k]));
    }
  }
  kept.insert(kept.end(), std::make_move_iterator(started.begin()), std::make_move_iterator(started.end()));
  candidates_ = std::move(kept);
  return confirmed;
}

void ObjectTracker::noteSeenApart(const std::vector<TrackedObject>& objects, double stamp_s)
{
  for (std::size_t a = 0; a < objects.size(); ++a)
  {
    for (std::size_t b = a + 1; b < objects.size(); ++b)
    {
      const TrackedObject& p = objects[a];
      const TrackedObject& q = objects[b];
      if (p.class_id == q.class_id && p.last_seen_s == stamp_s && q.last_seen_s == stamp_s && !p.observed.empty() &&
          !q.observed.empty() && hullGap(p.observed, q.observed) > params_.part_gap)
      {
        seen_apart_.emplace(std::min(p.id, q.id), std::max(p.id, q.id));
      }
    }
  }
}

bool ObjectTracker::isPieceOf(const TrackedObject& a, const TrackedObject& b) const
{
  if (seen_apart_.count({ std::min(a.id, b.id), std::max(a.id, b.id) }) != 0)
  {
    return false;
  }
  const double max_size = maxSize(a);
  const double area_a = polygonArea(a.observed), area_b = polygonArea(b.observed);
  if (!(max_size > 0.0) || !(std::min(area_a, area_b) < params_.part_ratio * std::max(area_a, area_b)) ||
      hullGap(a.observed, b.observed) > params_.part_gap)
  {
    return false;
  }
  for (const Point2& p : a.observed)
  {
    for (const Point2& q : b.observed)
    {
      if (std::hypot(p.x - q.x, p.y - q.y) > max_size)
      {
        return false;
      }
    }
  }
  return true;
}

void ObjectTracker::mergeInterpenetrating(std::vector<TrackedObject>& objects) const
{
  // Two objects of one class, the camera-hull centroid of one inside the other's camera hull, are
  // one object seen in pieces (a track born from a partial view): the older id (lower) takes in the
  // younger's extent, and its too-heavy feedback when the younger had it. So is a small piece
  // touching a larger object of its class when together they fit the class's size (isPieceOf).
  std::sort(objects.begin(), objects.end(), [](const TrackedObject& a, const TrackedObject& b) { return a.id < b.id; });
  std::vector<bool> gone(objects.size(), false);
  for (std::size_t a = 0; a < objects.size(); ++a)
  {
    for (std::size_t b = a + 1; b < objects.size() && !gone[a]; ++b)
    {
      TrackedObject& older = objects[a];
      const TrackedObject& younger = objects[b];
      if (gone[b] || older.class_id != younger.class_id || older.observed.size() < 3 || younger.observed.size() < 3)
      {
        continue;
      }
      const Point2 co = polygonCentroid(older.observed), cy = polygonCentroid(younger.observed);
      if (!pointInPolygon(older.observed, cy.x, cy.y) && !pointInPolygon(younger.observed, co.x, co.y) &&
          !isPieceOf(older, younger))
      {
        continue;
      }
      std::vector<Point2> pts = older.observed;
      pts.insert(pts.end(), younger.observed.begin(), younger.observed.end());
      older.observed = convexHull(std::move(pts));
      older.footprint = older.observed;
      older.too_heavy = older.too_heavy || younger.too_heavy;
      older.last_seen_s = std::max(older.last_seen_s, younger.last_seen_s);
      older.times_seen += younger.times_seen;
      refresh(older);
      gone[b] = true;
    }
  }
  std::vector<TrackedObject> kept;
  kept.reserve(objects.size());
  for (std::size_t k = 0; k < objects.size(); ++k)
  {
    if (!gone[k])
    {
      kept.push_back(std::move(objects[k]));
    }
  }
  objects = std::move(kept);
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
  // Each hit is claimed by at most one object: the nearest camera hull among the objects whose
  // surface its segment is. Another object's camera hull nearer than that never loses the hit.
  std::vector<Polygon> grown;
  grown.reserve(world.objects.size());
  for (const TrackedObject& obj : world.objects)
  {
    grown.push_back(obj.observed);
  }
  // An open frame has no surface in the scan plane, only legs (attachPost): a wall or a neighbour
  // behind a food trolley is not the trolley's (random:53: a wall segment doubled a trolley's footprint).
  std::vector<bool> has_surface(world.objects.size());
  for (std::size_t o = 0; o < world.objects.size(); ++o)
  {
    has_surface[o] = !world.objects[o].observed.empty() && !lidarTransparent(world.objects[o]);
  }
  std::vector<bool> attached(world.objects.size());
  for (const auto& seg : segments)
  {
    for (std::size_t o = 0; o < world.objects.size(); ++o)
    {
      int on_surface = 0;
      for (std::size_t k = seg.first; has_surface[o] && k < seg.second && on_surface < params_.lidar_attach_hits; ++k)
      {
        on_surface +=
            distanceToPolygon(world.objects[o].observed, scan.ends[k].x, scan.ends[k].y) <= params_.lidar_attach ? 1
                                                                                                                 : 0;
      }
      attached[o] = on_surface >= params_.lidar_attach_hits;
    }
    if (std::find(attached.begin(), attached.end(), true) == attached.end())
    {
      attachPost(scan, seg, world, grown);
      continue;
    }
    for (std::size_t k = seg.first; k < seg.second; ++k)
    {
      std::size_t best = world.objects.size();
      double best_d = params_.lidar_growth;
      double other_d = 1e300;  // nearest camera hull of an object this segment is not a surface of
      for (std::size_t o = 0; o < world.objects.size(); ++o)
      {
        if (world.objects[o].observed.empty())
        {
          continue;
        }
        const double d = distanceToPolygon(world.objects[o].observed, scan.ends[k].x, scan.ends[k].y);
        if (!attached[o])
        {
          other_d = std::min(other_d, d);
        }
        else if (d <= best_d)
        {
          best = o;
          best_d = d;
        }
      }
      if (best < world.objects.size() && best_d <= other_d)
      {
        grown[best].push_back(scan.ends[k]);
      }
    }
  }
  for (std::size_t o = 0; o < world.objects.size(); ++o)
  {
    TrackedObject& obj = world.objects[o];
    if (obj.observed.empty())
    {
      continue;
    }
    obj.footprint = grown[o].size() > obj.observed.size() ? convexHull(std::move(grown[o])) : obj.observed;
    refresh(obj);
  }
}

void ObjectTracker::attachPost(const ScanObservation& scan, const std::pair<std::size_t, std::size_t>& seg,
                               const WorldModel& world, std::vector<Polygon>& grown) const
{
  if (params_.lidar_post_reach <= 0.0)
  {
    return;
  }
  for (std::size_t a = seg.first; a < seg.second; ++a)
  {
    for (std::size_t b = a + 1; b < seg.second; ++b)
    {
      if (std::hypot(scan.ends[a].x - scan.ends[b].x, scan.ends[a].y - scan.ends[b].y) > params_.lidar_post_size)
      {
        return;  // a surface, not a post
      }
    }
  }
  const Point2& p = scan.ends[seg.first];
  std::size_t best = world.objects.size();
  double best_d = params_.lidar_post_reach;
  for (std::size_t o = 0; o < world.objects.size(); ++o)
  {
    // Only an open frame stands on legs: a post near a box is something else (random:64, a leg of a
    // trolley the camera had not seen joined a pushed box 0.5 m away, which then closed the gap beside it).
    const Polygon& hull = world.objects[o].observed;
    const double d = hull.empty() || !lidarTransparent(world.objects[o]) ? 1e300 : distanceToPolygon(hull, p.x, p.y);
    if (d <= best_d)
    {
      best = o;
      best_d = d;
    }
  }
  if (best < world.objects.size())
  {
    grown[best].insert(grown[best].end(), scan.ends.begin() + static_cast<std::ptrdiff_t>(seg.first),
                       scan.ends.begin() + static_cast<std::ptrdiff_t>(seg.second));
  }
}

void ObjectTracker::pushOutOfRobot(WorldModel& world) const
{
  if (!world.robot_valid)
  {
    return;
  }
  const double rx = world.robot.x;
  const double ry = world.robot.y;
  for (TrackedObject& obj : world.objects)
  {
    if (obj.observed.size() < 3 || pointInPolygon(obj.observed, rx, ry))
    {
      continue;
    }
    const Point2 q = closestPointOnBoundary(obj.observed, rx, ry);
    const double d = std::hypot(q.x - rx, q.y - ry);
    const double depth = world.robot_radius - d;
    if (!(depth > 0.0) || d < 1e-6)
    {
      continue;
    }
    const double ux = (q.x - rx) / d;
    const double uy = (q.y - ry) / d;
    for (Point2& v : obj.observed)
    {
      v.x += depth * ux;
      v.y += depth * uy;
    }
    for (Point2& v : obj.footprint)
    {
      v.x += depth * ux;
      v.y += depth * uy;
    }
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
  candidates_.clear();
  seen_apart_.clear();
}

}  // namespace swipebot_costmap_layers
