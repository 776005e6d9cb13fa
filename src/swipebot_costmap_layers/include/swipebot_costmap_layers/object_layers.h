// The object layers: each rasterises the tracked objects (WorldModel::objects) it owns into its
// own grid at every update and merges it into the master grid. One class per plugin file in
// src/plugins/; declared together because they share ObjectLayer.
//   MovableLayer     movable objects: non-lethal cost growing with the push cost, cells tagged
//                    with object id and push cost. ~<name>/: enabled, cost_base, cost_per_second
//   UnmovableLayer   unmovable classes lethal; fragile ones (glass vase) plus the class's
//                    keep_out_m margin. ~<name>/: enabled
//   ActionCostLayer  per movable object cell the push cost in seconds (published on
//                    /costmap/action_cost); objects reported too heavy are lethal. ~<name>/: enabled
#ifndef SWIPEBOT_COSTMAP_LAYERS_OBJECT_LAYERS_H
#define SWIPEBOT_COSTMAP_LAYERS_OBJECT_LAYERS_H

#include <cstdint>
#include <string>
#include <vector>

#include "swipebot_costmap_layers/layer.h"
#include "swipebot_costmap_layers/world_model.h"

namespace swipebot_costmap_layers
{
class ObjectLayer : public Layer
{
public:
  void updateBounds(double robot_x, double robot_y, Bounds& bounds) override;
  void matchSize() override;
  void reset() override;
  const CostmapGrid* grid() const override
  {
    return &grid_;
  }

protected:
  /// Rasterises `obj` (grown by margin_m) into grid_: cost by max, object id and push cost.
  void paint(const TrackedObject& obj, double margin_m, std::uint8_t cost, bool tag);
  /// Merges the tagged cells of grid_ into the master: cost by max; object id and push cost
  /// copied too, except onto cells that end up inscribed/lethal when tag_lethal is false.
  void mergeTagged(CostmapGrid& master, const CellBounds& bounds, bool tag_lethal) const;

  CostmapGrid grid_;
  std::vector<std::size_t> painted_;  ///< cells written since the last update (reset at the next)
};

class MovableLayer : public ObjectLayer
{
public:
  void updateCosts(CostmapGrid& master, const CellBounds& bounds) override;
  std::string gridTopic() const override
  {
    return "movable";
  }
  /// Cost of a movable object's cells: round(cost_base + cost_per_second * push_s) in [1, 252].
  std::uint8_t objectCost(double push_cost_s) const;

protected:
  void onInitialize(const ParamReader& params) override;

private:
  double cost_base_{ 60.0 };
  double cost_per_second_{ 8.0 };
};

class UnmovableLayer : public ObjectLayer
{
public:
  void updateCosts(CostmapGrid& master, const CellBounds& bounds) override;
  std::string gridTopic() const override
  {
    return "unmovable";
  }

protected:
  void onInitialize(const ParamReader& params) override;
};

class ActionCostLayer : public ObjectLayer
{
public:
  void updateCosts(CostmapGrid& master, const CellBounds& bounds) override;
  std::string gridTopic() const override
  {
    return "action_cost";
  }
  GridScale gridScale() const override
  {
    return GridScale::kPushSeconds;
  }

protected:
  void onInitialize(const ParamReader& params) override;
};

}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_OBJECT_LAYERS_H
