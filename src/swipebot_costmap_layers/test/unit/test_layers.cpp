// Layers on the core (ROS-free): unknown obstacles, explanation by objects, too heavy, fragile
// keep-out, inflation values, the robot's own footprint, ray-traced clearing, the static map.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "test_helpers.h"

using namespace swipebot_costmap_layers;
using test::box;

namespace
{
/// Writes fixed cells into the master grid (a stand-in for an obstacle source).
class FixedCellsLayer : public Layer
{
public:
  struct Cell
  {
    int i, j;
    std::uint8_t cost;
    std::uint32_t id;
  };
  std::vector<Cell> cells;
  void updateBounds(double, double, Bounds& b) override
  {
    const CostmapGrid& m = layered_costmap_->master();
    b.expand(m.originX(), m.originY(), m.originX() + m.sizeX() * m.resolution(),
             m.originY() + m.sizeY() * m.resolution());
  }
  void updateCosts(CostmapGrid& master, const CellBounds&) override
  {
    for (const Cell& c : cells)
    {
      master.setCost(c.i, c.j, c.cost);
      master.objectIds()[master.index(c.i, c.j)] = c.id;
    }
  }

protected:
  void onInitialize(const ParamReader&) override
  {
  }
};

synthetic::Box wall(double x0, double y0, double x1, double y1)
{
  return synthetic::Box{ { x0, y0, 0.0 }, { x1, y1, 1.0 }, 0 };
}
}  // namespace

TEST(StaticLayer, UnknownLidarHitsAreLethalAndInflated)
{
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { wall(3.01, -1.0, 3.1, 1.0) };
  s.scan(scene);
  s.costmap.update();
  EXPECT_EQ(s.cost(3.02, 0.0), kLethalObstacle);
  EXPECT_EQ(s.cost(2.82, 0.0), kInscribedInflatedObstacle);
  EXPECT_EQ(s.cost(1.0, 0.0), kFreeSpace);
  EXPECT_EQ(s.static_layer->grid()->cost(160, 200), kLethalObstacle);  // (3.02, 0.0) in /costmap/static
}

TEST(BackgroundLayer, AWallTheCameraSawIsBackgroundAnObjectIsNot)
{
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { wall(3.01, -1.0, 3.1, 1.0), box(1.6, -0.2, 2.0, 0.2, 0.3) };
  CloudStats stats;
  s.see(scene, &stats);
  s.scan(scene);
  s.costmap.update();
  EXPECT_GT(stats.background, 0u);
  const CostmapGrid& g = *s.background->grid();
  const auto at = [&](double x, double y)
  {
    int i, j;
    g.worldToMap(x, y, i, j);
    return g.cost(i, j);
  };
  EXPECT_EQ(at(3.02, 0.6), kLethalObstacle);  // the wall's face beside the box's shadow
  EXPECT_EQ(at(1.62, 0.0), kFreeSpace);       // the box's face: an object
  EXPECT_EQ(at(1.0, 0.0), kFreeSpace);        // floor
  // The master grid is the other layers': the wall is lethal through the LIDAR, the box is movable.
  EXPECT_EQ(s.cost(3.02, 0.6), kLethalObstacle);
  EXPECT_LT(s.cost(1.8, 0.0), kInscribedInflatedObstacle);

  // The same cells seen as an object since (a mislabel, or an object standing there now) are no wall any more.
  synthetic::Scene later;
  later.boxes = { box(3.01, 0.4, 3.3, 0.8, 0.3) };
  s.see(later);
  s.costmap.update();
  EXPECT_EQ(at(3.02, 0.6), kFreeSpace);
  EXPECT_EQ(at(3.02, -0.6), kLethalObstacle);  // the rest of the wall, not seen again, stays
}

TEST(StaticLayer, LidarHitsOnARecognisedObjectAreExplained)
{
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(2.3, -0.35, 2.8, 0.35, 0.45) };
  s.scan(scene);
  s.costmap.update();
  EXPECT_EQ(s.cost(2.32, 0.0), kLethalObstacle) << "seen by the LIDAR only: an unknown obstacle";
  s.see(scene);
  s.scan(scene);
  s.costmap.update();
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  EXPECT_LT(s.cost(2.32, 0.0), kInscribedInflatedObstacle) << "the camera recognised it: movable";
  EXPECT_GT(s.cost(2.32, 0.0), 0);
  EXPECT_EQ(s.id(2.32, 0.0), s.costmap.objects()[0].id);
  std::uint8_t highest = 0;
  for (double x = 2.0; x < 2.9; x += 0.05)
  {
    for (double y = -0.6; y < 0.6; y += 0.05)
    {
      highest = std::max(highest, s.cost(x, y));
    }
  }
  EXPECT_LE(highest, kMaxNonLethal) << "a movable object and its inflation are never 253/254";
}

TEST(ActionCostLayer, TooHeavyObjectBecomesLethalAndStaysSoUntilWithdrawn)
{
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(1.6, -0.2, 2.0, 0.2, 0.2) };
  s.see(scene);
  s.costmap.update();
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  const TrackedObject obj = s.costmap.objects()[0];
  int i, j;
  s.costmap.master().worldToMap(1.8, 0.0, i, j);
  EXPECT_NEAR(s.action->grid()->pushCost(i, j), obj.push_cost_s, 1e-5);
  EXPECT_NEAR(s.costmap.master().pushCost(i, j), obj.push_cost_s, 1e-5);
  EXPECT_LT(s.cost(1.8, 0.0), kInscribedInflatedObstacle);
  std::string msg;
  EXPECT_FALSE(s.costmap.setObjectState(obj.id + 100, kStateTooHeavy, msg));
  EXPECT_NE(msg.find("no tracked object"), std::string::npos);
  EXPECT_FALSE(s.costmap.setObjectState(obj.id, 9, msg));
  ASSERT_TRUE(s.costmap.setObjectState(obj.id, kStateTooHeavy, msg)) << msg;
  s.costmap.update();
  EXPECT_EQ(s.costmap.objects()[0].state, kStateTooHeavy);
  EXPECT_EQ(s.cost(1.8, 0.0), kLethalObstacle);
  EXPECT_EQ(s.action->grid()->cost(i, j), kLethalObstacle);
  EXPECT_EQ(s.movable->grid()->objectId(i, j), 0u) << "no longer a movable cell";
  EXPECT_EQ(s.cost(1.8, 0.3), kInscribedInflatedObstacle);
  scene.boxes = { box(1.62, -0.2, 2.02, 0.2, 0.2) };  // seen again, slightly moved: same object
  s.see(scene);
  s.costmap.update();
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  EXPECT_EQ(s.costmap.objects()[0].id, obj.id);
  EXPECT_EQ(s.cost(1.85, 0.0), kLethalObstacle);
  // The planner withdraws the verdict (no path is left with it lethal): movable again, its push cost back.
  ASSERT_TRUE(s.costmap.setObjectState(obj.id, kStateMovable, msg)) << msg;
  s.costmap.update();
  EXPECT_EQ(s.costmap.objects()[0].state, kStateMovable);
  EXPECT_LT(s.cost(1.85, 0.0), kInscribedInflatedObstacle);
  s.costmap.master().worldToMap(1.85, 0.0, i, j);
  EXPECT_EQ(s.movable->grid()->objectId(i, j), obj.id);
}

TEST(UnmovableLayer, FragileObjectGetsItsKeepOutMargin)
{
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(1.6, -0.1, 1.8, 0.1, 0.2, 4) };  // glass_vase: keep_out_m 0.3
  s.see(scene);
  s.costmap.update();
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  EXPECT_EQ(s.costmap.objects()[0].state, kStateFragile);
  EXPECT_EQ(s.cost(1.7, 0.0), kLethalObstacle);
  EXPECT_EQ(s.cost(1.7, 0.33), kLethalObstacle) << "0.23 m from the vase: inside the keep-out margin";
  int i, j;
  s.costmap.master().worldToMap(1.7, 0.33, i, j);
  EXPECT_EQ(s.unmovable->grid()->cost(i, j), kLethalObstacle);  // published on /costmap/unmovable
  EXPECT_LT(s.cost(1.7, 0.75), kInscribedInflatedObstacle);
}

TEST(InflationLayer, ValuesMatchTheFormula)
{
  CostmapParams p = test::firstSight();
  SemanticCostmap cm(p, test::classes());
  auto src = std::make_shared<FixedCellsLayer>();
  src->cells = { { 100, 200, kLethalObstacle, 0 } };
  cm.addLayer(src, "src", MapParamReader());
  cm.addLayer(std::make_shared<InflationLayer>(), "inflation",
              MapParamReader({ { "inflation_radius", "0.6" }, { "cost_scaling_factor", "10.0" } }));
  cm.update();
  const CostmapGrid& m = cm.master();
  for (int k = 0; k <= 14; ++k)
  {
    const double d = k * 0.05;
    const std::uint8_t expected = d <= 0.6 ? inflationCost(d, 0.25, 10.0) : 0;
    EXPECT_EQ(m.cost(100 + k, 200), expected) << "d = " << d;
    EXPECT_EQ(m.cost(100, 200 - k), expected) << "d = " << d;
  }
  EXPECT_EQ(m.cost(103, 204), inflationCost(0.25, 0.25, 10.0));  // 3-4-5: 0.25 m
}

TEST(InflationLayer, MovableObjectsInflateByTheirCostNeverLethal)
{
  CostmapParams p = test::firstSight();
  SemanticCostmap cm(p, test::classes());
  auto src = std::make_shared<FixedCellsLayer>();
  for (int di = -1; di <= 1; ++di)
  {
    for (int dj = -1; dj <= 1; ++dj)
    {
      src->cells.push_back({ 100 + di, 200 + dj, 120, 7 });
    }
  }
  cm.addLayer(src, "src", MapParamReader());
  cm.addLayer(std::make_shared<InflationLayer>(), "inflation", MapParamReader());
  cm.update();
  const CostmapGrid& m = cm.master();
  EXPECT_EQ(m.cost(100, 200), 120);
  EXPECT_EQ(m.cost(106, 200), 120);  // 0.25 m from the object's edge cell: the push is still needed
  EXPECT_EQ(m.cost(109, 200), movableInflationCost(0.40, 0.25, 10.0, 120));
  EXPECT_EQ(m.objectId(106, 200), 0u);
  for (std::uint8_t c : m.costs())
  {
    EXPECT_LE(c, kMaxNonLethal);
  }
}

TEST(StaticLayer, RobotFootprintIsNeverAnObstacle)
{
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { wall(-0.05, 0.2, 0.05, 0.24), wall(3.01, -1.0, 3.1, 1.0) };
  s.scan(scene);
  s.costmap.update();
  EXPECT_EQ(s.cost(3.02, 0.0), kLethalObstacle);
  EXPECT_NE(s.cost(0.0, 0.22), kLethalObstacle);
  EXPECT_EQ(s.cost(0.0, 0.0), kFreeSpace);
}

namespace
{
/// Lethal cells of the master grid outside the box [x0, x1] x [y0, y1].
int lethalOutside(const test::Stack& s, double x0, double y0, double x1, double y1)
{
  const CostmapGrid& m = s.costmap.master();
  int n = 0;
  for (int j = 0; j < m.sizeY(); ++j)
  {
    for (int i = 0; i < m.sizeX(); ++i)
    {
      const double x = m.originX() + (i + 0.5) * m.resolution(), y = m.originY() + (j + 0.5) * m.resolution();
      n += m.cost(i, j) == kLethalObstacle && !(x >= x0 && x <= x1 && y >= y0 && y <= y1) ? 1 : 0;
    }
  }
  return n;
}
}  // namespace

TEST(StaticLayer, FloorHitsOfATippedScannerAreNotObstacles)
{
  // The robot tipped 10 degrees forward (wedged onto an object, random:198): its laser, 0.22 m up, meets the floor
  // 1.3-4 m away beside a wall 0.8 m ahead. The wall is still marked; the floor is not.
  synthetic::Scene scene;
  scene.boxes = { wall(1.01, -1.0, 1.1, 1.0) };
  const double pitch = 10.0 * M_PI / 180.0;
  test::Stack tipped;
  tipped.costmap.setRobotPose(0.0, 0.0);
  tipped.costmap.addScan(synthetic::renderScan(scene, 0.22, 30.0, pitch));
  tipped.costmap.update();
  EXPECT_EQ(tipped.cost(1.02, 0.0), kLethalObstacle);
  EXPECT_EQ(lethalOutside(tipped, 0.95, -1.05, 1.15, 1.05), 0);
  // Control: the same ranges taken as level (a tf without the body's pitch) mark the floor as a fan of obstacles.
  ScanInput flat = synthetic::renderScan(scene, 0.22, 30.0, pitch);
  flat.tilt_x = 0.0;
  test::Stack level;
  level.costmap.setRobotPose(0.0, 0.0);
  level.costmap.addScan(flat);
  level.costmap.update();
  EXPECT_GT(lethalOutside(level, 0.95, -1.05, 1.15, 1.05), 50);
}

TEST(StaticLayer, ARisingRayAboveEveryObstacleIsDropped)
{
  // Tipped backwards 20 degrees, the laser's forward rays climb 0.36 m per metre: a wall 3 m tall, 5.8 m ahead, is
  // met 2.35 m up, above scan_max_obstacle_height, and not marked; the level rays straight to the side still mark.
  synthetic::Scene scene;
  scene.boxes = { synthetic::Box{ { 6.01, -3.0, 0.0 }, { 6.1, 3.0, 3.0 }, 0 }, wall(-1.0, 1.01, 7.0, 1.1) };
  const double pitch = -20.0 * M_PI / 180.0;
  test::Stack s;
  s.costmap.setRobotPose(0.0, 0.0);
  s.costmap.addScan(synthetic::renderScan(scene, 0.22, 30.0, pitch));
  s.costmap.update();
  EXPECT_NE(s.cost(6.02, 0.0), kLethalObstacle);
  EXPECT_EQ(s.cost(0.17, 1.02), kLethalObstacle);
  // Control: the same scan with its hits kept (no upper limit) marks the wall there.
  CostmapParams p = test::firstSight();
  p.scan_max_obstacle_height = 3.0;
  test::Stack kept(p);
  kept.costmap.setRobotPose(0.0, 0.0);
  kept.costmap.addScan(synthetic::renderScan(scene, 0.22, 30.0, pitch));
  kept.costmap.update();
  EXPECT_EQ(kept.cost(6.02, 0.0), kLethalObstacle);
}

TEST(StaticLayer, RayTracingClearsAnObstacleThatLeft)
{
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { wall(3.01, -1.0, 3.1, 1.0), wall(5.01, -1.0, 5.1, 1.0) };
  s.scan(scene);
  s.costmap.update();
  EXPECT_EQ(s.cost(3.02, 0.0), kLethalObstacle);
  scene.boxes = { wall(5.01, -1.0, 5.1, 1.0) };
  s.scan(scene);
  s.costmap.update();
  EXPECT_EQ(s.cost(3.02, 0.0), kFreeSpace);
  EXPECT_EQ(s.cost(5.02, 0.0), kLethalObstacle);
}

TEST(StaticLayer, TracksTheSpaceNoSensorHasLookedAt)
{
  // A corridor 2 m wide, closed 5 m ahead, a box 2 m ahead; the 270-degree LIDAR is blind behind the robot.
  synthetic::Scene scene;
  scene.boxes = { wall(-4.0, 1.0, 6.0, 1.1), wall(-4.0, -1.1, 6.0, -1.0), wall(5.01, -1.0, 5.1, 1.0),
                  wall(2.0, -0.2, 2.4, 0.2) };
  test::Stack tracking(test::firstSight(), MapParamReader({ { "track_unknown_space", "true" } }));
  tracking.scan(scene);
  tracking.costmap.update();
  EXPECT_EQ(tracking.cost(1.0, 0.0), kFreeSpace);        // crossed by rays
  EXPECT_EQ(tracking.cost(5.02, 0.8), kLethalObstacle);  // a return
  EXPECT_EQ(tracking.cost(-0.1, 0.1), kFreeSpace);       // under the robot
  EXPECT_EQ(tracking.cost(-2.5, 0.0), kNoInformation);   // behind it, out of the field of view
  EXPECT_EQ(tracking.cost(2.0, 2.5), kNoInformation);    // beyond the wall
  EXPECT_EQ(tracking.cost(2.0, 1.45), kNoInformation);   // beyond it within its inflation: not made known by it
  EXPECT_EQ(tracking.cost(2.0, 1.2), kInscribedInflatedObstacle);   // within the robot's radius of its face: inscribed
  EXPECT_EQ(tracking.cost(3.5, 0.0), kNoInformation);               // in the box's shadow
  EXPECT_LT(tracking.cost(3.5, 0.65), kInscribedInflatedObstacle);  // beside the shadow: known (inflated by the wall)
  EXPECT_EQ(tracking.static_layer->grid()->cost(40, 200), kNoInformation);  // (-3.0, 0.0) in /costmap/static
  // Turned round, the robot has looked behind it: what it saw stays known.
  scene.robot_yaw = M_PI;
  tracking.scan(scene);
  tracking.costmap.update();
  EXPECT_EQ(tracking.cost(-2.5, 0.0), kFreeSpace);
  EXPECT_LT(tracking.cost(3.5, 0.65), kInscribedInflatedObstacle);
  EXPECT_EQ(tracking.cost(3.5, 0.0), kNoInformation);
  tracking.costmap.clear();
  tracking.costmap.update();
  EXPECT_EQ(tracking.cost(-2.5, 0.0), kNoInformation);  // clear forgets what was seen
  // The floor the camera sees is looked at too.
  scene.robot_yaw = 0.0;
  scene.boxes.pop_back();
  tracking.see(scene);
  tracking.costmap.update();
  EXPECT_EQ(tracking.cost(2.0, 0.0), kFreeSpace);
  EXPECT_EQ(tracking.cost(-2.5, 0.0), kNoInformation);
  // Without the parameter (the default) space not looked at is free, as before.
  test::Stack plain;
  plain.scan(scene);
  plain.costmap.update();
  EXPECT_EQ(plain.cost(-2.5, 0.0), kFreeSpace);
  EXPECT_EQ(plain.cost(2.0, 2.5), kFreeSpace);
}

TEST(StaticLayer, LoadsAStaticMap)
{
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream pgm(dir + "/sb_static.pgm", std::ios::binary);
    pgm << "P2\n2 1\n255\n0 254\n";
    std::ofstream yaml(dir + "/sb_static.yaml");
    yaml << "image: sb_static.pgm\nresolution: 1.0\norigin: [4.0, 4.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  }
  CostmapParams p = test::firstSight();
  SemanticCostmap cm(p, test::classes());
  auto layer = std::make_shared<StaticLayer>();
  cm.addLayer(layer, "static_layer", MapParamReader({ { "static_map", dir + "/sb_static.yaml" } }));
  cm.update();
  int i, j;
  cm.master().worldToMap(4.5, 4.5, i, j);
  EXPECT_EQ(cm.master().cost(i, j), kLethalObstacle);
  cm.master().worldToMap(5.5, 4.5, i, j);
  EXPECT_EQ(cm.master().cost(i, j), kFreeSpace);
  EXPECT_THROW(
      cm.addLayer(std::make_shared<StaticLayer>(), "bad", MapParamReader({ { "static_map", dir + "/no.yaml" } })),
      std::runtime_error);
}

TEST(SemanticCostmap, ClearForgetsEverything)
{
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(1.6, -0.2, 2.0, 0.2, 0.2), wall(3.01, -1.0, 3.1, 1.0) };
  s.see(scene);
  s.scan(scene);
  s.costmap.update();
  EXPECT_FALSE(s.costmap.objects().empty());
  EXPECT_EQ(s.cost(3.02, 0.0), kLethalObstacle);
  s.costmap.clear();
  s.costmap.update();
  EXPECT_TRUE(s.costmap.objects().empty());
  EXPECT_EQ(s.cost(3.02, 0.0), kFreeSpace);
}

TEST(Tracker, LidarCompletesAPartlySeenObjectButNotItsNeighbours)
{
  // Paper scenario 1: a box 0.29 m in front of the camera, wider than its field of view there,
  // a second box beside the robot (not in view), 0.11 m from the first.
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(0.51, -0.35, 1.01, 0.35, 0.45), box(-0.4, 0.46, 0.4, 0.96, 0.45) };
  s.see(scene);
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  double camera_y = 0.0;
  for (const Point2& v : s.costmap.objects()[0].footprint)
  {
    camera_y = std::max(camera_y, std::abs(v.y));
  }
  EXPECT_LT(camera_y, 0.33) << "control: the camera alone sees part of the face";
  s.scan(scene);
  s.costmap.update();
  const TrackedObject& o = s.costmap.objects()[0];
  double min_y = 1e9, max_y = -1e9;
  for (const Point2& v : o.footprint)
  {
    min_y = std::min(min_y, v.y);
    max_y = std::max(max_y, v.y);
  }
  EXPECT_NEAR(min_y, -0.35, 0.03);
  EXPECT_NEAR(max_y, 0.35, 0.03) << "the neighbour's hits must not join";
  EXPECT_NEAR(o.push_cost_s, 2.0 + 12.0 * o.area_m2, 1e-9);
  int i, j;
  s.costmap.master().worldToMap(0.53, 0.33, i, j);
  EXPECT_EQ(s.static_layer->grid()->cost(i, j), kFreeSpace) << "the face's corner hits are explained";
  EXPECT_LT(s.cost(0.53, 0.0), kInscribedInflatedObstacle) << "the face is movable, not inscribed";
  EXPECT_EQ(s.cost(0.0, 0.48), kLethalObstacle) << "the unseen neighbour is an unknown obstacle";
}

TEST(Tracker, AThinPostBesideAnObjectIsItsLegNotAnObstacle)
{
  // A food trolley seen in part: the camera sees a tray (label 3), the LIDAR also one of its legs 0.25 m
  // beside it. Controls: a 0.12 m column (a vase's width) as near, and a post 0.7 m away, stay obstacles.
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(1.5, -0.2, 1.9, 0.2, 0.45, 3), wall(1.7, 0.45, 1.724, 0.474), wall(1.7, -0.57, 1.82, -0.45),
                  wall(1.7, 0.9, 1.724, 0.924) };
  s.observe(scene);
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  const auto staticCost = [](const test::Stack& stack, double x, double y)
  {
    int i, j;
    stack.costmap.master().worldToMap(x, y, i, j);
    return stack.static_layer->grid()->cost(i, j);
  };
  EXPECT_NEAR(s.footprintY().second, 0.45, 0.03) << "the leg joins the footprint";
  EXPECT_EQ(staticCost(s, 1.71, 0.455), kFreeSpace) << "the leg is the object's, not an unknown obstacle";
  EXPECT_EQ(staticCost(s, 1.71, -0.455), kLethalObstacle) << "a column as wide as a vase is no leg";
  EXPECT_EQ(staticCost(s, 1.71, 0.905), kLethalObstacle) << "a post beyond lidar_post_reach is no leg";

  CostmapParams p = test::firstSight();
  p.tracker.lidar_post_reach = 0.0;
  test::Stack control(p);
  control.observe(scene);
  EXPECT_EQ(staticCost(control, 1.71, 0.455), kLethalObstacle) << "control: with the rule off, a lethal post";

  // A box has no legs: the same post beside a box (random:64: an unseen trolley's leg beside a pushed box)
  // stays an obstacle, and the box's footprint does not reach out to it.
  scene.boxes[0] = box(1.5, -0.2, 1.9, 0.2, 0.45, 1);
  test::Stack boxed;
  boxed.observe(scene);
  ASSERT_EQ(boxed.costmap.objects().size(), 1u);
  EXPECT_LT(boxed.footprintY().second, 0.3) << "a post does not join a box";
  EXPECT_EQ(staticCost(boxed, 1.71, 0.455), kLethalObstacle) << "a post beside a box is an obstacle";
}

TEST(Tracker, AWallBehindAnOpenFrameDoesNotJoinItsFootprint)
{
  // A food trolley's tray (below the LIDAR's plane) against a wall: the wall's segment touches the
  // tray's camera hull, but an open frame has no surface in the scan plane (random:53: the wall doubled
  // a trolley's footprint). Control: the same wall behind a box of that size is its surface and joins.
  const auto extent = [](const test::Stack& s) { return s.footprintY().second - s.footprintY().first; };
  synthetic::Scene scene;
  scene.boxes = { box(1.5, -0.2, 1.9, 0.2, 0.19, 3), wall(1.91, -1.0, 2.0, 1.0) };
  test::Stack trolley;
  trolley.observe(scene);
  ASSERT_EQ(trolley.costmap.objects().size(), 1u);
  EXPECT_LT(extent(trolley), 0.45) << "the wall is not the trolley's";
  EXPECT_EQ(trolley.cost(1.92, 0.6), kLethalObstacle) << "the wall stays a wall";

  scene.boxes[0] = box(1.5, -0.2, 1.9, 0.2, 0.19, 1);
  test::Stack boxed;
  boxed.observe(scene);
  ASSERT_EQ(boxed.costmap.objects().size(), 1u);
  EXPECT_GT(extent(boxed), 0.6) << "control: a box's LIDAR surface grows its footprint (lidar_growth)";
}

TEST(StaticLayer, GrazingRaysDoNotEraseAWall)
{
  // A corridor wall seen at shallow angles: each ray passes through the wall's cells just before
  // its own end point; the wall must stay lethal cell after cell, scan after scan.
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { wall(-1.0, -1.2, 8.0, -1.09) };
  for (int k = 0; k < 3; ++k)
  {
    s.scan(scene);
  }
  s.costmap.update();
  for (double x = 0.5; x <= 3.0; x += 0.05)
  {
    EXPECT_EQ(s.cost(x + 0.025, -1.08), kLethalObstacle) << "x = " << x;
  }
}

namespace
{
/// The heavy_box scenario: a small box at the right wall, a larger box in the middle, an unknown
/// obstacle (label 0, the oil barrel) at the left wall, gaps of 0.08-0.1 m between all of them.
synthetic::Scene heavyBoxScene()
{
  synthetic::Scene scene;
  scene.boxes = { box(2.3, -1.15, 2.7, -0.55, 0.4), box(2.2, -0.45, 2.8, 0.55, 0.5), wall(2.2, 0.63, 2.8, 1.23),
                  wall(-1.0, -1.35, 6.6, -1.25), wall(-1.0, 1.25, 6.6, 1.35) };
  return scene;
}

struct Extent
{
  double min_y{ 1e9 }, max_y{ -1e9 };
};

Extent extentOf(const TrackedObject& o)
{
  Extent e;
  for (const Point2& v : o.footprint)
  {
    e.min_y = std::min(e.min_y, v.y);
    e.max_y = std::max(e.max_y, v.y);
  }
  return e;
}
}  // namespace

TEST(Tracker, AdjacentObjectsKeepTheirOwnFootprintsAndIds)
{
  // The robot drives up to the blockers and lines up behind the small box, looking at them from
  // several places; LIDAR hits of a neighbour, of the barrel or of the wall never join a
  // footprint, and both boxes keep their ids.
  test::Stack s;
  synthetic::Scene scene = heavyBoxScene();
  const double poses[][3] = { { 0.0, 0.0, 0.0 },   { 0.6, -0.3, -0.4 }, { 1.2, -0.6, -0.2 }, { 1.6, -0.85, 0.0 },
                              { 1.8, -0.85, 0.0 }, { 1.2, 0.0, 0.3 },   { 1.7, 0.2, 0.0 },   { 1.9, 0.1, 0.0 } };
  std::uint32_t small_id = 0, large_id = 0;
  for (const auto& p : poses)
  {
    scene.robot_x = p[0];
    scene.robot_y = p[1];
    scene.robot_yaw = p[2];
    for (int k = 0; k < 4; ++k)
    {
      s.see(scene);
      s.scan(scene);
    }
    s.costmap.update();
    const auto& objects = s.costmap.objects();
    ASSERT_EQ(objects.size(), 2u) << "robot at " << p[0] << ", " << p[1];
    for (const TrackedObject& o : objects)
    {
      const Extent e = extentOf(o);
      const bool small = o.centroid.y < -0.5;
      std::uint32_t& id = small ? small_id : large_id;
      if (id == 0)
      {
        id = o.id;
      }
      EXPECT_EQ(o.id, id) << (small ? "small" : "large") << " box changed id at " << p[0] << ", " << p[1];
      if (small)
      {
        EXPECT_GT(e.min_y, -1.19) << "the wall joined the small box at " << p[0] << ", " << p[1];
        EXPECT_LT(e.max_y, -0.51) << "the large box joined the small box at " << p[0] << ", " << p[1];
      }
      else
      {
        EXPECT_GT(e.min_y, -0.49) << "the small box joined the large box at " << p[0] << ", " << p[1];
        EXPECT_LT(e.max_y, 0.59) << "the barrel joined the large box at " << p[0] << ", " << p[1];
        EXPECT_LT(e.min_y, -0.41) << "the large box lost a corner (partly seen) at " << p[0] << ", " << p[1];
        EXPECT_GT(e.max_y, 0.51) << "the large box lost a corner (partly seen) at " << p[0] << ", " << p[1];
      }
    }
  }
}
