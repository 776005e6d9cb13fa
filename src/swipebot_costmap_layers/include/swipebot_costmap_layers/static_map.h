// map_server-format static maps (YAML + PGM), ROS-free: the YAML keys image, resolution,
// origin [x, y, yaw], negate, occupied_thresh, free_thresh (mode trinary), as map_server reads them.
#ifndef SWIPEBOT_COSTMAP_LAYERS_STATIC_MAP_H
#define SWIPEBOT_COSTMAP_LAYERS_STATIC_MAP_H

#include <cstdint>
#include <string>
#include <vector>

namespace swipebot_costmap_layers
{
struct StaticMap
{
  int width{ 0 };
  int height{ 0 };
  double resolution{ 0.05 };
  double origin_x{ 0.0 };
  double origin_y{ 0.0 };
  /// Costs row-major from the bottom row (map y up): 0 free, 254 occupied, 255 unknown.
  std::vector<std::uint8_t> costs;

  /// Cost at a map-frame point; 255 outside the image.
  std::uint8_t costAt(double x, double y) const;
};

/// Loads a map_server YAML and its PGM (P5 or P2); throws std::runtime_error naming the file.
StaticMap loadStaticMap(const std::string& yaml_path);

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_STATIC_MAP_H
