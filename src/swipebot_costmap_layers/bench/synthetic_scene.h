// A synthetic labelled RGB-D view and LIDAR scan of a box world (ROS-free), shared by the gtests
// and bench_costmap: a pinhole camera pitched down on a robot casts one ray per pixel against the
// floor (z = 0, background) and axis-aligned boxes (label per box; walls are label 0), producing
// the /segmentation/points layout (x y z FLOAT32, label UINT32 at 12, confidence FLOAT32 at 16,
// optical frame, dense).
#ifndef SWIPEBOT_COSTMAP_LAYERS_BENCH_SYNTHETIC_SCENE_H
#define SWIPEBOT_COSTMAP_LAYERS_BENCH_SYNTHETIC_SCENE_H

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "swipebot_costmap_layers/cloud_pipeline.h"
#include "swipebot_costmap_layers/semantic_costmap.h"

namespace swipebot_costmap_layers
{
namespace synthetic
{
struct Box
{
  Eigen::Vector3d min;
  Eigen::Vector3d max;
  std::uint32_t label;
};

struct Camera
{
  int width{ 640 };
  int height{ 480 };
  double fx{ 625.2 };  ///< the sim's D435: 42 degrees vertical field of view at 480 px
  double fy{ 625.2 };
  double height_m{ 0.5 };                  ///< camera above the floor (urdf camera_joint)
  double forward_m{ 0.22 };                ///< camera ahead of base_link
  double pitch_rad{ 0.5235987755982988 };  ///< 30 degrees down
  double max_range{ 10.0 };
};

struct Scene
{
  std::vector<Box> boxes;
  double robot_x{ 0.0 };
  double robot_y{ 0.0 };
  double robot_yaw{ 0.0 };
};

/// Camera optical frame -> map.
Eigen::Isometry3d cameraToMap(const Scene& scene, const Camera& cam);

/// Renders the labelled cloud: `data` gets point_step-20 points; returns the number of points.
std::size_t renderCloud(const Scene& scene, const Camera& cam, std::vector<std::uint8_t>& data);
CloudView viewOf(const std::vector<std::uint8_t>& data);

/// A 270-degree, 0.25-degree scan from a laser at base_link + (0.17, 0) m, height laser_z (urdf). pitch (rad,
/// positive nose down, as a body tipped forward) tilts the scan plane; its rays then also meet the floor (z = 0).
ScanInput renderScan(const Scene& scene, double laser_z = 0.22, double range_max = 30.0, double pitch = 0.0);
/// The same camera at another resolution (same field of view).
Camera scaled(const Camera& cam, int width, int height);

}  // namespace synthetic
}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_BENCH_SYNTHETIC_SCENE_H
