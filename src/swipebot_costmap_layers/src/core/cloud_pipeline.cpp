// The only translation unit of the core that includes PCL (PCL headers compile slowly).
#include "swipebot_costmap_layers/cloud_pipeline.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <swipebot_msgs/semantic_classes.h>

namespace swipebot_costmap_layers
{
namespace
{
constexpr std::uint8_t kKindUnknown = 0;
constexpr std::uint8_t kKindBackground = 1;
constexpr std::uint8_t kKindObject = 2;
constexpr std::uint8_t kKindFragile = 3;  // an object class that is fragile (min_fragile_range)

/// Raw-point statistics of one voxel: centroid sums and the xy extent (for accurate hulls).
struct Voxel
{
  std::uint64_t key{ 0 };
  float sx{ 0 }, sy{ 0 }, sz{ 0 };
  float min_x{ 0 }, max_x{ 0 }, min_y{ 0 }, max_y{ 0 };
  std::uint32_t n{ 0 };
  std::uint8_t label{ 0 };
};

/// floor() for floats in a sane range (|v| < 2^31), without the libm call.
std::int64_t fastFloor(float v)
{
  const auto i = static_cast<std::int64_t>(v);
  return i - (static_cast<float>(i) > v ? 1 : 0);
}

float readFloat(const std::uint8_t* p)
{
  float v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/// Label as an int; -1 when it cannot be a class id.
int readLabel(const std::uint8_t* p, CloudView::LabelType type)
{
  switch (type)
  {
    case CloudView::LabelType::kUint8:
      return *p;
    case CloudView::LabelType::kUint16:
    {
      std::uint16_t v;
      std::memcpy(&v, p, sizeof v);
      return v;
    }
    case CloudView::LabelType::kUint32:
    {
      std::uint32_t v;
      std::memcpy(&v, p, sizeof v);
      return v > 255u ? -1 : static_cast<int>(v);
    }
    case CloudView::LabelType::kInt32:
    {
      std::int32_t v;
      std::memcpy(&v, p, sizeof v);
      return v > 255 ? -1 : v;
    }
    case CloudView::LabelType::kFloat32:
    {
      const float f = readFloat(p);
      return (std::isfinite(f) && f >= 0.0f && f <= 255.0f && f == std::floor(f)) ? static_cast<int>(f) : -1;
    }
  }
  return -1;
}
/// SOR also trims the edge and corner voxels of a clean surface (their neighbours are farther
/// than an interior voxel's) and can cut an object in two along an edge. Give back every removed
/// voxel that touches a kept one (two rounds: an edge is removed on both faces); isolated
/// outliers and flying-pixel streaks stay removed.
void restoreTouching(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& pc, double touch, pcl::Indices& kept)
{
  std::vector<char> is_kept(pc->size(), 0);
  for (const auto idx : kept)
  {
    is_kept[idx] = 1;
  }
  pcl::search::KdTree<pcl::PointXYZ> tree;
  tree.setInputCloud(pc);
  pcl::Indices nn;
  std::vector<float> nn_d2;
  for (int round = 0; round < 2; ++round)
  {
    std::vector<pcl::index_t> back;
    for (std::size_t k = 0; k < pc->size(); ++k)
    {
      if (is_kept[k] || tree.radiusSearch((*pc)[k], touch, nn, nn_d2) == 0)
      {
        continue;
      }
      for (const auto n : nn)
      {
        if (is_kept[n])
        {
          back.push_back(static_cast<pcl::index_t>(k));
          break;
        }
      }
    }
    if (back.empty())
    {
      break;
    }
    for (const auto k : back)
    {
      is_kept[k] = 1;
      kept.push_back(k);
    }
  }
  std::sort(kept.begin(), kept.end());
}

/// The camera sees the near faces only. A footprint shallower than `depth` is extended to `depth`
/// away from the camera, perpendicular to the face it shows (the hull's principal axis): along
/// the ray to the object, a face seen at an angle would be swept sideways into its neighbours.
/// A roundish hull (no dominant face) is extended along the ray.
void extendAwayFrom(Polygon& hull, const Point2& camera, double depth)
{
  if (depth <= 0.0 || hull.empty())
  {
    return;
  }
  const Point2 c = polygonCentroid(hull);
  double ux = c.x - camera.x;
  double uy = c.y - camera.y;
  const double norm = std::hypot(ux, uy);
  if (norm < 1e-6)
  {
    return;
  }
  ux /= norm;
  uy /= norm;
  if (hull.size() >= 2)
  {
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (const Point2& v : hull)
    {
      sxx += (v.x - c.x) * (v.x - c.x);
      sxy += (v.x - c.x) * (v.y - c.y);
      syy += (v.y - c.y) * (v.y - c.y);
    }
    // Eigenvalues of the 2x2 scatter; the face's normal is the minor axis.
    const double tr = sxx + syy;
    const double disc = std::sqrt(std::max(0.0, 0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy));
    const double major = 0.5 * tr + disc;
    const double minor = 0.5 * tr - disc;
    if (major > 0.0 && minor < 0.25 * major)
    {
      const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);  // major axis
      double nx = -std::sin(angle);
      double ny = std::cos(angle);
      if (nx * ux + ny * uy < 0.0)
      {
        nx = -nx;
        ny = -ny;
      }
      ux = nx;
      uy = ny;
    }
  }
  double lo = 1e30, hi = -1e30;
  for (const Point2& v : hull)
  {
    const double s = v.x * ux + v.y * uy;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  const double shift = depth - (hi - lo);
  if (shift <= 0.0)
  {
    return;
  }
  std::vector<Point2> pts = hull;
  for (const Point2& v : hull)
  {
    pts.push_back(Point2{ v.x + shift * ux, v.y + shift * uy });
  }
  hull = convexHull(std::move(pts));
}
}  // namespace

std::string CloudView::check() const
{
  if (x_offset < 0 || y_offset < 0 || z_offset < 0)
  {
    return "no FLOAT32 'x', 'y', 'z' fields";
  }
  if (label_offset < 0)
  {
    return "no 'label' field (expected UINT32 at offset 12, see docs/architecture.md)";
  }
  const int widest = std::max({ x_offset, y_offset, z_offset, label_offset, confidence_offset }) + 4;
  if (point_step < static_cast<std::size_t>(widest) && num_points > 0)
  {
    return "point_step " + std::to_string(point_step) + " is smaller than its fields";
  }
  if (num_points > 0 && data == nullptr)
  {
    return "no data";
  }
  return "";
}

void CloudPipelineParams::validate() const
{
  auto fail = [](const std::string& what) { throw std::invalid_argument("cloud parameter " + what); };
  if (!(max_obstacle_height > min_obstacle_height))
  {
    fail("max_obstacle_height must be > min_obstacle_height");
  }
  if (!(max_range > 0.0))
  {
    fail("max_range must be > 0");
  }
  if (!(min_fragile_range >= 0.0 && min_fragile_range < max_range))
  {
    fail("min_fragile_range must be in [0, max_range)");
  }
  if (!(min_confidence >= 0.0 && min_confidence <= 1.0))
  {
    fail("min_confidence must be in [0, 1]");
  }
  if (!(voxel_leaf > 0.0 && voxel_leaf < 1.0))
  {
    fail("voxel_leaf must be in (0, 1) m");
  }
  if (sor_mean_k < 0 || !(sor_stddev > 0.0))
  {
    fail("sor_mean_k must be >= 0 and sor_stddev > 0");
  }
  if (!(cluster_tolerance > 0.0) || min_cluster_voxels < 1)
  {
    fail("cluster_tolerance must be > 0 and min_cluster_voxels >= 1");
  }
  if (!(min_footprint_depth >= 0.0 && min_footprint_depth < 5.0))
  {
    fail("min_footprint_depth must be in [0, 5) m");
  }
}

/// Per-class voxel grid as an open-addressing hash table that grows with the number of voxels
/// (not points): a frame's few thousand voxels stay in cache.
struct CloudPipeline::Impl
{
  std::vector<std::uint64_t> keys;  ///< 0 = empty slot (object labels are >= 1, so keys are not 0)
  std::vector<std::int32_t> slots;
  std::vector<Voxel> voxels;
  int bits{ 0 };
  std::uint64_t last_key{ 0 };  ///< consecutive pixels mostly fall into the same voxel
  std::int32_t last_index{ -1 };

  void reset()
  {
    bits = 12;
    keys.assign(std::size_t(1) << bits, 0);
    slots.resize(std::size_t(1) << bits);
    voxels.clear();
    last_key = 0;
    last_index = -1;
  }

  std::size_t home(std::uint64_t key) const
  {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> (64 - bits));
  }

  void grow()
  {
    ++bits;
    keys.assign(std::size_t(1) << bits, 0);
    slots.resize(std::size_t(1) << bits);
    const std::size_t mask = keys.size() - 1;
    for (std::size_t k = 0; k < voxels.size(); ++k)
    {
      std::size_t s = home(voxels[k].key);
      while (keys[s] != 0)
      {
        s = (s + 1) & mask;
      }
      keys[s] = voxels[k].key;
      slots[s] = static_cast<std::int32_t>(k);
    }
  }

  Voxel& find(std::uint64_t key)
  {
    if (key == last_key)
    {
      return voxels[last_index];
    }
    if (2 * (voxels.size() + 1) > keys.size())
    {
      grow();
    }
    const std::size_t mask = keys.size() - 1;
    std::size_t s = home(key);
    while (keys[s] != key)
    {
      if (keys[s] == 0)
      {
        keys[s] = key;
        slots[s] = static_cast<std::int32_t>(voxels.size());
        voxels.emplace_back();
        voxels.back().key = key;
        break;
      }
      s = (s + 1) & mask;
    }
    last_key = key;
    last_index = slots[s];
    return voxels[last_index];
  }
};

CloudPipeline::CloudPipeline() : impl_(new Impl)
{
}

CloudPipeline::~CloudPipeline() = default;

void CloudPipeline::configure(const CloudPipelineParams& params, const swipebot_msgs::SemanticClasses& classes)
{
  params.validate();
  params_ = params;
  class_kind_.fill(kKindUnknown);
  for (const auto& c : classes.classes())
  {
    class_kind_[c.id] = c.id == 0 ? kKindBackground : c.fragile ? kKindFragile : kKindObject;
  }
}

std::vector<Cluster> CloudPipeline::process(const CloudView& cloud, const Eigen::Isometry3f& cloud_to_map,
                                            const CostmapGrid& grid, WorldModel& world, CloudStats* stats_out)
{
  CloudStats stats;
  stats.input = cloud.num_points;
  std::vector<Cluster> clusters;
  const std::string problem = cloud.check();
  if (!problem.empty())
  {
    throw std::invalid_argument("cloud rejected: " + problem);
  }
  Impl& d = *impl_;
  d.reset();
  const float inv_leaf = static_cast<float>(1.0 / params_.voxel_leaf);

  const Eigen::Matrix3f r = cloud_to_map.linear();
  const Eigen::Vector3f t = cloud_to_map.translation();
  const float z_lo = static_cast<float>(params_.min_obstacle_height);
  const float z_hi = static_cast<float>(params_.max_obstacle_height);
  const float range2 = static_cast<float>(params_.max_range * params_.max_range);
  const float near2 = static_cast<float>(params_.min_fragile_range * params_.min_fragile_range);
  const float min_conf = static_cast<float>(params_.min_confidence);
  const float inv_res = static_cast<float>(1.0 / grid.resolution());
  const float ox = static_cast<float>(grid.originX());
  const float oy = static_cast<float>(grid.originY());
  const int sx = grid.sizeX();
  const int sy = grid.sizeY();
  const std::uint32_t epoch = world.epoch;
  const std::size_t cells = static_cast<std::size_t>(sx) * static_cast<std::size_t>(sy);

  const std::uint8_t* p = cloud.data;
  for (std::size_t k = 0; k < cloud.num_points; ++k, p += cloud.point_step)
  {
    const float x = readFloat(p + cloud.x_offset);
    const float y = readFloat(p + cloud.y_offset);
    const float z = readFloat(p + cloud.z_offset);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    {
      ++stats.invalid;
      continue;
    }
    const int label = readLabel(p + cloud.label_offset, cloud.label_type);
    const std::uint8_t kind = label < 0 ? kKindUnknown : class_kind_[label];
    if (kind == kKindUnknown)
    {
      ++stats.unknown_label;
      continue;
    }
    const float d2 = x * x + y * y + z * z;
    if (d2 > range2)
    {
      continue;
    }
    const float mx = r(0, 0) * x + r(0, 1) * y + r(0, 2) * z + t.x();
    const float my = r(1, 0) * x + r(1, 1) * y + r(1, 2) * z + t.y();
    const float mz = r(2, 0) * x + r(2, 1) * y + r(2, 2) * z + t.z();
    if (mz < z_lo)
    {
      // Floor seen by a background depth ray: nothing stands on this cell.
      if (kind == kKindBackground)
      {
        ++stats.floor;
        const auto ci = fastFloor((mx - ox) * inv_res);
        const auto cj = fastFloor((my - oy) * inv_res);
        if (ci >= 0 && cj >= 0 && ci < sx && cj < sy)
        {
          world.free_epoch[static_cast<std::size_t>(cj) * sx + ci] = epoch;
        }
      }
      continue;
    }
    if (mz > z_hi)
    {
      continue;
    }
    const auto bi = fastFloor((mx - ox) * inv_res);
    const auto bj = fastFloor((my - oy) * inv_res);
    const bool on_grid = bi >= 0 && bj >= 0 && bi < sx && bj < sy && world.background.size() == cells;
    const std::size_t cell = on_grid ? static_cast<std::size_t>(bj) * sx + bi : 0;
    if (kind == kKindBackground)
    {
      // Background standing in the band: a wall or an unclassified obstacle (an oil barrel). Left to the LIDAR as an
      // obstacle; remembered as no object to push (world.background). Confident points only, as for objects: a
      // network's unsure pixels lie along the edges of objects.
      if (on_grid && (cloud.confidence_offset < 0 || readFloat(p + cloud.confidence_offset) >= min_conf))
      {
        ++stats.background;
        world.background[cell] = 1;
      }
      continue;
    }
    if (kind == kKindFragile && d2 < near2)
    {
      ++stats.too_close;
      continue;
    }
    if (cloud.confidence_offset >= 0)
    {
      const float c = readFloat(p + cloud.confidence_offset);
      if (!(c >= min_conf))
      {
        ++stats.low_confidence;
        continue;
      }
    }
    // Per-class voxel grid: the class is part of the voxel key, so classes never mix.
    ++stats.object_points;
    if (on_grid)
    {
      world.background[cell] = 0;  // an object stands here now
    }
    const std::uint64_t ix = static_cast<std::uint64_t>(fastFloor(mx * inv_leaf) + (1 << 19)) & 0xFFFFF;
    const std::uint64_t iy = static_cast<std::uint64_t>(fastFloor(my * inv_leaf) + (1 << 19)) & 0xFFFFF;
    const std::uint64_t iz = static_cast<std::uint64_t>(fastFloor(mz * inv_leaf) + (1 << 15)) & 0xFFFF;
    const std::uint64_t key = (std::uint64_t(label) << 56) | (ix << 36) | (iy << 16) | iz;
    Voxel& v = d.find(key);
    if (v.n == 0)
    {
      v.label = static_cast<std::uint8_t>(label);
      v.min_x = v.max_x = mx;
      v.min_y = v.max_y = my;
    }
    v.sx += mx;
    v.sy += my;
    v.sz += mz;
    v.min_x = std::min(v.min_x, mx);
    v.max_x = std::max(v.max_x, mx);
    v.min_y = std::min(v.min_y, my);
    v.max_y = std::max(v.max_y, my);
    ++v.n;
  }
  stats.voxels = d.voxels.size();

  // Group voxels by class; then SOR + clustering per class.
  std::array<std::vector<std::int32_t>, 256> by_class;
  for (std::size_t k = 0; k < d.voxels.size(); ++k)
  {
    by_class[d.voxels[k].label].push_back(static_cast<std::int32_t>(k));
  }
  for (int label = 1; label < 256; ++label)
  {
    const std::vector<std::int32_t>& ids = by_class[label];
    if (ids.size() < static_cast<std::size_t>(params_.min_cluster_voxels))
    {
      continue;
    }
    pcl::PointCloud<pcl::PointXYZ>::Ptr pc(new pcl::PointCloud<pcl::PointXYZ>);
    pc->resize(ids.size());
    for (std::size_t k = 0; k < ids.size(); ++k)
    {
      const Voxel& v = d.voxels[ids[k]];
      (*pc)[k] = pcl::PointXYZ(v.sx / v.n, v.sy / v.n, v.sz / v.n);
    }
    pcl::IndicesPtr kept(new pcl::Indices);
    if (params_.sor_mean_k > 0 && ids.size() > static_cast<std::size_t>(params_.sor_mean_k))
    {
      pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
      sor.setInputCloud(pc);
      sor.setMeanK(params_.sor_mean_k);
      sor.setStddevMulThresh(params_.sor_stddev);
      sor.filter(*kept);
    }
    else
    {
      kept->resize(ids.size());
      for (std::size_t k = 0; k < ids.size(); ++k)
      {
        (*kept)[k] = static_cast<pcl::index_t>(k);
      }
    }
    if (kept->size() < ids.size())
    {
      restoreTouching(pc, 1.8 * params_.voxel_leaf, *kept);
    }
    stats.voxels_after_sor += kept->size();
    if (kept->size() < static_cast<std::size_t>(params_.min_cluster_voxels))
    {
      continue;
    }
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    tree->setInputCloud(pc, kept);
    std::vector<pcl::PointIndices> found;
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setClusterTolerance(params_.cluster_tolerance);
    ec.setMinClusterSize(params_.min_cluster_voxels);
    ec.setMaxClusterSize(std::numeric_limits<int>::max());
    ec.setSearchMethod(tree);
    ec.setInputCloud(pc);
    ec.setIndices(kept);
    ec.extract(found);
    std::vector<std::vector<Point2>> corners(found.size());
    for (std::size_t c = 0; c < found.size(); ++c)
    {
      for (const auto idx : found[c].indices)
      {
        const Voxel& v = d.voxels[ids[idx]];
        corners[c].push_back(Point2{ v.min_x, v.min_y });
        corners[c].push_back(Point2{ v.max_x, v.min_y });
        corners[c].push_back(Point2{ v.max_x, v.max_y });
        corners[c].push_back(Point2{ v.min_x, v.max_y });
      }
    }
    for (std::size_t c = 0; c < found.size(); ++c)
    {
      Cluster out;
      out.class_id = static_cast<std::uint8_t>(label);
      out.num_voxels = corners[c].size() / 4;
      out.hull = convexHull(std::move(corners[c]));
      extendAwayFrom(out.hull, Point2{ t.x(), t.y() }, params_.min_footprint_depth);
      out.area_m2 = polygonArea(out.hull);
      out.centroid = polygonCentroid(out.hull);
      clusters.push_back(std::move(out));
    }
  }
  stats.clusters = clusters.size();
  if (stats_out)
  {
    *stats_out = stats;
  }
  return clusters;
}

}  // namespace swipebot_costmap_layers
