// Shared fixtures of the core gtests: a SemanticCostmap with the six layers and synthetic scenes.
#ifndef SWIPEBOT_COSTMAP_LAYERS_TEST_HELPERS_H
#define SWIPEBOT_COSTMAP_LAYERS_TEST_HELPERS_H

#include <algorithm>
#include <memory>
#include <utility>

#include "../../bench/synthetic_scene.h"
#include "swipebot_costmap_layers/background_layer.h"
#include "swipebot_costmap_layers/inflation_layer.h"
#include "swipebot_costmap_layers/object_layers.h"
#include "swipebot_costmap_layers/semantic_costmap.h"
#include "swipebot_costmap_layers/static_layer.h"

namespace swipebot_costmap_layers
{
namespace test
{
inline swipebot_msgs::SemanticClasses classes()
{
  return swipebot_msgs::SemanticClasses::loadFile(SEMANTIC_CLASSES_YAML);
}

/// The default parameters with every cluster an object at first sight (tracker confirm_frames 1): the tests of what
/// the layers and the tracker do with objects feed a view once. Confirmation has its own tests.
inline CostmapParams firstSight()
{
  CostmapParams p;
  p.tracker.confirm_frames = 1;
  return p;
}

/// The default layer stack on the default 20 m x 20 m grid (objects at first sight unless p says otherwise).
struct Stack
{
  explicit Stack(const CostmapParams& p = firstSight(), const MapParamReader& static_params = MapParamReader())
    : costmap(p, classes())
  {
    const MapParamReader none;
    costmap.addLayer(static_layer, "static_layer", static_params);
    costmap.addLayer(unmovable, "unmovable_layer", none);
    costmap.addLayer(movable, "movable_layer", none);
    costmap.addLayer(action, "action_cost_layer", none);
    costmap.addLayer(background, "background_layer", none);
    costmap.addLayer(inflation, "inflation_layer", none);
  }
  /// Renders the scene's camera view (320x240, like the system tests) and feeds it.
  std::vector<Cluster> see(const synthetic::Scene& scene, CloudStats* stats = nullptr)
  {
    const synthetic::Camera cam = synthetic::scaled(synthetic::Camera(), 320, 240);
    std::vector<std::uint8_t> data;
    synthetic::renderCloud(scene, cam, data);
    stamp += 0.1;
    costmap.setRobotPose(scene.robot_x, scene.robot_y);
    return costmap.addCloud(synthetic::viewOf(data), synthetic::cameraToMap(scene, cam).cast<float>(), stamp, stats);
  }
  void scan(const synthetic::Scene& scene)
  {
    costmap.setRobotPose(scene.robot_x, scene.robot_y);
    costmap.addScan(synthetic::renderScan(scene));
  }
  /// One camera view and one scan of the scene, then a layer update.
  void observe(const synthetic::Scene& scene)
  {
    see(scene);
    scan(scene);
    costmap.update();
  }
  /// The y extent (min, max) of the first tracked object's footprint.
  std::pair<double, double> footprintY() const
  {
    std::pair<double, double> out{ 1e9, -1e9 };
    for (const Point2& v : costmap.objects().at(0).footprint)
    {
      out.first = std::min(out.first, v.y);
      out.second = std::max(out.second, v.y);
    }
    return out;
  }
  std::uint8_t cost(double x, double y) const
  {
    int i, j;
    costmap.master().worldToMap(x, y, i, j);
    return costmap.master().cost(i, j);
  }
  std::uint32_t id(double x, double y) const
  {
    int i, j;
    costmap.master().worldToMap(x, y, i, j);
    return costmap.master().objectId(i, j);
  }

  SemanticCostmap costmap;
  std::shared_ptr<StaticLayer> static_layer = std::make_shared<StaticLayer>();
  std::shared_ptr<UnmovableLayer> unmovable = std::make_shared<UnmovableLayer>();
  std::shared_ptr<MovableLayer> movable = std::make_shared<MovableLayer>();
  std::shared_ptr<ActionCostLayer> action = std::make_shared<ActionCostLayer>();
  std::shared_ptr<BackgroundLayer> background = std::make_shared<BackgroundLayer>();
  std::shared_ptr<InflationLayer> inflation = std::make_shared<InflationLayer>();
  double stamp{ 0.0 };
};

/// A box of the given class standing on the floor.
inline synthetic::Box box(double x0, double y0, double x1, double y1, double h, std::uint32_t label = 1)
{
  return synthetic::Box{ { x0, y0, 0.0 }, { x1, y1, h }, label };
}

}  // namespace test
}  // namespace swipebot_costmap_layers

#endif  // SWIPEBOT_COSTMAP_LAYERS_TEST_HELPERS_H
