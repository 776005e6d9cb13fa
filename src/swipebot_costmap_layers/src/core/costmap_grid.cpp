#include "swipebot_costmap_layers/costmap_grid.h"

#include <algorithm>
#include <cmath>

namespace swipebot_costmap_layers
{
CostmapGrid::CostmapGrid(int size_x, int size_y, double resolution, double origin_x, double origin_y,
                         std::uint8_t default_cost)
  : default_cost_(default_cost)
{
  resize(size_x, size_y, resolution, origin_x, origin_y);
}

void CostmapGrid::resize(int size_x, int size_y, double resolution, double origin_x, double origin_y)
{
  size_x_ = std::max(0, size_x);
  size_y_ = std::max(0, size_y);
  resolution_ = resolution;
  origin_x_ = origin_x;
  origin_y_ = origin_y;
  const std::size_t n = static_cast<std::size_t>(size_x_) * size_y_;
  costs_.assign(n, default_cost_);
  object_ids_.assign(n, 0);
  push_costs_.assign(n, 0.0f);
}

void CostmapGrid::reset()
{
  std::fill(costs_.begin(), costs_.end(), default_cost_);
  std::fill(object_ids_.begin(), object_ids_.end(), 0);
  std::fill(push_costs_.begin(), push_costs_.end(), 0.0f);
}

void CostmapGrid::reset(const CellBounds& b)
{
  for (int j = std::max(0, b.min_j); j < std::min(size_y_, b.max_j); ++j)
  {
    const int i0 = std::max(0, b.min_i);
    const int i1 = std::min(size_x_, b.max_i);
    if (i1 <= i0)
    {
      return;
    }
    const std::size_t a = index(i0, j);
    const std::size_t e = index(i1 - 1, j) + 1;
    std::fill(costs_.begin() + a, costs_.begin() + e, default_cost_);
    std::fill(object_ids_.begin() + a, object_ids_.begin() + e, 0);
    std::fill(push_costs_.begin() + a, push_costs_.begin() + e, 0.0f);
  }
}

bool CostmapGrid::sameGeometry(const CostmapGrid& o) const
{
  return size_x_ == o.size_x_ && size_y_ == o.size_y_ && resolution_ == o.resolution_ && origin_x_ == o.origin_x_ &&
         origin_y_ == o.origin_y_;
}

bool CostmapGrid::worldToMap(double wx, double wy, int& i, int& j) const
{
  i = static_cast<int>(std::floor((wx - origin_x_) / resolution_));
  j = static_cast<int>(std::floor((wy - origin_y_) / resolution_));
  return inside(i, j);
}

void CostmapGrid::mapToWorld(int i, int j, double& wx, double& wy) const
{
  wx = origin_x_ + (i + 0.5) * resolution_;
  wy = origin_y_ + (j + 0.5) * resolution_;
}

namespace
{
template <typename CellOp>
void forCells(CostmapGrid& master, const CellBounds& b, CellOp op)
{
  const int i0 = std::max(0, b.min_i);
  const int i1 = std::min(master.sizeX(), b.max_i);
  const int j0 = std::max(0, b.min_j);
  const int j1 = std::min(master.sizeY(), b.max_j);
  for (int j = j0; j < j1; ++j)
  {
    for (int i = i0; i < i1; ++i)
    {
      op(master.index(i, j));
    }
  }
}

void copyCell(CostmapGrid& master, const CostmapGrid& layer, std::size_t k)
{
  master.costs()[k] = layer.costs()[k];
  master.objectIds()[k] = layer.objectIds()[k];
  master.pushCosts()[k] = layer.pushCosts()[k];
}
}  // namespace

void updateWithMax(CostmapGrid& master, const CostmapGrid& layer, const CellBounds& b)
{
  forCells(master, b,
           [&](std::size_t k)
           {
             const std::uint8_t c = layer.costs()[k];
             if (c == kNoInformation)
             {
               return;
             }
             const std::uint8_t m = master.costs()[k];
             if (m == kNoInformation || m < c)
             {
               copyCell(master, layer, k);
             }
           });
}

void updateWithOverwrite(CostmapGrid& master, const CostmapGrid& layer, const CellBounds& b)
{
  forCells(master, b, [&](std::size_t k) { copyCell(master, layer, k); });
}

void updateWithAddition(CostmapGrid& master, const CostmapGrid& layer, const CellBounds& b)
{
  forCells(master, b,
           [&](std::size_t k)
           {
             const std::uint8_t c = layer.costs()[k];
             if (c == kNoInformation)
             {
               return;
             }
             std::uint8_t& m = master.costs()[k];
             if (m == kNoInformation)
             {
               copyCell(master, layer, k);
               return;
             }
             m = static_cast<std::uint8_t>(std::min<int>(kMaxNonLethal, int(m) + int(c)));
             if (layer.objectIds()[k] != 0)
             {
               master.objectIds()[k] = layer.objectIds()[k];
               master.pushCosts()[k] = layer.pushCosts()[k];
             }
           });
}

}  // namespace swipebot_costmap_layers
