// The 2D grid of the layered costmap (ROS-free): per cell a costmap_2d cost, the id of the
// tracked object occupying it (0 = none) and that object's push cost in seconds.
// Cell (i, j) covers [origin_x + i*res, origin_x + (i+1)*res) x [origin_y + j*res, ...) in the map
// frame; index = j * size_x + i (row-major, like nav_msgs/OccupancyGrid).
#ifndef SWIPEBOT_COSTMAP_LAYERS_COSTMAP_GRID_H
#define SWIPEBOT_COSTMAP_LAYERS_COSTMAP_GRID_H

#include <cstdint>
#include <vector>

#include "swipebot_costmap_layers/cost_values.h"

namespace swipebot_costmap_layers
{
/// Inclusive-exclusive cell rectangle [min_i, max_i) x [min_j, max_j).
struct CellBounds
{
  int min_i{ 0 };
  int min_j{ 0 };
  int max_i{ 0 };
  int max_j{ 0 };
  bool empty() const
  {
    return max_i <= min_i || max_j <= min_j;
  }
};

class CostmapGrid
{
public:
  CostmapGrid() = default;
  /// size in cells, resolution in metres per cell, origin = map-frame corner of cell (0, 0).
  CostmapGrid(int size_x, int size_y, double resolution, double origin_x, double origin_y,
              std::uint8_t default_cost = kFreeSpace);

  void resize(int size_x, int size_y, double resolution, double origin_x, double origin_y);
  /// Sets every cell to the default cost, no object, zero push cost.
  void reset();
  /// Resets the cells inside `b` only.
  void reset(const CellBounds& b);
  void setDefaultCost(std::uint8_t c)
  {
    default_cost_ = c;
  }
  std::uint8_t defaultCost() const
  {
    return default_cost_;
  }

  int sizeX() const
  {
    return size_x_;
  }
  int sizeY() const
  {
    return size_y_;
  }
  double resolution() const
  {
    return resolution_;
  }
  double originX() const
  {
    return origin_x_;
  }
  double originY() const
  {
    return origin_y_;
  }
  std::size_t numCells() const
  {
    return costs_.size();
  }
  CellBounds fullBounds() const
  {
    return CellBounds{ 0, 0, size_x_, size_y_ };
  }
  bool sameGeometry(const CostmapGrid& o) const;

  /// Map-frame metres -> cell; false when outside the grid (i, j still set, unclamped).
  bool worldToMap(double wx, double wy, int& i, int& j) const;
  /// Cell centre in map-frame metres.
  void mapToWorld(int i, int j, double& wx, double& wy) const;
  bool inside(int i, int j) const
  {
    return i >= 0 && j >= 0 && i < size_x_ && j < size_y_;
  }
  std::size_t index(int i, int j) const
  {
    return static_cast<std::size_t>(j) * size_x_ + i;
  }

  std::uint8_t cost(int i, int j) const
  {
    return costs_[index(i, j)];
  }
  void setCost(int i, int j, std::uint8_t c)
  {
    costs_[index(i, j)] = c;
  }
  std::uint32_t objectId(int i, int j) const
  {
    return object_ids_[index(i, j)];
  }
  float pushCost(int i, int j) const
  {
    return push_costs_[index(i, j)];
  }

  std::vector<std::uint8_t>& costs()
  {
    return costs_;
  }
  const std::vector<std::uint8_t>& costs() const
  {
    return costs_;
  }
  std::vector<std::uint32_t>& objectIds()
  {
    return object_ids_;
  }
  const std::vector<std::uint32_t>& objectIds() const
  {
    return object_ids_;
  }
  std::vector<float>& pushCosts()
  {
    return push_costs_;
  }
  const std::vector<float>& pushCosts() const
  {
    return push_costs_;
  }

private:
  int size_x_{ 0 };
  int size_y_{ 0 };
  double resolution_{ 0.05 };
  double origin_x_{ 0.0 };
  double origin_y_{ 0.0 };
  std::uint8_t default_cost_{ kFreeSpace };
  std::vector<std::uint8_t> costs_;
  std::vector<std::uint32_t> object_ids_;
  std::vector<float> push_costs_;
};

/// costmap_2d's merge helpers, over the cells of `b` (grids must share geometry).
/// Max: unknown layer cells are skipped; the master takes the layer cost where it is unknown or lower.
void updateWithMax(CostmapGrid& master, const CostmapGrid& layer, const CellBounds& b);
/// Overwrite: every layer cell replaces the master cell (cost, object, push cost).
void updateWithOverwrite(CostmapGrid& master, const CostmapGrid& layer, const CellBounds& b);
/// Addition: unknown layer cells skipped; sum saturates at 252 (never becomes lethal by adding).
void updateWithAddition(CostmapGrid& master, const CostmapGrid& layer, const CellBounds& b);

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_COSTMAP_GRID_H
