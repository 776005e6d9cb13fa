#include "swipebot_costmap_layers/inflation_layer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <pluginlib/class_list_macros.hpp>

#include "swipebot_costmap_layers/cost_values.h"
#include "swipebot_costmap_layers/layered_costmap.h"

namespace swipebot_costmap_layers
{
void InflationLayer::onInitialize(const ParamReader& params)
{
  inflation_radius_ = params.param("inflation_radius", inflation_radius_);
  cost_scaling_factor_ = params.param("cost_scaling_factor", cost_scaling_factor_);
  inflate_movable_ = params.param("inflate_movable", inflate_movable_);
  inflate_unknown_ = params.param("inflate_unknown", inflate_unknown_);
  movable_inflation_radius_ = params.param("movable_inflation_radius", inflation_radius_);
  movable_cost_scaling_factor_ = params.param("movable_cost_scaling_factor", cost_scaling_factor_);
  if (!(inflation_radius_ >= 0.0 && movable_inflation_radius_ >= 0.0))
  {
    throw std::invalid_argument(name_ + ": inflation radii must be >= 0");
  }
  if (!(cost_scaling_factor_ >= 0.0 && movable_cost_scaling_factor_ >= 0.0))
  {
    throw std::invalid_argument(name_ + ": cost scaling factors must be >= 0");
  }
  matchSize();
}

void InflationLayer::matchSize()
{
  inflated_.assign(layered_costmap_->master().numCells(), 0);
  computeKernel();
}

void InflationLayer::computeKernel()
{
  const CostmapGrid& m = layered_costmap_->master();
  const double res = m.resolution();
  const double inscribed = layered_costmap_->world().robot_radius;
  lethal_kernel_.clear();
  movable_kernel_.clear();
  const double reach = std::max(inflation_radius_, movable_inflation_radius_);
  const int n = static_cast<int>(std::ceil(reach / res));
  for (int dj = -n; dj <= n; ++dj)
  {
    for (int di = -n; di <= n; ++di)
    {
      const double d = std::hypot(di, dj) * res;
      if (d <= inflation_radius_)
      {
        lethal_kernel_.push_back(Offset{ di, dj, inflationCost(d, inscribed, cost_scaling_factor_), 0.0f });
      }
      if (d <= movable_inflation_radius_)
      {
        const double f = d <= inscribed ? 1.0 : std::exp(-movable_cost_scaling_factor_ * (d - inscribed));
        movable_kernel_.push_back(Offset{ di, dj, 0, static_cast<float>(f) });
      }
    }
  }
}

void InflationLayer::updateBounds(double /*robot_x*/, double /*robot_y*/, Bounds& bounds)
{
  if (inflated_.size() != layered_costmap_->master().numCells())
  {
    matchSize();
  }
  // An obstacle just outside the changed area inflates into it: grow by the inflation radius.
  const double r = std::max(inflation_radius_, movable_inflation_radius_);
  if (bounds.max_x >= bounds.min_x)
  {
    bounds.expand(bounds.min_x - r, bounds.min_y - r, bounds.max_x + r, bounds.max_y + r);
  }
}

void InflationLayer::updateCosts(CostmapGrid& master, const CellBounds& b)
{
  const int sx = master.sizeX();
  const int sy = master.sizeY();
  const std::vector<std::uint8_t>& cost = master.costs();
  const std::vector<std::uint32_t>& ids = master.objectIds();
  std::fill(inflated_.begin(), inflated_.end(), 0);

  auto stamp = [&](int i, int j, const std::vector<Offset>& kernel, std::uint8_t movable_cost)
  {
    for (const Offset& o : kernel)
    {
      const int ii = i + o.di;
      const int jj = j + o.dj;
      if (ii < 0 || jj < 0 || ii >= sx || jj >= sy)
      {
        continue;
      }
      const std::uint8_t v = movable_cost ? static_cast<std::uint8_t>(movable_cost * o.movable_factor) : o.lethal_cost;
      std::uint8_t& dst = inflated_[static_cast<std::size_t>(jj) * sx + ii];
      dst = std::max(dst, v);
    }
  };
  // Only boundary sources are stamped: any cell's nearest source lies on a region's boundary.
  for (int j = b.min_j; j < b.max_j; ++j)
  {
    for (int i = b.min_i; i < b.max_i; ++i)
    {
      const std::size_t k = master.index(i, j);
      const std::uint8_t c = cost[k];
      if (c == kLethalObstacle)
      {
        const bool boundary = i == 0 || j == 0 || i == sx - 1 || j == sy - 1 || cost[k - 1] != c || cost[k + 1] != c ||
                              cost[k - sx] != c || cost[k + sx] != c;
        if (boundary)
        {
          stamp(i, j, lethal_kernel_, 0);
        }
      }
      else if (inflate_movable_ && ids[k] != 0 && c > 0 && c <= kMaxNonLethal)
      {
        const std::uint32_t id = ids[k];
        const bool boundary = i == 0 || j == 0 || i == sx - 1 || j == sy - 1 || ids[k - 1] != id || ids[k + 1] != id ||
                              ids[k - sx] != id || ids[k + sx] != id;
        if (boundary)
        {
          stamp(i, j, movable_kernel_, c);
        }
      }
    }
  }
  std::vector<std::uint8_t>& out = master.costs();
  for (int j = b.min_j; j < b.max_j; ++j)
  {
    for (int i = b.min_i; i < b.max_i; ++i)
    {
      const std::size_t k = master.index(i, j);
      const std::uint8_t v = inflated_[k];
      if (v == 0)
      {
        continue;
      }
      // costmap_2d's rule: an unknown cell takes only an inscribed (or higher) cost unless inflate_unknown -- a
      // wall's inflation beyond it must not make the space behind the wall known (a way round "through" it).
      if (out[k] == kNoInformation ? (inflate_unknown_ || v >= kInscribedInflatedObstacle) : out[k] < v)
      {
        out[k] = v;
      }
    }
  }
}

}  // namespace swipebot_costmap_layers

PLUGINLIB_EXPORT_CLASS(swipebot_costmap_layers::InflationLayer, swipebot_costmap_layers::Layer)
