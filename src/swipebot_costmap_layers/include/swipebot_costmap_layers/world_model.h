// What the layers read (ROS-free): tracked objects, pending LIDAR scans, free-space evidence and
// the robot's position, all in the map frame. Filled by SemanticCostmap, read by the layers.
#ifndef SWIPEBOT_COSTMAP_LAYERS_WORLD_MODEL_H
#define SWIPEBOT_COSTMAP_LAYERS_WORLD_MODEL_H

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "swipebot_costmap_layers/geometry.h"

namespace swipebot_msgs
{
class SemanticClasses;
}

namespace swipebot_costmap_layers
{
/// Object states: the values of swipebot_msgs/SemanticObject STATE_* (kept equal by a unit test).
enum ObjectState : std::uint8_t
{
  kStateMovable = 0,
  kStateTooHeavy = 1,
  kStateUnmovable = 2,
  kStateFragile = 3,
};

struct TrackedObject
{
  std::uint32_t id{ 0 };  ///< stable across frames, never 0
  std::uint8_t class_id{ 0 };
  std::string class_name;
  Polygon footprint;  ///< published convex hull, map frame, metres: the camera's plus LIDAR growth
  Polygon observed;   ///< the camera-based hull the tracker maintains (never grown by the LIDAR)
  Point2 centroid;
  double area_m2{ 0.0 };
  double push_cost_s{ 0.0 };  ///< class push-cost model applied to area_m2
  std::uint8_t state{ kStateMovable };
  bool too_heavy{ false };  ///< sticky feedback: stays lethal while tracked
  double last_seen_s{ 0.0 };
  int times_seen{ 0 };
};

/// One LIDAR scan in the map frame: the sensor origin and each ray's end point; `hit` is false for
/// rays without a return (end point = origin + raytrace range along the ray: clears only).
struct ScanObservation
{
  Point2 origin;
  std::vector<Point2> ends;
  std::vector<std::uint8_t> hit;
};

struct WorldModel
{
  const swipebot_msgs::SemanticClasses* classes{ nullptr };
  std::vector<TrackedObject> objects;
  /// Scans since the last costmap update (the static layer consumes them), oldest first.
  std::deque<ScanObservation> pending_scans;
  /// free_epoch[cell] == epoch: the cell was proven free (floor seen by the camera, or the robot's
  /// disc) since the last tracker update; lidar_free_epoch[cell] == epoch: crossed by a LIDAR ray.
  std::vector<std::uint32_t> free_epoch;
  std::vector<std::uint32_t> lidar_free_epoch;
  /// background[cell] == 1: the camera's last look into this cell's obstacle height band saw the background class
  /// standing there (a wall, an oil barrel: label 0, no object to push); 0 when it saw an object class there since,
  /// or never saw the band here. Kept across updates (BackgroundLayer publishes it).
  std::vector<std::uint8_t> background;
  std::uint32_t epoch{ 1 };
  Point2 robot;  ///< base_link position
  bool robot_valid{ false };
  double robot_radius{ 0.25 };

  /// Proven free this epoch; with lidar false, by the camera or the robot's disc only (a LIDAR ray
  /// passes through an open frame between its legs).
  bool provenFree(std::size_t index, bool lidar = true) const
  {
    return free_epoch[index] == epoch || (lidar && lidar_free_epoch[index] == epoch);
  }
  /// The evidence grids (free and background), sized to the map and cleared.
  void resetFreeEvidence(std::size_t cells)
  {
    free_epoch.assign(cells, 0);
    lidar_free_epoch.assign(cells, 0);
    background.assign(cells, 0);
  }
  /// True when (x, y) lies within robot_radius of the robot (its own footprint: never an obstacle).
  bool inRobotFootprint(double x, double y) const
  {
    const double dx = x - robot.x;
    const double dy = y - robot.y;
    return robot_valid && dx * dx + dy * dy <= robot_radius * robot_radius;
  }
};

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_WORLD_MODEL_H
