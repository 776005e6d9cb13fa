// The whole semantic costmap without ROS: grid geometry, world model, cloud pipeline, tracker
// and the layered costmap. costmap_node (and the benchmark) feed it clouds and scans already
// expressed in the map frame's terms and call update() at the update rate.
#ifndef SWIPEBOT_COSTMAP_LAYERS_SEMANTIC_COSTMAP_H
#define SWIPEBOT_COSTMAP_LAYERS_SEMANTIC_COSTMAP_H

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <swipebot_msgs/semantic_classes.h>

#include "swipebot_costmap_layers/cloud_pipeline.h"
#include "swipebot_costmap_layers/layered_costmap.h"
#include "swipebot_costmap_layers/object_tracker.h"

namespace swipebot_costmap_layers
{
struct CostmapParams
{
  double size_x_m{ 20.0 };       ///< grid width along map x, m
  double size_y_m{ 20.0 };       ///< grid height along map y, m
  double resolution{ 0.05 };     ///< m per cell
  double origin_x{ -5.0 };       ///< map-frame x of the grid's corner (cell 0,0), m
  double origin_y{ -10.0 };      ///< map-frame y of the grid's corner, m
  double robot_radius{ 0.25 };   ///< m; inscribed radius; the robot's own footprint is never an obstacle
  double raytrace_range{ 8.0 };  ///< m, LIDAR rays clear at most this far
  double obstacle_range{ 8.0 };  ///< m, LIDAR hits farther than this are not marked
  /// m, map z (costmap_2d's min/max_obstacle_height, for the LIDAR): a falling ray that hits lower met the floor (a
  /// tipped scanner), a rising one that hits higher passed over every obstacle; neither marks nor clears.
  double scan_min_obstacle_height{ 0.05 };
  double scan_max_obstacle_height{ 2.0 };
  std::size_t max_pending_scans{ 40 };  ///< scans buffered between updates (oldest dropped)
  CloudPipelineParams cloud;
  TrackerParams tracker;
  void validate() const;  ///< throws std::invalid_argument naming the parameter
};

/// One LIDAR scan as polar ranges with its sensor pose in the map frame.
struct ScanInput
{
  double sensor_x{ 0.0 };
  double sensor_y{ 0.0 };
  double sensor_z{ 0.0 };    ///< map-frame height of the scanner, m
  double sensor_yaw{ 0.0 };  ///< map-frame yaw of the scanner's x axis (its horizontal projection), rad
  /// Tilt of the scan plane: the map z of the unit rays at scan angle 0 (the x axis) and +90 degrees (0, 0 = level).
  /// A ray at scan angle a climbs r * (cos a * tilt_x + sin a * tilt_y) over range r.
  double tilt_x{ 0.0 };
  double tilt_y{ 0.0 };
  double angle_min{ 0.0 };
  double angle_increment{ 0.0 };
  double range_min{ 0.0 };
  double range_max{ 0.0 };
  std::vector<float> ranges;
};

class SemanticCostmap
{
public:
  SemanticCostmap(const CostmapParams& params, swipebot_msgs::SemanticClasses classes);

  /// Appends a layer (already constructed, e.g. by pluginlib) and initialises it.
  void addLayer(const std::shared_ptr<Layer>& layer, const std::string& name, const ParamReader& params);

  /// Cloud -> clusters -> tracker. Returns the clusters of this frame.
  std::vector<Cluster> addCloud(const CloudView& cloud, const Eigen::Isometry3f& cloud_to_map, double stamp_s,
                                CloudStats* stats = nullptr);
  /// Scan -> free evidence now, obstacles for the static layer at the next update.
  void addScan(const ScanInput& scan);
  /// base_link in the map frame: objects its disc (robot_radius) entered are pushed out of it, and
  /// the disc is proven free of objects.
  void setRobotPose(double x, double y);
  /// Runs all layers into the master grid.
  void update();
  /// Forgets objects, scans and all layer memory (/costmap/clear).
  void clear();
  bool setObjectState(std::uint32_t id, std::uint8_t state, std::string& message);

  const CostmapParams& params() const
  {
    return params_;
  }
  const swipebot_msgs::SemanticClasses& classes() const
  {
    return classes_;
  }
  LayeredCostmap& layered()
  {
    return layered_;
  }
  const CostmapGrid& master() const
  {
    return layered_.master();
  }
  const std::vector<TrackedObject>& objects() const
  {
    return layered_.world().objects;
  }

private:
  CostmapParams params_;
  swipebot_msgs::SemanticClasses classes_;
  LayeredCostmap layered_;
  CloudPipeline pipeline_;
  ObjectTracker tracker_;
  ScanObservation last_scan_;  ///< the latest scan, re-applied to the footprints after each cloud
};

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_SEMANTIC_COSTMAP_H
