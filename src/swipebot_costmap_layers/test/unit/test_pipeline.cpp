// Cloud pipeline and tracker on synthetic labelled clouds (ROS-free).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "test_helpers.h"

using namespace swipebot_costmap_layers;
using test::box;

namespace
{
/// Appends `n` points of `label` at map point p (as optical-frame points of the given camera pose).
void appendPoints(std::vector<std::uint8_t>& data, const Eigen::Isometry3d& cam_to_map, const Eigen::Vector3d& p,
                  std::uint32_t label, int n)
{
  const Eigen::Vector3f q = (cam_to_map.inverse() * p).cast<float>();
  const float conf = 1.0f;
  for (int k = 0; k < n; ++k)
  {
    std::uint8_t rec[20];
    std::memcpy(rec, &q.x(), 4);
    std::memcpy(rec + 4, &q.y(), 4);
    std::memcpy(rec + 8, &q.z(), 4);
    std::memcpy(rec + 12, &label, 4);
    std::memcpy(rec + 16, &conf, 4);
    data.insert(data.end(), rec, rec + 20);
  }
}

double maxX(const Polygon& p)
{
  double m = -1e9;
  for (const Point2& v : p)
  {
    m = std::max(m, v.x);
  }
  return m;
}

double maxY(const Polygon& p)
{
  double m = -1e9;
  for (const Point2& v : p)
  {
    m = std::max(m, v.y);
  }
  return m;
}
}  // namespace

TEST(CloudPipeline, BoxProjectsToItsCellsWithItsId)
{
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(1.6, -0.2, 2.0, 0.2, 0.2) };
  CloudStats stats;
  s.see(scene, &stats);
  s.costmap.update();
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  const TrackedObject& o = s.costmap.objects()[0];
  EXPECT_EQ(o.class_name, "box");
  EXPECT_NE(o.id, 0u);
  EXPECT_NEAR(o.centroid.x, 1.8, 0.04);
  EXPECT_NEAR(o.centroid.y, 0.0, 0.04);
  EXPECT_NEAR(o.area_m2, 0.16, 0.03);
  EXPECT_NEAR(o.push_cost_s, 2.0 + 12.0 * o.area_m2, 1e-9);  // the class's push-cost model
  for (double x : { 1.63, 1.8, 1.97 })
  {
    for (double y : { -0.17, 0.0, 0.17 })
    {
      EXPECT_EQ(s.id(x, y), o.id) << x << ", " << y;
      EXPECT_GT(s.cost(x, y), 0) << x << ", " << y;
      EXPECT_LT(s.cost(x, y), kInscribedInflatedObstacle) << "movable cells are never lethal";
    }
  }
  EXPECT_EQ(s.id(1.8, 0.5), 0u);
  EXPECT_EQ(s.id(1.5, 0.0), 0u);
  EXPECT_EQ(s.id(2.1, 0.0), 0u);
  EXPECT_GT(stats.floor, 0u);
  EXPECT_EQ(stats.unknown_label, 0u);
}

TEST(CloudPipeline, SorRemovesOutliersAndKeepsTheBox)
{
  synthetic::Scene scene;
  scene.boxes = { box(1.6, -0.2, 2.0, 0.2, 0.2) };
  const synthetic::Camera cam = synthetic::scaled(synthetic::Camera(), 320, 240);
  std::vector<std::uint8_t> data;
  synthetic::renderCloud(scene, cam, data);
  const Eigen::Isometry3d to_map = synthetic::cameraToMap(scene, cam);
  // Isolated outliers (depth noise) 8 to 20 cm off the box's faces: within a 0.12 m clustering
  // distance of the box, so without SOR they join it and grow its footprint.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> off(0.08, 0.2), along(-0.2, 0.2), uz(0.05, 0.3);
  for (int k = 0; k < 24; ++k)
  {
    const double o = off(rng);
    const double a = along(rng);
    const double z = uz(rng);
    const Eigen::Vector3d p = k % 3 == 0   ? Eigen::Vector3d(2.0 + o, a, z)
                              : k % 3 == 1 ? Eigen::Vector3d(1.8 + a, 0.2 + o, z)
                                           : Eigen::Vector3d(1.8 + a, -0.2 - o, z);
    appendPoints(data, to_map, p, 1, 1);
  }
  auto run = [&](int mean_k)
  {
    CostmapParams p;
    p.cloud.sor_mean_k = mean_k;
    p.cloud.cluster_tolerance = 0.12;
    CloudPipeline pipeline;
    const auto cls = test::classes();
    pipeline.configure(p.cloud, cls);
    LayeredCostmap lc;
    lc.resizeMap(400, 400, 0.05, -5.0, -10.0);
    CloudStats stats;
    auto clusters = pipeline.process(synthetic::viewOf(data), to_map.cast<float>(), lc.master(), lc.world(), &stats);
    return std::make_pair(clusters, stats);
  };
  const auto with_sor = run(8);
  ASSERT_EQ(with_sor.first.size(), 1u);
  EXPECT_LT(with_sor.second.voxels_after_sor, with_sor.second.voxels);
  EXPECT_NEAR(maxX(with_sor.first[0].hull), 2.0, 0.03) << "outliers must not grow the footprint";
  EXPECT_NEAR(maxY(with_sor.first[0].hull), 0.2, 0.03);
  EXPECT_NEAR(with_sor.first[0].area_m2, 0.16, 0.03);
  const auto without = run(0);
  ASSERT_GE(without.first.size(), 1u);
  EXPECT_GT(std::max(maxX(without.first[0].hull) - 2.0, maxY(without.first[0].hull) - 0.2), 0.07)
      << "control: without SOR the outliers join the box";
}

TEST(CloudPipeline, TwoBoxesHalfAMetreApartAreTwoObjects)
{
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(1.6, -0.65, 2.0, -0.25, 0.2), box(1.6, 0.25, 2.0, 0.65, 0.2) };
  const auto clusters = s.see(scene);
  EXPECT_EQ(clusters.size(), 2u);
  EXPECT_EQ(s.costmap.objects().size(), 2u);
  test::Stack one;
  synthetic::Scene single;
  single.boxes = { box(1.5, -0.3, 2.1, 0.3, 0.2) };
  EXPECT_EQ(one.see(single).size(), 1u);
  EXPECT_EQ(one.costmap.objects().size(), 1u);
}

TEST(CloudPipeline, BadInputIsCountedNotFatal)
{
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(1.6, -0.2, 2.0, 0.2, 0.2) };
  const synthetic::Camera cam = synthetic::scaled(synthetic::Camera(), 160, 120);
  std::vector<std::uint8_t> data;
  synthetic::renderCloud(scene, cam, data);
  const Eigen::Isometry3d to_map = synthetic::cameraToMap(scene, cam);
  appendPoints(data, to_map, Eigen::Vector3d(1.8, 0.0, 0.1), 77, 10);  // unknown label
  const float nan = std::nanf("");
  std::uint8_t rec[20] = {};
  std::memcpy(rec, &nan, 4);
  data.insert(data.end(), rec, rec + 20);
  CloudStats stats;
  s.costmap.addCloud(synthetic::viewOf(data), to_map.cast<float>(), 1.0, &stats);
  EXPECT_EQ(stats.unknown_label, 10u);
  EXPECT_EQ(stats.invalid, 1u);
  EXPECT_EQ(s.costmap.objects().size(), 1u);
  CloudView no_label = synthetic::viewOf(data);
  no_label.label_offset = -1;
  EXPECT_NE(no_label.check().find("label"), std::string::npos);
  EXPECT_THROW(s.costmap.addCloud(no_label, to_map.cast<float>(), 2.0), std::invalid_argument);
  EXPECT_EQ(s.costmap.objects().size(), 1u);
}

TEST(CloudPipeline, ObjectLabelsOfACloseUpAreIgnored)
{
  // The robot touches the box (lining up, pushing): the camera, 0.5 m up, looks down onto its top
  // from a few centimetres, where a network's labels are least reliable; a patch it calls "glass
  // vase" there is not a fragile object. With min_fragile_range 0 the same view makes one; the box stays.
  const std::uint32_t vase = 4;
  synthetic::Scene scene;
  scene.boxes = { box(1.6, -0.3, 2.0, 0.3, 0.45), box(1.64, -0.1, 1.8, 0.1, 0.47, vase) };
  scene.robot_x = 1.34;
  auto fragile = [](const SemanticCostmap& c)
  {
    return std::count_if(c.objects().begin(), c.objects().end(),
                         [](const TrackedObject& o) { return o.state == kStateFragile; });
  };
  CostmapParams off = test::firstSight();
  off.cloud.min_fragile_range = 0.0;
  test::Stack control(off);
  CloudStats all;
  control.see(scene, &all);
  EXPECT_EQ(all.too_close, 0u);
  ASSERT_EQ(fragile(control.costmap), 1) << "the view does show a vase patch";
  test::Stack s;
  CloudStats stats;
  s.see(scene, &stats);
  EXPECT_GT(stats.too_close, 0u);
  EXPECT_EQ(fragile(s.costmap), 0);
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  EXPECT_EQ(s.costmap.objects()[0].class_name, "box");
}

TEST(Tracker, MovedTenCentimetresKeepsIdAndOldCellsClear)
{
  // Old extent is dropped where seen free 1.5 cells (7.5 cm) inside it: a push of 10 cm clears.
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(1.6, -0.2, 2.0, 0.2, 0.2) };
  s.see(scene);
  s.costmap.update();
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  const std::uint32_t id = s.costmap.objects()[0].id;
  EXPECT_EQ(s.id(1.61, 0.0), id);
  scene.boxes = { box(1.7, -0.2, 2.1, 0.2, 0.2) };  // pushed 10 cm
  s.see(scene);
  s.costmap.update();
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  EXPECT_EQ(s.costmap.objects()[0].id, id);
  EXPECT_NEAR(s.costmap.objects()[0].centroid.x, 1.9, 0.04);
  EXPECT_EQ(s.id(1.61, 0.0), 0u) << "the old cells clear";
  EXPECT_EQ(s.id(1.66, 0.0), 0u) << "the old cells clear";
  EXPECT_EQ(s.id(2.08, 0.0), id);
}

TEST(Tracker, UnseenObjectsStayUntilTheirCellsAreSeenFree)
{
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(1.6, -0.2, 2.0, 0.2, 0.2) };
  s.see(scene);
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  const std::uint32_t id = s.costmap.objects()[0].id;
  synthetic::Scene away = scene;
  away.robot_yaw = M_PI;  // the camera looks the other way: out of view is not gone
  s.see(away);
  s.see(away);
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  EXPECT_EQ(s.costmap.objects()[0].id, id);
  synthetic::Scene gone;  // the box was taken away; the camera sees floor where it stood
  s.see(gone);
  EXPECT_TRUE(s.costmap.objects().empty());
}

TEST(Tracker, LidarRaysThroughAnOpenFrameDoNotEraseIt)
{
  // A food trolley (lidar_transparent) and, as the control, a box: each seen, then out of the camera's view
  // while LIDAR rays cross its cells (the scene without it: rays pass between a trolley's legs).
  for (const std::uint32_t label : { 3u, 1u })
  {
    test::Stack s;
    synthetic::Scene scene;
    scene.boxes = { box(1.6, -0.2, 2.0, 0.2, 0.2, label) };
    s.see(scene);
    ASSERT_EQ(s.costmap.objects().size(), 1u);
    synthetic::Scene away;  // nothing at the LIDAR's height; the camera looks the other way
    away.robot_yaw = M_PI / 2;
    for (int k = 0; k < 3; ++k)
    {
      s.scan(away);
      s.see(away);
    }
    if (label == 3u)
    {
      EXPECT_EQ(s.costmap.objects().size(), 1u) << "a trolley is not proven gone by the LIDAR";
    }
    else
    {
      EXPECT_TRUE(s.costmap.objects().empty()) << "control: a box whose cells the LIDAR crosses is gone";
    }
  }
}

TEST(Tracker, PartialViewKeepsTheObjectExtent)
{
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(1.6, -0.2, 2.0, 0.2, 0.2) };
  s.see(scene);
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  const double area = s.costmap.objects()[0].area_m2;
  // The robot drives up close: the camera sees only the box's near part.
  synthetic::Scene close = scene;
  close.robot_x = 1.35;
  s.see(close);
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  EXPECT_GT(s.costmap.objects()[0].area_m2, 0.8 * area);
}

TEST(Tracker, RememberedExtentNeverGrowsAnObjectBeyondItsClassSize)
{
  // The new view of a box (0.4 m square) and the remembered vertices not proven free: its far side
  // 0.3 m behind the view (kept) and a stale corner 3 m away, inside a wall (dropped with the
  // class's max_size_m 1.25; kept without a limit, the control).
  const std::vector<Point2> view = { { 1.6, -0.2 }, { 2.0, -0.2 }, { 2.0, 0.2 }, { 1.6, 0.2 } };
  const std::vector<Point2> remembered = { { 4.6, 1.3 }, { 2.3, -0.2 }, { 2.3, 0.2 } };
  std::vector<Point2> limited = view;
  keepRemembered(limited, remembered, 1.25);
  EXPECT_NEAR(maxX(convexHull(limited)), 2.3, 1e-9) << "the far side is kept";
  EXPECT_LT(maxY(convexHull(limited)), 0.21) << "the stale corner is dropped";
  std::vector<Point2> unlimited = view;
  keepRemembered(unlimited, remembered, 0.0);
  EXPECT_NEAR(maxX(convexHull(unlimited)), 4.6, 1e-9) << "control: no limit keeps every vertex";
  // Within max_size of every point: (2.6, 0) is kept, (2.9, 0) is 1.32 m from the view's near corners.
  std::vector<Point2> chain = view;
  keepRemembered(chain, { { 2.6, 0.0 }, { 2.9, 0.0 } }, 1.25);
  EXPECT_NEAR(maxX(convexHull(chain)), 2.6, 1e-9);
}

TEST(CloudPipeline, TallObjectSeenFromTheFrontGetsTheMinimumDepth)
{
  // 0.45 m tall (the sim's boxes) 2 m ahead: the camera, 0.5 m up and pitched 30 degrees down,
  // sees the lower front face only; the footprint is extended away from the camera to 0.3 m.
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(2.3, -0.35, 2.8, 0.35, 0.45) };
  const auto clusters = s.see(scene);
  ASSERT_EQ(clusters.size(), 1u);
  double min_x = 1e9;
  for (const Point2& v : clusters[0].hull)
  {
    min_x = std::min(min_x, v.x);
  }
  EXPECT_NEAR(min_x, 2.3, 0.03);
  EXPECT_NEAR(maxX(clusters[0].hull), 2.6, 0.05);
}

TEST(Tracker, TheRobotsOwnDiscProvesCellsFree)
{
  // While pushing, the object is too close for the camera and the LIDAR; where the robot now
  // stands the object is not any more.
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(1.6, -0.2, 2.0, 0.2, 0.2) };
  s.see(scene);
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  synthetic::Scene over;  // the robot stands where the box was, looking back
  over.robot_x = 1.8;
  over.robot_yaw = M_PI;
  s.see(over);
  EXPECT_TRUE(s.costmap.objects().empty());
}

TEST(Tracker, APushedObjectMovesAheadOfTheRobotWithItsId)
{
  // Seen once from afar, then pushed 0.5 m in 4 cm steps while too close for the camera: only the
  // LIDAR (its near face) and the robot's own motion tell where it is.
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(1.6, -0.2, 2.0, 0.2, 0.45) };
  s.see(scene);
  s.costmap.update();
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  const std::uint32_t id = s.costmap.objects()[0].id;
  const double area = s.costmap.objects()[0].area_m2;
  for (int k = 0; k <= 12; ++k)
  {
    const double shift = 0.04 * k;
    scene.boxes = { box(1.6 + shift, -0.2, 2.0 + shift, 0.2, 0.45) };
    scene.robot_x = 1.6 + shift - 0.25;  // the robot's front touches the near face
    s.scan(scene);
    s.costmap.update();
    ASSERT_EQ(s.costmap.objects().size(), 1u) << "after " << shift << " m";
    const TrackedObject& o = s.costmap.objects()[0];
    EXPECT_EQ(o.id, id);
    double min_x = 1e9;
    for (const Point2& v : o.footprint)
    {
      min_x = std::min(min_x, v.x);
    }
    EXPECT_NEAR(min_x, 1.6 + shift, 0.03) << "the near face follows the robot";
    EXPECT_GT(o.area_m2, 0.8 * area);
    EXPECT_LT(s.cost(1.62 + shift, 0.0), kInscribedInflatedObstacle) << "the face is the movable object, not lethal";
  }
}

TEST(Tracker, AMislabelledPatchOfABoxIsPartOfTheBox)
{
  // A network calls a patch of a box's face "glass vase": one object (a box), not a fragile object
  // inside a movable one. A real vase beside the box stays a vase.
  const auto classes = test::classes();
  const std::uint32_t vase = 4;
  ASSERT_EQ(classes.find(vase)->name, "glass_vase");
  test::Stack s;
  synthetic::Scene scene;
  scene.boxes = { box(1.6, -0.35, 2.0, 0.35, 0.45), box(1.595, -0.06, 1.6, 0.06, 0.3, vase) };
  s.see(scene);
  s.costmap.update();
  ASSERT_EQ(s.costmap.objects().size(), 1u);
  EXPECT_EQ(s.costmap.objects()[0].class_name, "box");
  EXPECT_EQ(s.costmap.objects()[0].state, kStateMovable);
  test::Stack control;
  synthetic::Scene apart;
  apart.boxes = { box(1.6, -0.35, 2.0, 0.35, 0.45), box(1.6, 0.5, 1.8, 0.7, 0.4, vase) };
  control.see(apart);
  ASSERT_EQ(control.costmap.objects().size(), 2u) << "a vase 0.15 m beside the box is its own object";
}

namespace
{
/// A cluster of class_id whose hull is the convex hull of points (one 4 cm voxel per 16 cm^2).
Cluster hullCluster(std::vector<Point2> points, std::uint8_t class_id = 1)
{
  Cluster c;
  c.class_id = class_id;
  c.hull = convexHull(std::move(points));
  c.centroid = polygonCentroid(c.hull);
  c.area_m2 = polygonArea(c.hull);
  c.num_voxels = static_cast<std::size_t>(c.area_m2 / (0.04 * 0.04));
  return c;
}

Cluster rectCluster(double x0, double y0, double x1, double y1, std::uint8_t class_id = 1)
{
  return hullCluster({ { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } }, class_id);
}

/// The tracker alone on a 10 m x 10 m grid, fed hand-made clusters.
/// first_sight: confirm_frames 1 (each cluster no object takes is an object at once), for the tests of what
/// happens to objects once tracked.
TrackerParams firstSight()
{
  TrackerParams p;
  p.confirm_frames = 1;
  return p;
}

struct TrackerOnly
{
  explicit TrackerOnly(const TrackerParams& params = firstSight())
  {
    tracker.configure(params, classes);
    lc.resizeMap(200, 200, 0.05, -5.0, -5.0);
  }
  void update(const std::vector<Cluster>& clusters, double dt = 0.1)
  {
    stamp += dt;
    tracker.update(clusters, stamp, lc.master(), lc.world());
  }
  std::vector<TrackedObject>& objects()
  {
    return lc.world().objects;
  }
  /// Marks proven free (this epoch) every cell whose centre (x, y) satisfies free(x, y).
  template <typename Free>
  void proveFree(Free free)
  {
    const CostmapGrid& g = lc.master();
    WorldModel& w = lc.world();
    for (int j = 0; j < g.sizeY(); ++j)
    {
      for (int i = 0; i < g.sizeX(); ++i)
      {
        double x, y;
        g.mapToWorld(i, j, x, y);
        if (free(x, y))
        {
          w.free_epoch[g.index(i, j)] = w.epoch;
        }
      }
    }
  }

  const swipebot_msgs::SemanticClasses classes = test::classes();
  ObjectTracker tracker;
  LayeredCostmap lc;
  double stamp = 0.0;
};
}  // namespace

TEST(Tracker, AnUnseenVaseWithAStretchedHullShrinksToWhatIsNotProvenFree)
{
  // random:162 (session 43): seen from the start, 2.6 m away, a glass vase 0.16 m across (centre (2.61, 0.64)) had
  // this camera hull, 0.30 x 0.37 m, stretched along the camera's rays by depth noise (the costmap's objects topic at
  // 51.2 s). Out of view later, the floor round the vase and the rays past it were proven free, the vase's own cells
  // not: weighed whole, the hull was more than half free and the vase was forgotten for 26 s while it stood there.
  const Point2 vase{ 2.61, 0.64 };
  const double radius = 0.08;
  const Cluster seen = hullCluster({ { 2.53, 0.60 },
                                     { 2.54, 0.58 },
                                     { 2.56, 0.56 },
                                     { 2.69, 0.45 },
                                     { 2.72, 0.46 },
                                     { 2.76, 0.51 },
                                     { 2.83, 0.64 },
                                     { 2.83, 0.72 },
                                     { 2.80, 0.80 },
                                     { 2.74, 0.82 },
                                     { 2.54, 0.71 },
                                     { 2.53, 0.68 } },
                                   4);          // glass_vase
  auto floorRoundTheVase = [&](TrackerOnly& t)  // every cell whose centre lies off the vase proven free
  { t.proveFree([&](double x, double y) { return std::hypot(x - vase.x, y - vase.y) > radius + 0.02; }); };
  for (const double trim_min_area : { 0.0, 0.01 })
  {
    TrackerParams params = firstSight();
    params.trim_min_area = trim_min_area;
    TrackerOnly t(params);
    t.update({ seen });
    ASSERT_EQ(t.objects().size(), 1u);
    const double seen_area = t.objects()[0].area_m2;
    floorRoundTheVase(t);
    t.update({});  // out of the camera's view
    if (trim_min_area == 0.0)
    {
      EXPECT_TRUE(t.objects().empty()) << "control: weighed whole, the stretched hull is more than half proven free";
      continue;
    }
    ASSERT_EQ(t.objects().size(), 1u) << "the vase is still there";
    const TrackedObject& o = t.objects()[0];
    EXPECT_EQ(o.class_id, 4u);
    EXPECT_EQ(o.state, kStateFragile);
    EXPECT_LT(o.area_m2, 0.6 * seen_area) << "the part proven free is trimmed off";
    for (int k = 0; k < 16; ++k)
    {
      const double a = 2.0 * M_PI * k / 16;
      EXPECT_LT(distanceToPolygon(o.footprint, vase.x + radius * std::cos(a), vase.y + radius * std::sin(a)), 0.03)
          << "the vase stays inside its footprint (angle " << a << ")";
    }
    floorRoundTheVase(t);
    t.update({});
    EXPECT_EQ(t.objects().size(), 1u) << "kept while only the floor round it is seen";
    // Taken away: its cells proven free too, and it is forgotten.
    std::fill(t.lc.world().free_epoch.begin(), t.lc.world().free_epoch.end(), t.lc.world().epoch);
    t.update({});
    EXPECT_TRUE(t.objects().empty()) << "gone once its own cells are proven free";
  }
}

TEST(Tracker, AnUnseenVaseBesideAWallIsTrimmedWithoutCreepingAlongTheWall)
{
  // random:66 (session 44): a glass vase 0.16 m across stood 3 cm off the bottom wall; the LIDAR saw the wall as one
  // segment touching the vase's camera hull, so its hits up to lidar_growth (0.25 m) from the hull joined the vase's
  // footprint. Out of view, the trim weighed the footprint: the wall's cells are never proven free, they became the
  // camera hull, and each scan grew it 0.25 m further: the footprint crept to 2.4 m along the wall in 15 s.
  const Point2 vase{ 1.88, -0.95 };
  const double radius = 0.08;
  const double wall_y = vase.y - radius - 0.03;
  TrackerOnly t;  // shipped lidar_* defaults, first sight
  ASSERT_GT(TrackerParams{}.lidar_growth, 0.0);
  ScanObservation scan;
  scan.origin = { 0.5, -0.3 };
  for (double x = -0.5; x <= 4.0; x += 0.01)  // the wall, every 1 cm: one segment
  {
    scan.ends.push_back({ x, wall_y });
    scan.hit.push_back(1);
  }
  auto floorAndWall = [&]()  // every cell off the vase and more than a cell off the wall line proven free
  {
    t.proveFree([&](double x, double y)
                { return std::hypot(x - vase.x, y - vase.y) > radius + 0.02 && std::fabs(y - wall_y) > 0.05; });
  };
  auto xExtent = [&](const Polygon& p)
  {
    double lo = 1e300, hi = -1e300;
    for (const Point2& v : p)
    {
      lo = std::min(lo, v.x);
      hi = std::max(hi, v.x);
    }
    return hi - lo;
  };
  // A glass vase's hull stretched along the camera's rays by depth noise, as random:66's was (0.30 x 0.23 m at 4.4 s).
  const Cluster seen = rectCluster(1.80, -1.03, 2.12, -0.85, 4);
  t.update({ seen });  // seen once
  t.tracker.growWithScan(scan, t.lc.world());
  ASSERT_EQ(t.objects().size(), 1u);
  const double grown = xExtent(t.objects()[0].footprint);
  EXPECT_GT(grown, 2 * radius + 0.3) << "control: the wall segment touching the vase grows its footprint";
  for (int k = 0; k < 20; ++k)  // 2 s out of view, a scan after each update as in the node
  {
    floorAndWall();
    t.update({});
    t.tracker.growWithScan(scan, t.lc.world());
    ASSERT_EQ(t.objects().size(), 1u) << "the vase is still there (update " << k << ")";
    const TrackedObject& o = t.objects()[0];
    EXPECT_LT(polygonArea(o.observed), 0.9 * seen.area_m2) << "trimmed to what is not proven free (update " << k << ")";
    EXPECT_LT(xExtent(o.observed), 0.33) << "its camera hull holds the vase, not the wall (update " << k << ")";
    EXPECT_LE(xExtent(o.footprint), grown + 0.05) << "its footprint does not creep along the wall (update " << k << ")";
    EXPECT_LT(distanceToPolygon(o.footprint, vase.x, vase.y), 1e-9) << "the vase stays inside its footprint";
  }
}

TEST(Tracker, AClusterBecomesAnObjectOnlyOnceSeenConfirmFramesTimes)
{
  // The shipped default: three frames, each within confirm_window (1 s) of the one before.
  TrackerParams params;
  ASSERT_EQ(params.confirm_frames, 3);
  TrackerOnly t(params);
  const Cluster box = rectCluster(2.2, -0.3, 2.6, 0.3);
  t.update({ box });
  EXPECT_TRUE(t.objects().empty());
  ASSERT_EQ(t.tracker.candidates().size(), 1u);
  t.update({ rectCluster(2.25, -0.3, 2.65, 0.3) });  // seen again, moved a little: the same candidate
  EXPECT_TRUE(t.objects().empty());
  ASSERT_EQ(t.tracker.candidates().size(), 1u);
  t.update({ box });
  ASSERT_EQ(t.objects().size(), 1u);
  EXPECT_EQ(t.objects()[0].times_seen, 3);
  EXPECT_NE(t.objects()[0].id, 0u);
  EXPECT_TRUE(t.tracker.candidates().empty());
  // Tracked, it is updated by every frame that sees it, as before.
  t.update({ box });
  ASSERT_EQ(t.objects().size(), 1u);
  EXPECT_EQ(t.objects()[0].times_seen, 4);

  // A phantom: a network's label on two frames, then not again within the window: dropped, never an object; seen
  // once more later it starts again from one.
  const Cluster phantom = rectCluster(-2.0, 1.0, -1.8, 1.2);
  t.update({ box, phantom });
  t.update({ box, phantom });
  EXPECT_EQ(t.objects().size(), 1u);
  EXPECT_EQ(t.tracker.candidates().size(), 1u);
  t.update({ box }, 1.5);
  EXPECT_TRUE(t.tracker.candidates().empty());
  t.update({ box, phantom });
  EXPECT_EQ(t.objects().size(), 1u);
  ASSERT_EQ(t.tracker.candidates().size(), 1u);
  EXPECT_EQ(t.tracker.candidates()[0].times_seen, 1);
  // Two candidates of different classes at one place are two candidates.
  t.update({ box, phantom, rectCluster(-2.0, 1.0, -1.8, 1.2, 2) });
  EXPECT_EQ(t.tracker.candidates().size(), 2u);
  t.tracker.clear(t.lc.world());
  EXPECT_TRUE(t.tracker.candidates().empty());
  EXPECT_TRUE(t.objects().empty());
}

TEST(Tracker, AMislabelOfATrackedObjectReplacesItOnlyOnceConfirmed)
{
  // A tracked box labelled "trash can" for a frame (and not "box"): the box stays, with its id. Labelled so for
  // confirm_frames frames, it is a trash can (a relabelled object), as it was at the first such frame before.
  const std::uint8_t trash_can = 2;
  TrackerOnly t{ TrackerParams() };
  const Cluster box = rectCluster(2.2, -0.3, 2.6, 0.3);
  for (int i = 0; i < 3; ++i)
  {
    t.update({ box });
  }
  ASSERT_EQ(t.objects().size(), 1u);
  const std::uint32_t id = t.objects()[0].id;
  const Cluster relabelled = rectCluster(2.2, -0.3, 2.6, 0.3, trash_can);
  t.update({ relabelled });
  ASSERT_EQ(t.objects().size(), 1u);
  EXPECT_EQ(t.objects()[0].id, id);
  EXPECT_EQ(t.objects()[0].class_name, "box");
  t.update({ relabelled });
  t.update({ relabelled });
  ASSERT_EQ(t.objects().size(), 1u);
  EXPECT_NE(t.objects()[0].id, id);
  EXPECT_EQ(t.objects()[0].class_name, "trash_can");
  // At first sight (confirm_frames 1) one frame replaces it: the control.
  TrackerOnly first;
  first.update({ box });
  first.update({ relabelled });
  ASSERT_EQ(first.objects().size(), 1u);
  EXPECT_EQ(first.objects()[0].class_name, "trash_can");
}

TEST(Tracker, ABoxSeenInTwoPiecesStaysOneObject)
{
  // Close up, the camera sees a box in pieces (one face, a corner beyond an occluding edge). A
  // second cluster of the same class inside the box's tracked hull is part of it, not a new object
  // the planner would try to push on its own.
  TrackerOnly t;
  t.update({ rectCluster(2.2, -1.2, 2.8, -0.4) });
  ASSERT_EQ(t.objects().size(), 1u);
  const std::uint32_t id = t.objects()[0].id;
  t.update({ rectCluster(2.2, -1.2, 2.8, -0.75), rectCluster(2.45, -0.65, 2.75, -0.42) });
  ASSERT_EQ(t.objects().size(), 1u);
  EXPECT_EQ(t.objects()[0].id, id);
  EXPECT_NEAR(t.objects()[0].area_m2, 0.48, 0.02);
  // A box of the same class beside it (its centroid outside the tracked hull) is its own object.
  t.update({ rectCluster(2.2, -1.2, 2.8, -0.4), rectCluster(2.3, -0.3, 2.7, 0.3) });
  EXPECT_EQ(t.objects().size(), 2u);
}

TEST(Tracker, AMislabelledPatchInsideATrackedBoxSeenCloseUpIsPartOfTheBox)
{
  // Close up (lining up behind the box, pushing it) the camera sees the box's near face and a patch
  // the network calls "glass vase" on its top, apart from the face's cluster but inside the box's
  // tracked hull: a part of the box, not a fragile object (its keep-out would close the way).
  const std::uint8_t vase = 4;
  TrackerOnly t;
  t.update({ rectCluster(2.2, -0.3, 2.6, 0.3) });
  ASSERT_EQ(t.objects().size(), 1u);
  const std::uint32_t id = t.objects()[0].id;
  t.update({ rectCluster(2.2, -0.3, 2.3, 0.3), rectCluster(2.45, -0.05, 2.5, 0.05, vase) });
  ASSERT_EQ(t.objects().size(), 1u);
  EXPECT_EQ(t.objects()[0].id, id);
  EXPECT_EQ(t.objects()[0].class_name, "box");
  // A vase as large as the box's view, or one beside the box, is its own object.
  t.update({ rectCluster(2.2, -0.3, 2.3, 0.3), rectCluster(2.35, -0.2, 2.55, 0.2, vase) });
  EXPECT_EQ(t.objects().size(), 2u);
  TrackerOnly beside;
  beside.update({ rectCluster(2.2, -0.3, 2.6, 0.3) });
  beside.update({ rectCluster(2.2, -0.3, 2.3, 0.3), rectCluster(2.45, 0.4, 2.5, 0.5, vase) });
  EXPECT_EQ(beside.objects().size(), 2u);
}

TEST(Tracker, ASmallPieceTouchingAnObjectOfItsClassIsPartOfIt)
{
  // An open-frame food trolley (class 3, max_size_m 1.4) seen in pieces: its frame and, 5 cm
  // beyond it, a tray end: one trolley. The planner would otherwise line up behind the piece.
  const std::uint8_t trolley = 3;
  TrackerOnly t;
  t.update({ rectCluster(2.0, -0.25, 2.6, 0.25, trolley), rectCluster(2.65, -0.1, 2.85, 0.1, trolley) });
  ASSERT_EQ(t.objects().size(), 1u);
  EXPECT_NEAR(maxX(t.objects()[0].observed), 2.85, 1e-6);
  // Controls: two boxes of one size side by side; the piece 15 cm off; a piece that would make the
  // trolley longer than its class's size (1.5 m together).
  TrackerOnly pair;
  pair.update({ rectCluster(2.0, -0.25, 2.4, 0.25), rectCluster(2.45, -0.25, 2.85, 0.25) });
  EXPECT_EQ(pair.objects().size(), 2u);
  TrackerOnly apart;
  apart.update({ rectCluster(2.0, -0.25, 2.6, 0.25, trolley), rectCluster(2.75, -0.1, 2.95, 0.1, trolley) });
  EXPECT_EQ(apart.objects().size(), 2u);
  TrackerOnly beyond;
  beyond.update({ rectCluster(2.0, -0.25, 3.1, 0.25, trolley), rectCluster(3.15, -0.1, 3.45, 0.1, trolley) });
  EXPECT_EQ(beyond.objects().size(), 2u);
}

TEST(Tracker, ABoxPushedIntoAPartlySeenNeighbourDoesNotTakeItIn)
{
  // random:150: a box pushed into a neighbour of its class seen only in part (a fifth of its area) took it in as a
  // piece of itself: one tracked box over both. Seen in one frame more than part_gap apart, they are two objects.
  TrackerOnly t;
  const Cluster neighbour = rectCluster(3.0, -0.15, 3.3, 0.15);
  for (const double x : { 2.0, 2.1, 2.2, 2.3, 2.36 })
  {
    t.update({ rectCluster(x, -0.4, x + 0.6, 0.4), neighbour });
  }
  ASSERT_EQ(t.objects().size(), 2u);
  EXPECT_LT(maxX(t.objects()[0].observed), 3.0);
  // Control: first seen 4 cm apart, as one object's pieces are, they are one.
  TrackerOnly touching;
  touching.update({ rectCluster(2.36, -0.4, 2.96, 0.4), neighbour });
  EXPECT_EQ(touching.objects().size(), 1u);
}

TEST(Tracker, TwoTracksOfOneObjectMerge)
{
  // A track born from a partial view (its centroid inside another same-class object's hull) joins
  // the older track; too-heavy feedback on either survives the merge.
  TrackerOnly t;
  t.update({ rectCluster(2.45, -0.6, 2.75, -0.42) });
  t.update({ rectCluster(2.45, -0.6, 2.75, -0.42), rectCluster(2.2, -1.2, 2.8, -0.7) });
  ASSERT_EQ(t.objects().size(), 2u) << "apart so far: neither centroid inside the other, 0.1 m between them";
  const std::uint32_t older = t.objects()[0].id;
  std::string message;
  ASSERT_TRUE(t.tracker.setState(t.lc.world(), t.objects()[1].id, kStateTooHeavy, message)) << message;
  // The whole box comes into view: one cluster over both tracks.
  t.update({ rectCluster(2.2, -1.2, 2.8, -0.4) });
  ASSERT_EQ(t.objects().size(), 1u);
  EXPECT_EQ(t.objects()[0].id, older);
  EXPECT_EQ(t.objects()[0].state, kStateTooHeavy);
  EXPECT_NEAR(t.objects()[0].area_m2, 0.48, 0.02);
}
