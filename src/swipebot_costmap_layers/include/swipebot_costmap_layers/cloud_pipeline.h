// The labelled-cloud pipeline (ROS-free; PCL stays inside cloud_pipeline.cpp):
//   transform to the map frame -> drop NaN / unknown label / low confidence / out of range ->
//   floor points (z below the height band, any label) mark their cells proven free ->
//   points of object classes inside the height band -> per-class voxel downsampling ->
//   Statistical Outlier Removal on the voxels (downsample first: SOR on 300k raw points is far
//   too slow) -> Euclidean clustering per class -> one Cluster per object with a convex hull
//   (extended away from the camera to min_footprint_depth: the far side is hidden).
// Background points inside the band (walls, furniture) are left to the LIDAR as obstacles; their cells are
// remembered in world.background as part of the environment (BackgroundLayer publishes them).
#ifndef SWIPEBOT_COSTMAP_LAYERS_CLOUD_PIPELINE_H
#define SWIPEBOT_COSTMAP_LAYERS_CLOUD_PIPELINE_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "swipebot_costmap_layers/geometry.h"
#include "swipebot_costmap_layers/world_model.h"

namespace swipebot_msgs
{
class SemanticClasses;
}

namespace swipebot_costmap_layers
{
/// A non-owning view of a point cloud buffer (a PointCloud2's data without ROS types).
/// Offsets in bytes within a point; -1 = field absent. x, y, z are FLOAT32, little-endian.
struct CloudView
{
  enum class LabelType
  {
    kUint8,
    kUint16,
    kUint32,
    kInt32,
    kFloat32
  };
  const std::uint8_t* data{ nullptr };
  std::size_t num_points{ 0 };
  std::size_t point_step{ 0 };
  int x_offset{ -1 };
  int y_offset{ -1 };
  int z_offset{ -1 };
  int label_offset{ -1 };
  LabelType label_type{ LabelType::kUint32 };
  int confidence_offset{ -1 };  ///< FLOAT32, optional

  /// Empty when usable, else the reason (e.g. "no 'label' field").
  std::string check() const;
};

struct CloudPipelineParams
{
  double min_obstacle_height{ 0.04 };  ///< m, map z; below: floor (free evidence), removed
  double max_obstacle_height{ 2.0 };   ///< m, map z; above: ceiling, removed
  double max_range{ 6.0 };             ///< m from the camera; farther points are ignored (depth noise)
  /// m from the camera; nearer points of a fragile class are ignored: a close-up (lining up behind an
  /// object, pushing it) fills the image with one face, where a network's labels are least reliable
  /// (patches of the box being pushed called "glass vase"), and a phantom fragile object is a lethal
  /// keep-out in front of the robot. A real one was seen from farther (the tracker keeps it). 0 = off.
  double min_fragile_range{ 0.4 };
  double min_confidence{ 0.7 };      ///< object points with a lower confidence are ignored
  double voxel_leaf{ 0.04 };         ///< m, per-class voxel size
  int sor_mean_k{ 8 };               ///< SOR neighbours; 0 disables SOR
  double sor_stddev{ 1.0 };          ///< SOR threshold in standard deviations
  double cluster_tolerance{ 0.07 };  ///< m, Euclidean clustering distance (< the narrowest gap between objects)
  int min_cluster_voxels{ 4 };       ///< smaller clusters are dropped as noise
  /// m: a camera sees an object's near faces only; a footprint shallower than this along the
  /// viewing direction is extended away from the camera to this depth (0 = off).
  double min_footprint_depth{ 0.3 };
  void validate() const;  ///< throws std::invalid_argument naming the parameter
};

/// One object candidate of one frame.
struct Cluster
{
  std::uint8_t class_id{ 0 };
  Polygon hull;  ///< convex hull of the cluster's raw points (voxel extents), map frame
  Point2 centroid;
  double area_m2{ 0.0 };
  std::size_t num_voxels{ 0 };
};

struct CloudStats
{
  std::size_t input{ 0 };
  std::size_t invalid{ 0 };        ///< NaN / inf coordinates
  std::size_t unknown_label{ 0 };  ///< label not in semantic_classes.yaml
  std::size_t low_confidence{ 0 };
  std::size_t too_close{ 0 };  ///< fragile-class points nearer than min_fragile_range
  std::size_t floor{ 0 };
  std::size_t background{ 0 };     ///< confident background-class points inside the height band (world.background)
  std::size_t object_points{ 0 };  ///< object-class points inside the height band
  std::size_t voxels{ 0 };
  std::size_t voxels_after_sor{ 0 };
  std::size_t clusters{ 0 };
};

class CloudPipeline
{
public:
  CloudPipeline();
  ~CloudPipeline();
  void configure(const CloudPipelineParams& params, const swipebot_msgs::SemanticClasses& classes);

  /// Runs the pipeline on one cloud. `cloud_to_map` maps cloud-frame points to the map frame;
  /// floor cells are written into world.free_epoch (current epoch) and background cells of the band into
  /// world.background, using `grid`'s geometry.
  /// The view must pass check(). Returns this frame's clusters.
  std::vector<Cluster> process(const CloudView& cloud, const Eigen::Isometry3f& cloud_to_map, const CostmapGrid& grid,
                               WorldModel& world, CloudStats* stats = nullptr);

  const CloudPipelineParams& params() const
  {
    return params_;
  }

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  CloudPipelineParams params_;
  std::array<std::uint8_t, 256> class_kind_{};  ///< 0 unknown, 1 background, 2 object class, 3 fragile object class
};

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_CLOUD_PIPELINE_H
