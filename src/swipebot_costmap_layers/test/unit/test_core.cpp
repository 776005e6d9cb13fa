// ROS-free core: grid, geometry, merge helpers, inflation formula, parameters, static maps.
#include <cmath>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "swipebot_costmap_layers/cost_values.h"
#include "swipebot_costmap_layers/costmap_grid.h"
#include "swipebot_costmap_layers/geometry.h"
#include "swipebot_costmap_layers/param_reader.h"
#include "swipebot_costmap_layers/semantic_costmap.h"
#include "swipebot_costmap_layers/static_map.h"

using namespace swipebot_costmap_layers;

TEST(CostmapGrid, WorldToMapRoundTrip)
{
  CostmapGrid g(400, 400, 0.05, -5.0, -10.0);
  int i, j;
  ASSERT_TRUE(g.worldToMap(0.0, 0.0, i, j));
  EXPECT_EQ(i, 100);
  EXPECT_EQ(j, 200);
  double x, y;
  g.mapToWorld(i, j, x, y);
  EXPECT_NEAR(x, 0.025, 1e-9);
  EXPECT_NEAR(y, 0.025, 1e-9);
  EXPECT_FALSE(g.worldToMap(-5.01, 0.0, i, j));
  EXPECT_FALSE(g.worldToMap(15.0, 0.0, i, j));
  EXPECT_EQ(g.index(3, 2), 2u * 400 + 3);
}

TEST(CostmapGrid, MergeHelpersFollowCostmap2d)
{
  CostmapGrid master(3, 1, 1.0, 0.0, 0.0);
  CostmapGrid layer(3, 1, 1.0, 0.0, 0.0);
  master.setCost(0, 0, kNoInformation);
  master.setCost(1, 0, 100);
  master.setCost(2, 0, 200);
  layer.setCost(0, 0, 50);
  layer.setCost(1, 0, kNoInformation);
  layer.setCost(2, 0, 100);
  CostmapGrid m1 = master;
  updateWithMax(m1, layer, m1.fullBounds());
  EXPECT_EQ(m1.cost(0, 0), 50);   // unknown master takes the layer
  EXPECT_EQ(m1.cost(1, 0), 100);  // unknown layer skipped
  EXPECT_EQ(m1.cost(2, 0), 200);  // max
  CostmapGrid m2 = master;
  updateWithAddition(m2, layer, m2.fullBounds());
  EXPECT_EQ(m2.cost(2, 0), kMaxNonLethal);  // 300 saturates below lethal
  CostmapGrid m3 = master;
  updateWithOverwrite(m3, layer, m3.fullBounds());
  EXPECT_EQ(m3.cost(1, 0), kNoInformation);
}

TEST(InflationFormula, MatchesCostmap2d)
{
  EXPECT_EQ(inflationCost(0.0, 0.25, 10.0), kLethalObstacle);
  EXPECT_EQ(inflationCost(0.25, 0.25, 10.0), kInscribedInflatedObstacle);
  EXPECT_EQ(inflationCost(0.35, 0.25, 10.0), static_cast<std::uint8_t>(252 * std::exp(-1.0)));
  EXPECT_EQ(movableInflationCost(0.1, 0.25, 10.0, 90), 90);
  EXPECT_EQ(movableInflationCost(0.35, 0.25, 10.0, 90), static_cast<std::uint8_t>(90 * std::exp(-1.0)));
  EXPECT_LE(movableInflationCost(0.0, 0.25, 10.0, 254), kMaxNonLethal);
}

TEST(Geometry, ConvexHullAreaCentroid)
{
  std::vector<Point2> pts{ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }, { 0.5, 0.5 }, { 0.2, 0.7 } };
  const Polygon hull = convexHull(pts);
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_NEAR(polygonArea(hull), 1.0, 1e-12);
  const Point2 c = polygonCentroid(hull);
  EXPECT_NEAR(c.x, 0.5, 1e-12);
  EXPECT_NEAR(c.y, 0.5, 1e-12);
  EXPECT_TRUE(pointInPolygon(hull, 0.5, 0.5));
  EXPECT_FALSE(pointInPolygon(hull, 1.5, 0.5));
  EXPECT_NEAR(distanceToPolygonBoundary(hull, 1.5, 0.5), 0.5, 1e-12);
}

TEST(Geometry, ConvexOverlapAndDistance)
{
  const Polygon square = convexHull({ { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } });
  const Polygon diamond = convexHull({ { 1.5, 0.5 }, { 2.0, 0.0 }, { 2.5, 0.5 }, { 2.0, 1.0 } });
  EXPECT_FALSE(convexPolygonsOverlap(square, diamond));
  // Axis-aligned bounding boxes overlap, the polygons do not: a separating diagonal.
  const Polygon corner = convexHull({ { 1.05, 0.6 }, { 1.6, 0.05 }, { 1.6, 0.6 } });
  EXPECT_FALSE(convexPolygonsOverlap(convexHull({ { 0, 0 }, { 1, 0 }, { 0, 1 } }), corner));
  EXPECT_TRUE(convexPolygonsOverlap(square, convexHull({ { 0.9, 0.9 }, { 2, 0.9 }, { 2, 2 } })));
  EXPECT_TRUE(convexPolygonsOverlap(square, convexHull({ { 0.2, 0.2 }, { 0.4, 0.2 }, { 0.3, 0.4 } })))
      << "one inside the other";
  EXPECT_TRUE(convexPolygonsOverlap(square, Polygon{ { 0.5, 0.5 } }));
  EXPECT_FALSE(convexPolygonsOverlap(square, Polygon{ { 1.5, 0.5 } }));
  EXPECT_FALSE(convexPolygonsOverlap(square, Polygon{}));
  EXPECT_DOUBLE_EQ(distanceToPolygon(square, 0.5, 0.5), 0.0);
  EXPECT_NEAR(distanceToPolygon(square, 1.5, 0.5), 0.5, 1e-12);
}

TEST(Geometry, RasterizeWithMarginAndShrink)
{
  CostmapGrid g(100, 100, 0.05, 0.0, 0.0);
  const Polygon sq{ { 1.0, 1.0 }, { 1.5, 1.0 }, { 1.5, 1.5 }, { 1.0, 1.5 } };
  int n = 0;
  rasterizePolygon(g, sq, 0.0, [&](int, int) { ++n; });
  EXPECT_EQ(n, 100);  // 10 x 10 cell centres inside
  int grown = 0;
  rasterizePolygon(g, sq, 0.3, [&](int, int) { ++grown; });
  EXPECT_GT(grown, 300);  // a 0.3 m keep-out ring
  int shrunk = 0;
  rasterizePolygon(g, sq, -0.05, [&](int, int) { ++shrunk; });
  EXPECT_EQ(shrunk, 64);
  int tiny = 0;  // smaller than a cell: the vertex cells still count
  rasterizePolygon(g, { { 2.01, 2.01 }, { 2.02, 2.01 }, { 2.02, 2.02 } }, 0.0, [&](int, int) { ++tiny; });
  EXPECT_GE(tiny, 1);
}

TEST(Geometry, RaytraceStopsBeforeTheEndCell)
{
  CostmapGrid g(20, 20, 1.0, 0.0, 0.0);
  std::vector<std::pair<int, int>> cells;
  raytraceLine(g, 0, 0, 5, 0, 100, [&](int i, int j) { cells.emplace_back(i, j); });
  ASSERT_EQ(cells.size(), 5u);
  EXPECT_EQ(cells.front(), std::make_pair(0, 0));
  EXPECT_EQ(cells.back(), std::make_pair(4, 0));
}

TEST(Params, DefaultsValidateAndBadValuesAreNamed)
{
  CostmapParams p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_DOUBLE_EQ(p.size_x_m, 20.0);
  EXPECT_DOUBLE_EQ(p.origin_y, -10.0);
  p.cloud.max_obstacle_height = 0.0;
  try
  {
    p.validate();
    FAIL() << "validate() accepted max_obstacle_height <= min_obstacle_height";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("max_obstacle_height"), std::string::npos);
  }
  MapParamReader r({ { "x", "abc" } });
  EXPECT_THROW(r.param("x", 1.0), std::invalid_argument);
  EXPECT_DOUBLE_EQ(r.param("missing", 2.5), 2.5);
}

TEST(StaticMap, LoadsMapServerYamlAndPgm)
{
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream pgm(dir + "/sb_map.pgm", std::ios::binary);
    pgm << "P5\n# test\n3 2\n255\n";
    const unsigned char pix[6] = { 0, 254, 205, 254, 254, 254 };  // top row: occupied, free, unknown
    pgm.write(reinterpret_cast<const char*>(pix), 6);
    std::ofstream yaml(dir + "/sb_map.yaml");
    yaml << "image: sb_map.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  }
  const StaticMap m = loadStaticMap(dir + "/sb_map.yaml");
  EXPECT_EQ(m.width, 3);
  EXPECT_EQ(m.height, 2);
  EXPECT_EQ(m.costAt(1.25, 2.75), kLethalObstacle);  // top-left pixel = upper row in map y
  EXPECT_EQ(m.costAt(1.75, 2.75), kFreeSpace);
  EXPECT_EQ(m.costAt(2.25, 2.75), kNoInformation);
  EXPECT_EQ(m.costAt(1.25, 2.25), kFreeSpace);
  EXPECT_EQ(m.costAt(0.0, 0.0), kNoInformation);
  EXPECT_THROW(loadStaticMap(dir + "/missing.yaml"), std::runtime_error);
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
