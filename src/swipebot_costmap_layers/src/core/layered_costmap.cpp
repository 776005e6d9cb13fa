#include "swipebot_costmap_layers/layered_costmap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swipebot_costmap_layers
{
bool MapParamReader::get(const std::string& key, double& value) const
{
  const auto it = values_.find(key);
  if (it == values_.end())
  {
    return false;
  }
  try
  {
    std::size_t used = 0;
    value = std::stod(it->second, &used);
    if (used != it->second.size())
    {
      throw std::invalid_argument(it->second);
    }
  }
  catch (const std::exception&)
  {
    throw std::invalid_argument("parameter '" + key + "': expected a number, got '" + it->second + "'");
  }
  return true;
}

bool MapParamReader::get(const std::string& key, int& value) const
{
  double d = 0.0;
  if (!get(key, d))
  {
    return false;
  }
  if (d != std::floor(d))
  {
    throw std::invalid_argument("parameter '" + key + "': expected an integer");
  }
  value = static_cast<int>(d);
  return true;
}

bool MapParamReader::get(const std::string& key, bool& value) const
{
  const auto it = values_.find(key);
  if (it == values_.end())
  {
    return false;
  }
  if (it->second == "true" || it->second == "1")
  {
    value = true;
  }
  else if (it->second == "false" || it->second == "0")
  {
    value = false;
  }
  else
  {
    throw std::invalid_argument("parameter '" + key + "': expected true/false, got '" + it->second + "'");
  }
  return true;
}

bool MapParamReader::get(const std::string& key, std::string& value) const
{
  const auto it = values_.find(key);
  if (it == values_.end())
  {
    return false;
  }
  value = it->second;
  return true;
}

void Bounds::expand(double x0, double y0, double x1, double y1)
{
  min_x = std::min(min_x, std::min(x0, x1));
  min_y = std::min(min_y, std::min(y0, y1));
  max_x = std::max(max_x, std::max(x0, x1));
  max_y = std::max(max_y, std::max(y0, y1));
}

void Layer::initialize(LayeredCostmap* parent, const std::string& name, const ParamReader& params)
{
  layered_costmap_ = parent;
  name_ = name;
  enabled_ = params.param("enabled", true);
  onInitialize(params);
}

void LayeredCostmap::resizeMap(int size_x, int size_y, double resolution, double origin_x, double origin_y)
{
  master_.resize(size_x, size_y, resolution, origin_x, origin_y);
  world_.resetFreeEvidence(master_.numCells());
  for (const auto& layer : layers_)
  {
    layer->matchSize();
  }
}

void LayeredCostmap::updateMap(double robot_x, double robot_y)
{
  Bounds bounds;
  for (const auto& layer : layers_)
  {
    if (layer->enabled())
    {
      layer->updateBounds(robot_x, robot_y, bounds);
    }
  }
  CellBounds cells;
  if (bounds.max_x >= bounds.min_x && bounds.max_y >= bounds.min_y)
  {
    master_.worldToMap(bounds.min_x, bounds.min_y, cells.min_i, cells.min_j);
    master_.worldToMap(bounds.max_x, bounds.max_y, cells.max_i, cells.max_j);
    cells.min_i = std::max(0, cells.min_i);
    cells.min_j = std::max(0, cells.min_j);
    cells.max_i = std::min(master_.sizeX(), cells.max_i + 1);
    cells.max_j = std::min(master_.sizeY(), cells.max_j + 1);
  }
  last_bounds_ = cells;
  if (cells.empty())
  {
    return;
  }
  master_.reset(cells);
  for (const auto& layer : layers_)
  {
    if (layer->enabled())
    {
      layer->updateCosts(master_, cells);
    }
  }
}

void LayeredCostmap::reset()
{
  master_.reset();
  world_.objects.clear();
  world_.pending_scans.clear();
  world_.resetFreeEvidence(master_.numCells());
  for (const auto& layer : layers_)
  {
    layer->reset();
  }
}

}  // namespace swipebot_costmap_layers
