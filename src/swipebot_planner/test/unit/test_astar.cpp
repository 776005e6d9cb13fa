// A*, search grid and path post-processing, without ROS.
#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

#include "swipebot_planner/astar_planner.h"
#include "swipebot_planner/path_tools.h"
#include "test_grids.h"

using namespace swipebot_planner;
using namespace swipebot_planner::test;

namespace
{
/** Forward Dijkstra over the same step costs: the exhaustive reference (cells). */
double dijkstra(const SearchGrid& grid, StepCost model, const Cell& start, const Cell& goal)
{
  std::vector<double> dist(grid.factor.size(), INFINITY);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int s = grid.stride;
  const int offsets[8] = { 1, -1, s, -s, s + 1, s - 1, -s + 1, -s - 1 };
  dist[grid.index(start)] = 0.0;
  open.push({ 0.0, grid.index(start) });
  while (!open.empty())
  {
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u])
    {
      continue;
    }
    for (int k = 0; k < 8; ++k)
    {
      const int v = u + offsets[k];
      const float c = AStarPlanner::stepCost(grid, model, u, v, k >= 4);
      if (c < kBlocked && d + c < dist[v])
      {
        dist[v] = d + c;
        open.push({ dist[v], v });
      }
    }
  }
  return dist[grid.index(goal)];
}

SearchGrid randomGrid(std::mt19937& rng, int w, int h)
{
  SearchGrid grid;
  grid.reset(GridGeometry{ w, h, 1.0, 0.0, 0.0 });
  std::uniform_real_distribution<float> uni(0.0f, 1.0f);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const float r = uni(rng);
      grid.factor[grid.index(Cell{ x, y })] = r < 0.25f ? kBlocked : 1.0f + 4.0f * uni(rng);
    }
  }
  // Two rectangular zones with charges.
  for (int k = 1; k <= 2; ++k)
  {
    grid.zone_charge.push_back(10.0f * uni(rng));
    grid.zone_object.push_back(100 + k);
    const int x0 = static_cast<int>(uni(rng) * (w - 6)), y0 = static_cast<int>(uni(rng) * (h - 6));
    for (int y = y0; y < y0 + 5; ++y)
    {
      for (int x = x0; x < x0 + 5; ++x)
      {
        grid.zone[grid.index(Cell{ x, y })] = static_cast<uint16_t>(k);
        grid.factor[grid.index(Cell{ x, y })] = 1.0f;
      }
    }
  }
  return grid;
}

}  // namespace

TEST(AStar, MatchesDijkstraOn200RandomGrids)
{
  std::mt19937 rng(42);
  int solved = 0;
  for (int trial = 0; trial < 200; ++trial)
  {
    SearchGrid grid = randomGrid(rng, 20 + trial % 17, 15 + trial % 23);
    const StepCost model = static_cast<StepCost>(trial % 3);
    AStarParams params;
    params.step_cost = model;
    params.start_escape_radius = 0.0;
    params.goal_escape_radius = 0.0;
    AStarPlanner planner(params);
    std::uniform_int_distribution<int> ux(0, grid.width - 1), uy(0, grid.height - 1);
    const Cell start{ ux(rng), uy(rng) }, goal{ ux(rng), uy(rng) };
    grid.factor[grid.index(start)] = 1.0f;
    grid.factor[grid.index(goal)] = 1.0f;
    const double reference = dijkstra(grid, model, start, goal);
    const PlanResult r = planner.plan(grid, start, goal);
    if (!std::isfinite(reference))
    {
      EXPECT_EQ(r.status, PlanStatus::kNoPath) << "trial " << trial;
      continue;
    }
    ASSERT_EQ(r.status, PlanStatus::kSuccess) << "trial " << trial;
    EXPECT_NEAR(r.cost, reference, 1e-3 * reference + 1e-4) << "trial " << trial;
    ASSERT_EQ(r.cells.front(), start);
    ASSERT_EQ(r.cells.back(), goal);
    // The returned cells realise the reported cost.
    double walked = 0.0;
    for (size_t i = 1; i < r.cells.size(); ++i)
    {
      const Cell a = r.cells[i - 1], b = r.cells[i];
      ASSERT_LE(std::abs(a.x - b.x) + std::abs(a.y - b.y), 2);
      walked += AStarPlanner::stepCost(grid, model, grid.index(a), grid.index(b), a.x != b.x && a.y != b.y);
    }
    EXPECT_NEAR(walked, reference, 1e-3 * reference + 1e-4);
    ++solved;
  }
  EXPECT_GT(solved, 100);
}

TEST(AStar, ReplanReusesOrResumesWithTheSameCost)
{
  std::mt19937 rng(7);
  for (int trial = 0; trial < 30; ++trial)
  {
    SearchGrid grid = randomGrid(rng, 60, 50);
    const Cell goal{ 55, 45 };
    grid.factor[grid.index(goal)] = 1.0f;
    AStarPlanner cached;
    const Cell start{ 2, 3 };
    grid.factor[grid.index(start)] = 1.0f;
    const PlanResult first = cached.plan(grid, start, goal);
    if (first.status != PlanStatus::kSuccess)
    {
      continue;
    }
    // A start on the previous path: answered from the cache.
    const Cell on_path = first.cells[first.cells.size() / 3];
    const PlanResult again = cached.plan(grid, on_path, goal);
    ASSERT_EQ(again.status, PlanStatus::kSuccess);
    EXPECT_TRUE(again.reused);
    AStarPlanner fresh;
    EXPECT_NEAR(again.cost, fresh.plan(grid, on_path, goal).cost, 1e-3);
    // Any other start: resumed search, same cost as a fresh one.
    const Cell other{ 30, 1 };
    grid.factor[grid.index(other)] = 1.0f;
    grid.version = SearchGrid::nextVersion();  // the factor edit changes the grid
    cached.plan(grid, start, goal);
    const PlanResult resumed = cached.plan(grid, other, goal);
    AStarPlanner fresh2;
    const PlanResult ref = fresh2.plan(grid, other, goal);
    ASSERT_EQ(resumed.status, ref.status);
    if (ref.status == PlanStatus::kSuccess)
    {
      EXPECT_NEAR(resumed.cost, ref.cost, 1e-3);
    }
  }
}

TEST(AStar, CorridorWithThreeBlockersGoesThroughTheCheapest)
{
  CostGrid costs = corridor();
  // Three boxes side by side across the corridor at x = 3 m; the cheapest is the top one.
  const std::vector<MovableObject> boxes = { box(1, 2.8, 0.25, 3.2, 0.95, 6.0), box(2, 2.8, 0.95, 3.2, 1.55, 9.0),
                                             box(3, 2.8, 1.55, 3.2, 2.25, 3.0) };
  for (const auto& b : boxes)
  {
    markLethal(&costs, b, 0.25);
  }
  SearchGridParams sp;
  const SearchGrid grid = buildSearchGrid(costs, boxes, {}, sp);
  AStarPlanner planner;
  const PlanResult r = planner.plan(grid, Eigen::Vector2d(0.5, 1.25), Eigen::Vector2d(5.5, 1.25));
  ASSERT_EQ(r.status, PlanStatus::kSuccess);
  ASSERT_EQ(r.objects.size(), 1u);
  EXPECT_EQ(r.objects[0], 3u);
  // Charged once: the cost is the path length plus 3 s * nominal_speed, not per cell of the zone.
  const double charge = 3.0 * sp.nominal_speed;
  const double length = pathCost(grid, cellsToPath(grid, r.cells));
  EXPECT_LT(r.cost, 5.0 * 1.6 + charge);
  EXPECT_GT(r.cost, 5.0 + charge - 1e-6);
  EXPECT_TRUE(std::isfinite(length));

  // Free the corridor beside the boxes: the planner takes the free way round instead.
  std::vector<MovableObject> expensive = { box(1, 2.8, 0.95, 3.2, 1.55, 60.0) };
  CostGrid open = corridor();
  markLethal(&open, expensive[0], 0.25);
  const SearchGrid grid2 = buildSearchGrid(open, expensive, {}, sp);
  const PlanResult r2 = planner.plan(grid2, Eigen::Vector2d(0.5, 1.25), Eigen::Vector2d(5.5, 1.25));
  ASSERT_EQ(r2.status, PlanStatus::kSuccess);
  EXPECT_TRUE(r2.objects.empty());
}

TEST(AStar, PassesAroundAVaseEvenWhenLonger)
{
  CostGrid costs = corridor();
  // A vase (fragile: never pushed) in the middle of the corridor leaves a gap at the top only.
  const MovableObject vase = box(9, 2.8, 0.25, 3.2, 1.4, 0.5);
  const SearchGrid grid = buildSearchGrid(costs, {}, { vase }, SearchGridParams());
  AStarPlanner planner;
  const Eigen::Vector2d start(0.5, 1.0), goal(5.5, 1.0);
  const PlanResult r = planner.plan(grid, start, goal);
  ASSERT_EQ(r.status, PlanStatus::kSuccess);
  for (const Cell& c : r.cells)
  {
    EXPECT_GT(distanceToPolygon(grid.cellCenter(c), vase.footprint), 0.25 - 1e-9);
  }
  EXPECT_GT(r.cost, (goal - start).norm() + 0.3);  // the detour is longer than the straight line
}

TEST(AStar, TypedFailures)
{
  CostGrid costs = corridor();
  const SearchGrid grid = buildSearchGrid(costs, {}, {}, SearchGridParams());
  AStarPlanner planner;
  EXPECT_EQ(planner.plan(grid, Eigen::Vector2d(-1.0, 1.0), Eigen::Vector2d(5.5, 1.0)).status, PlanStatus::kStartOffMap);
  EXPECT_EQ(planner.plan(grid, Eigen::Vector2d(0.5, 1.0), Eigen::Vector2d(50.0, 1.0)).status, PlanStatus::kGoalOffMap);
  EXPECT_EQ(planner.plan(grid, Eigen::Vector2d(0.5, 1.0), Eigen::Vector2d(5.5, 0.05)).status,
            PlanStatus::kGoalOccupied);
  // A start deep in the wall cannot escape; a start in an inscribed cell escapes to the nearest free one.
  EXPECT_EQ(planner.plan(grid, Eigen::Vector2d(0.5, 0.02), Eigen::Vector2d(5.5, 1.0)).status,
            PlanStatus::kStartOccupied);
  const PlanResult escaped = planner.plan(grid, Eigen::Vector2d(0.5, 0.45), Eigen::Vector2d(5.5, 1.0));
  EXPECT_EQ(escaped.status, PlanStatus::kSuccess);
  EXPECT_TRUE(escaped.start_escaped);

  CostGrid walled = corridor();
  for (int y = 0; y < walled.height; ++y)
  {
    walled.cost[static_cast<size_t>(y) * walled.width + 60] = kCostLethal;
  }
  const SearchGrid grid2 = buildSearchGrid(walled, {}, {}, SearchGridParams());
  EXPECT_EQ(planner.plan(grid2, Eigen::Vector2d(0.5, 1.0), Eigen::Vector2d(5.5, 1.0)).status, PlanStatus::kNoPath);

  AStarPlanner cancelled;
  EXPECT_EQ(cancelled.plan(grid, Eigen::Vector2d(0.5, 1.0), Eigen::Vector2d(5.5, 1.0), [] { return true; }).status,
            PlanStatus::kSuccess);  // too small to reach the first cancel check
  SearchGrid big;
  big.reset(GridGeometry{ 1500, 1500, 0.05, 0.0, 0.0 });
  AStarParams p;
  p.step_cost = StepCost::kLengthTimesMean;
  for (int y = 0; y < 1500; ++y)  // varied costs and a wall with a gap at the far end: a long search
  {
    for (int x = 0; x < 1500; ++x)
    {
      big.factor[big.index(Cell{ x, y })] =
          x == 750 && y < 1490 ? kBlocked : 1.0f + static_cast<float>((x * 7 + y * 13) % 5);
    }
  }
  AStarPlanner c2(p);
  EXPECT_EQ(c2.plan(big, Cell{ 0, 0 }, Cell{ 1499, 0 }, [] { return true; }).status, PlanStatus::kCancelled);
  p.timeout = 1e-9;
  AStarPlanner timed(p);
  EXPECT_EQ(timed.plan(big, Cell{ 0, 0 }, Cell{ 1499, 0 }).status, PlanStatus::kTimeout);
  EXPECT_STREQ(toString(PlanStatus::kGoalOccupied), "goal in an obstacle");
  EXPECT_STREQ(toString(PlanStatus::kNoPath), "no path");
}

TEST(PathTools, ShortcuttingNeverRaisesCostNorCrossesBlockedCells)
{
  std::mt19937 rng(3);
  int checked = 0;
  for (int trial = 0; trial < 60; ++trial)
  {
    SearchGrid grid = randomGrid(rng, 40, 40);
    grid.resolution = 0.05;
    const Cell start{ 1, 1 }, goal{ 38, 37 };
    grid.factor[grid.index(start)] = 1.0f;
    grid.factor[grid.index(goal)] = 1.0f;
    AStarPlanner planner;
    const PlanResult r = planner.plan(grid, start, goal);
    if (r.status != PlanStatus::kSuccess)
    {
      continue;
    }
    const Path raw = cellsToPath(grid, r.cells);
    const Path smooth = shortcutPath(grid, raw);
    const double before = pathCost(grid, raw);
    const double after = pathCost(grid, smooth);
    ASSERT_TRUE(std::isfinite(before));
    ASSERT_TRUE(std::isfinite(after));
    EXPECT_LE(after, before + 1e-9);
    EXPECT_LE(smooth.size(), raw.size());
    EXPECT_EQ(smooth.front(), raw.front());
    EXPECT_EQ(smooth.back(), raw.back());
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(PathTools, RemainingPathStartsAtTheRobotAfterTheNearestSegment)
{
  const Path path{ { 0.0, 0.0 }, { 2.0, 0.0 }, { 2.0, 2.0 }, { 4.0, 2.0 } };
  EXPECT_TRUE(remainingPath(Path(), { 1.0, 1.0 }).empty());
  const Path one = remainingPath(Path{ { 3.0, 3.0 } }, { 1.0, 1.0 });
  ASSERT_EQ(one.size(), 2u);
  EXPECT_EQ(one.back(), Eigen::Vector2d(3.0, 3.0));
  const Path mid = remainingPath(path, { 1.0, 0.1 });  // beside the first segment
  ASSERT_EQ(mid.size(), 4u);
  EXPECT_EQ(mid.front(), Eigen::Vector2d(1.0, 0.1));
  EXPECT_EQ(mid[1], Eigen::Vector2d(2.0, 0.0));
  const Path late = remainingPath(path, { 2.1, 1.5 });  // beside the second
  ASSERT_EQ(late.size(), 3u);
  EXPECT_EQ(late[1], Eigen::Vector2d(2.0, 2.0));
  const Path past = remainingPath(path, { 5.0, 2.0 });  // beyond the end: only the goal is left
  ASSERT_EQ(past.size(), 2u);
  EXPECT_EQ(past.back(), Eigen::Vector2d(4.0, 2.0));
}

TEST(PathTools, KeepRouteHoldsANearlyAsCheapRouteUntilItClosesOrIsClearlyDearer)
{
  // A post in the middle of the corridor: round it above or below, the same cost but for a cheap cell row.
  CostGrid costs = corridor(6.0);
  markLethal(&costs, box(9, 2.8, 1.1, 3.2, 1.4, 0.0), 0.25);
  SearchGrid grid = buildSearchGrid(costs, {}, {}, SearchGridParams());
  const Eigen::Vector2d robot(1.0, 1.25), goal(5.0, 1.25);
  const Path above{ robot, { 3.0, 1.95 }, goal }, below{ robot, { 3.0, 0.55 }, goal };
  ASSERT_TRUE(std::isfinite(pathCost(grid, above)));
  ASSERT_NEAR(pathCost(grid, above), pathCost(grid, below), 1e-6);
  const Eigen::Vector2d moved(1.2, 1.3);  // on the way above
  // Within the hysteresis: the route above stays, from the robot on.
  Path kept = keepRoute(grid, above, below, moved, 0.05);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_EQ(kept.front(), moved);
  EXPECT_EQ(kept[1], Eigen::Vector2d(3.0, 1.95));
  // Without hysteresis, or without a route, the fresh plan.
  EXPECT_EQ(keepRoute(grid, above, below, moved, 0.0), below);
  EXPECT_EQ(keepRoute(grid, Path(), below, moved, 0.05), below);
  // The way above closes: the fresh plan.
  CostGrid closed = costs;
  markLethal(&closed, box(10, 2.9, 1.7, 3.1, 2.3, 0.0), 0.0);
  const SearchGrid shut = buildSearchGrid(closed, {}, {}, SearchGridParams());
  EXPECT_FALSE(std::isfinite(pathCost(shut, remainingPath(above, moved))));
  EXPECT_EQ(keepRoute(shut, above, below, moved, 0.05), below);
  // A fresh plan clearly cheaper than what is left of the route (straight through where the post was): taken.
  const SearchGrid open = buildSearchGrid(corridor(6.0), {}, {}, SearchGridParams());
  const Path straight{ moved, goal };
  EXPECT_LT(pathCost(open, straight) * 1.05, pathCost(open, remainingPath(above, moved)));
  EXPECT_EQ(keepRoute(open, above, straight, moved, 0.05), straight);
}

TEST(SearchGrid, ZonesOverrideInflationButKeepWalls)
{
  CostGrid costs = corridor();
  const MovableObject b = box(5, 2.8, 0.25, 3.2, 1.0, 4.0);
  markLethal(&costs, b, 0.25);
  const SearchGrid grid = buildSearchGrid(costs, { b }, {}, SearchGridParams());
  Cell inside, wall;
  ASSERT_TRUE(grid.worldToCell(Eigen::Vector2d(3.0, 0.6), &inside));
  ASSERT_TRUE(grid.worldToCell(Eigen::Vector2d(3.0, 0.1), &wall));
  EXPECT_EQ(grid.factorAt(inside), 1.0f);
  EXPECT_EQ(grid.zone_object[grid.zoneAt(inside)], 5u);
  EXPECT_FALSE(grid.factorAt(wall) < kBlocked);
  EXPECT_EQ(grid.objectAt(Eigen::Vector2d(3.0, 1.2)), 5u);  // within the robot radius of the box
  EXPECT_NEAR(grid.zone_charge[1] * grid.resolution, 4.0 * SearchGridParams().nominal_speed, 1e-5);
  EXPECT_EQ(costFromOccupancy(100), kCostLethal);
  EXPECT_EQ(costFromOccupancy(99), kCostInscribed);
  EXPECT_EQ(costFromOccupancy(-1), kCostUnknown);
  EXPECT_EQ(costFromOccupancy(0), kCostFree);
  EXPECT_EQ(costFromOccupancy(98), 252);
  EXPECT_EQ(costFromOccupancy(1), 2);  // costs 1..3 publish as 1
  // Every published value maps back to a cost that publishes as the same value (costmap_2d's table).
  const auto publish = [](int c) { return 1 + (97 * (c - 1)) / 251; };
  for (int c = 1; c <= 252; ++c)
  {
    EXPECT_EQ(publish(costFromOccupancy(static_cast<int8_t>(publish(c)))), publish(c)) << c;
  }
}

TEST(PathTools, BlockedAheadIgnoresOnlyThePushedObject)
{
  CostGrid costs = corridor();
  const MovableObject b = box(5, 2.0, 0.8, 2.4, 1.6, 4.0);
  markLethal(&costs, b, 0.25);
  const SearchGrid grid = buildSearchGrid(costs, { b }, {}, SearchGridParams());
  const Path path = { { 1.5, 1.2 }, { 2.2, 1.2 }, { 3.0, 1.2 } };
  EXPECT_TRUE(blockedAhead(grid, path, 0, 1.0, 0));
  EXPECT_FALSE(blockedAhead(grid, path, 0, 1.0, 5));
  EXPECT_FALSE(blockedAhead(grid, path, 0, 0.2, 0));  // the box is farther than the check distance
  const ZoneEntry entry = firstZoneEntry(grid, path);
  EXPECT_EQ(entry.object_id, 5u);
  EXPECT_NEAR(entry.distance, 0.25, 0.06);
  // Starting inside the zone and driving on into the box: pushing it now.
  const ZoneEntry pushing = nextPushTarget(grid, { { 1.9, 1.2 }, { 2.2, 1.2 } }, 0.25);
  EXPECT_EQ(pushing.object_id, 5u);
  EXPECT_DOUBLE_EQ(pushing.distance, 0.0);
  // Touching the box's side and driving away from it: not a push.
  EXPECT_EQ(nextPushTarget(grid, { { 1.85, 1.2 }, { 1.0, 1.2 } }, 0.25).object_id, 0u);
}

TEST(SearchGrid, UnknownCellsArePricedAtUnknownCostAndStopNothingWhereAllowed)
{
  SearchGridParams p;
  EXPECT_EQ(stepFactor(kCostUnknown, p), kBlocked);  // default: unknown is blocked
  p.allow_unknown = true;
  EXPECT_FLOAT_EQ(stepFactor(kCostUnknown, p), 1.0f + 3.0f);  // at the highest non-lethal cost by default
  p.unknown_cost = 0.0;
  EXPECT_FLOAT_EQ(stepFactor(kCostUnknown, p), 1.0f);  // as free space
  p.unknown_cost = 126.0;
  EXPECT_FLOAT_EQ(stepFactor(kCostUnknown, p), 2.5f);
  EXPECT_EQ(p.validate(), "");
  p.unknown_cost = 253.0;
  EXPECT_NE(p.validate(), "");
  p.unknown_cost = -1.0;
  EXPECT_NE(p.validate(), "");
  // An unknown patch across the corridor 1 m ahead: it stops the robot's look-ahead and an object's sweep only
  // where the robot may not enter unknown space.
  CostGrid costs = corridor();
  for (int y = 0; y < costs.height; ++y)
  {
    for (int x = 0; x < costs.width; ++x)
    {
      const double wx = costs.cellCenter(Cell{ x, y }).x();
      if (wx > 2.5 && wx < 3.0 && costs.cost[static_cast<size_t>(y) * costs.width + x] == kCostFree)
      {
        costs.cost[static_cast<size_t>(y) * costs.width + x] = kCostUnknown;
      }
    }
  }
  const Path path = { { 1.5, 1.2 }, { 3.5, 1.2 } };
  const MovableObject b = box(5, 1.8, 1.0, 2.2, 1.4, 4.0);
  SearchGridParams allowed;
  allowed.allow_unknown = true;
  allowed.unknown_cost = 0.0;
  const SearchGrid blocked_grid = buildSearchGrid(costs, {}, {}, SearchGridParams());
  const SearchGrid allowed_grid = buildSearchGrid(costs, {}, {}, allowed);
  EXPECT_TRUE(blockedAhead(blocked_grid, path, 0, 1.5, 0));
  EXPECT_FALSE(blockedAhead(allowed_grid, path, 0, 1.5, 0));
  EXPECT_FALSE(sweepClear(blocked_grid, b.footprint, Eigen::Vector2d(1.0, 0.0), 0.6, 0.1));
  EXPECT_TRUE(sweepClear(allowed_grid, b.footprint, Eigen::Vector2d(1.0, 0.0), 0.6, 0.1));
  AStarPlanner planner{ AStarParams() };
  EXPECT_EQ(planner.plan(blocked_grid, Eigen::Vector2d(1.0, 1.2), Eigen::Vector2d(4.0, 1.2)).status,
            PlanStatus::kNoPath);
  planner.invalidate();
  EXPECT_EQ(planner.plan(allowed_grid, Eigen::Vector2d(1.0, 1.2), Eigen::Vector2d(4.0, 1.2)).status,
            PlanStatus::kSuccess);
}

TEST(SearchGrid, LethalBaselineBlocksMovableObjects)
{
  // A box across the whole corridor: pushable it is the way through; with allow_push false there is none.
  CostGrid costs = corridor();
  const MovableObject b = box(5, 2.8, 0.25, 3.2, 2.25, 2.0);
  markLethal(&costs, b, 0.25);
  SearchGridParams params;
  AStarPlanner planner;
  const SearchGrid push = buildSearchGrid(costs, { b }, {}, params);
  EXPECT_EQ(planner.plan(push, Eigen::Vector2d(0.5, 1.25), Eigen::Vector2d(5.5, 1.25)).status, PlanStatus::kSuccess);
  params.allow_push = false;
  const SearchGrid lethal = buildSearchGrid(costs, { b }, {}, params);
  EXPECT_EQ(lethal.zone_object.size(), 1u);  // no zones
  EXPECT_EQ(lethal.objectAt(Eigen::Vector2d(3.0, 1.25)), 0u);
  EXPECT_FALSE(lethal.factor[lethal.index(Cell{ 60, 25 })] < kBlocked);
  EXPECT_EQ(planner.plan(lethal, Eigen::Vector2d(0.5, 1.25), Eigen::Vector2d(5.5, 1.25)).status, PlanStatus::kNoPath);
}

TEST(SearchGrid, ZoneCellsTouchingAnotherObstacleStayBlocked)
{
  // A box with a lethal barrel 0.2 m above it: zone cells closer than the robot radius to the barrel stay
  // blocked (the robot there would hit the barrel), those below the box stay free.
  CostGrid costs = corridor();
  const MovableObject b = box(5, 2.8, 0.6, 3.2, 1.0, 2.0);
  const MovableObject barrel = box(0, 2.8, 1.2, 3.2, 1.6, 0.0);
  markLethal(&costs, b, 0.25);
  markLethal(&costs, barrel, 0.25);
  const SearchGrid grid = buildSearchGrid(costs, { b }, {}, SearchGridParams());
  Cell between, below;
  ASSERT_TRUE(grid.worldToCell(Eigen::Vector2d(2.7, 1.1), &between));
  ASSERT_TRUE(grid.worldToCell(Eigen::Vector2d(2.7, 0.52), &below));
  EXPECT_EQ(grid.zone_object[grid.zoneAt(between)], 5u);
  EXPECT_FALSE(grid.factorAt(between) < kBlocked);
  EXPECT_EQ(grid.factorAt(below), 1.0f);
}

TEST(PathTools, RectangleFacesAreTheNormalsOfAManyEdgedHullsBoundingRectangle)
{
  // A 0.6 m x 0.4 m box turned 0.3 rad, its hull as perception gives it: each side cut into five short edges.
  const double yaw = 0.3;
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw)), v(-u.y(), u.x());
  const Eigen::Vector2d corners[4] = { 0.3 * u + 0.2 * v, -0.3 * u + 0.2 * v, -0.3 * u - 0.2 * v, 0.3 * u - 0.2 * v };
  std::vector<Eigen::Vector2d> hull;
  for (int i = 0; i < 4; ++i)
  {
    for (int k = 0; k < 5; ++k)
    {
      hull.push_back(Eigen::Vector2d(2.0, 1.0) + corners[i] + (corners[(i + 1) % 4] - corners[i]) * (k / 5.0));
    }
  }
  const std::vector<Eigen::Vector2d> faces = swipebot_planner::rectangleFaces(hull);
  ASSERT_EQ(faces.size(), 4u);
  for (const Eigen::Vector2d& expected : { u, Eigen::Vector2d(-u), v, Eigen::Vector2d(-v) })
  {
    EXPECT_TRUE(
        std::any_of(faces.begin(), faces.end(), [&](const Eigen::Vector2d& f) { return f.dot(expected) > 0.999; }))
        << expected.transpose();
  }
  EXPECT_TRUE(swipebot_planner::rectangleFaces({ Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0) }).empty());
}

TEST(PathTools, OtherFacesAreTheOnesNoPushLookedAtNorJammedNorBackwards)
{
  // A box turned 0.3 rad (faces u, -u, v, -v); the plan crosses it 40 degrees off -v, and that crossing was looked
  // at: -v is still to look at (a 45-degree test would hide it), and so is u; -u points back against the crossing.
  const double yaw = 0.3;
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw)), v(-u.y(), u.x());
  const std::vector<Eigen::Vector2d> box = { 0.3 * u + 0.2 * v, -0.3 * u + 0.2 * v, -0.3 * u - 0.2 * v,
                                             0.3 * u - 0.2 * v };
  const double off = 40.0 * M_PI / 180.0;
  const Eigen::Vector2d crossing = std::cos(off) * -v + std::sin(off) * u;
  const auto has = [](const std::vector<Eigen::Vector2d>& faces, const Eigen::Vector2d& f)
  { return std::any_of(faces.begin(), faces.end(), [&](const Eigen::Vector2d& g) { return g.dot(f) > 0.999; }); };
  const double max_angle = 2.1;  // about 120 degrees: -u is 130 degrees from the crossing, v 140
  std::vector<Eigen::Vector2d> faces = swipebot_planner::otherFaces(box, crossing, { crossing }, {}, 0.26, max_angle);
  EXPECT_TRUE(has(faces, -v));
  EXPECT_TRUE(has(faces, u));
  EXPECT_FALSE(has(faces, -u));
  EXPECT_FALSE(has(faces, v));
  // Looked at already, or jammed: not again.
  faces = swipebot_planner::otherFaces(box, crossing, { crossing, u }, { -v }, 0.26, max_angle);
  EXPECT_TRUE(faces.empty());
}

TEST(PathTools, OtherFacesReachAsFarBackAsTheMaxAngle)
{
  // random:62 (session 39): the plan crosses a box along the corridor, and the face towards the wall, the one to push
  // it onto, lies 114 degrees from that crossing: beyond session 27's 96 degrees, within 120.
  const Eigen::Vector2d u(1.0, 0.0), v(0.0, 1.0);
  const std::vector<Eigen::Vector2d> box = { 0.3 * u + 0.2 * v, -0.3 * u + 0.2 * v, -0.3 * u - 0.2 * v,
                                             0.3 * u - 0.2 * v };
  const double along = 24.0 * M_PI / 180.0;
  const Eigen::Vector2d crossing(std::cos(along), std::sin(along));  // u is 24 degrees from it, v 66, -v 114, -u 156
  const auto has = [](const std::vector<Eigen::Vector2d>& faces, const Eigen::Vector2d& f)
  { return std::any_of(faces.begin(), faces.end(), [&](const Eigen::Vector2d& g) { return g.dot(f) > 0.999; }); };
  const std::vector<Eigen::Vector2d> within_96 =
      swipebot_planner::otherFaces(box, crossing, { crossing }, {}, 0.26, std::acos(-0.1));
  EXPECT_EQ(within_96.size(), 2u);
  EXPECT_TRUE(has(within_96, u));
  EXPECT_TRUE(has(within_96, v));
  const std::vector<Eigen::Vector2d> within_120 =
      swipebot_planner::otherFaces(box, crossing, { crossing }, {}, 0.26, 2.1);
  EXPECT_EQ(within_120.size(), 3u);
  EXPECT_TRUE(has(within_120, -v));
  EXPECT_FALSE(has(within_120, -u));
  // Straight back only with the widest limit, pi.
  EXPECT_FALSE(has(swipebot_planner::otherFaces(box, u, { u }, {}, 0.26, 2.1), -u));
  EXPECT_TRUE(has(swipebot_planner::otherFaces(box, u, { u }, {}, 0.26, M_PI), -u));
}

TEST(PathTools, PushDirectionAvoidsDrivingTheObjectIntoAnObstacle)
{
  // A square box with a barrel 0.1 m above it; the plan crosses it diagonally, a little closer to +y.
  CostGrid costs = corridor();
  const MovableObject b = box(5, 2.8, 0.8, 3.2, 1.2, 2.0);
  const MovableObject barrel = box(0, 2.8, 1.3, 3.2, 1.7, 0.0);
  markLethal(&costs, b, 0.25);
  markLethal(&costs, barrel, 0.25);
  const SearchGrid grid = buildSearchGrid(costs, { b }, {}, SearchGridParams());
  const Path path = { { 2.45, 0.55 }, { 3.55, 1.85 } };
  Eigen::Vector2d d;
  ASSERT_TRUE(pushDirection(grid, path, 5, b.footprint, 0.9, &d));  // no sweep check: the best-aligned face
  EXPECT_NEAR(d.y(), 1.0, 1e-9);
  EXPECT_FALSE(sweepClear(grid, b.footprint, d, 0.5, 0.05));
  ASSERT_TRUE(pushDirection(grid, path, 5, b.footprint, 0.9, &d, 0.5, 0.05));
  EXPECT_NEAR(d.x(), 1.0, 1e-9);  // +y would drive the box into the barrel
  EXPECT_TRUE(sweepClear(grid, b.footprint, d, 0.5, 0.05));
}

TEST(PathTools, DiagonalApproachPushesSquareWhenTheCrossingWouldJam)
{
  // heavy_box: the plan comes from the lower right and crosses a wide box at 45 degrees, towards the
  // barrel 0.08 m above it; no face is within snap_angle (0.5 rad). Pushing along the crossing jams the
  // box against the barrel; pushing square onto its left face (+x) is clear.
  CostGrid costs = corridor();
  const MovableObject b = box(5, 2.8, 0.4, 3.4, 1.4, 2.0);
  const MovableObject barrel = box(0, 2.8, 1.48, 3.4, 2.0, 0.0);
  markLethal(&costs, b, 0.25);
  markLethal(&costs, barrel, 0.25);
  const SearchGrid grid = buildSearchGrid(costs, { b }, {}, SearchGridParams());
  const Path path = { { 2.3, 0.2 }, { 3.5, 1.4 } };
  Eigen::Vector2d d;
  ASSERT_TRUE(pushDirection(grid, path, 5, b.footprint, 0.5, &d));  // no sweep check: the crossing itself
  EXPECT_GT(d.y(), 0.5);
  EXPECT_FALSE(sweepClear(grid, b.footprint, d, 0.5, 0.05)) << "control: the crossing jams";
  ASSERT_TRUE(pushDirection(grid, path, 5, b.footprint, 0.5, &d, 0.5, 0.05));
  EXPECT_NEAR(d.x(), 1.0, 1e-9);
  EXPECT_NEAR(d.y(), 0.0, 1e-9);
}

TEST(PathTools, AJammedPushDirectionIsNotTakenAgain)
{
  // A square box crossed diagonally, a little closer to +y; the box jammed when pushed +y (against
  // something the costmap does not show). The next push goes square onto the other face within 90
  // degrees (+x); with both jammed, no face is left and the crossing stays as it was.
  CostGrid costs = corridor();
  const MovableObject b = box(5, 2.8, 0.8, 3.2, 1.2, 2.0);
  markLethal(&costs, b, 0.25);
  const SearchGrid grid = buildSearchGrid(costs, { b }, {}, SearchGridParams());
  const Path path = { { 2.45, 0.55 }, { 3.55, 1.85 } };
  Eigen::Vector2d d;
  ASSERT_TRUE(pushDirection(grid, path, 5, b.footprint, 0.9, &d, 0.5, 0.05));
  EXPECT_NEAR(d.y(), 1.0, 1e-9) << "control: +y is the best-aligned face";
  const std::vector<Eigen::Vector2d> jammed_up = { Eigen::Vector2d(0.1, 0.995).normalized() };
  ASSERT_TRUE(pushDirection(grid, path, 5, b.footprint, 0.9, &d, 0.5, 0.05, jammed_up));
  EXPECT_NEAR(d.x(), 1.0, 1e-9);
  EXPECT_NEAR(d.y(), 0.0, 1e-9);
  const std::vector<Eigen::Vector2d> both = { Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(1.0, 0.0) };
  ASSERT_TRUE(pushDirection(grid, path, 5, b.footprint, 0.9, &d, 0.5, 0.05, both));
  EXPECT_GT(d.dot(Eigen::Vector2d(1.1, 1.3).normalized()), 0.99);
}

TEST(PathTools, AnObstacleRightAheadBlocksAPush)
{
  // A box 0.05 m above the wall band (lethal below y = 0.25 in the corridor): pushed -y it is held by the wall,
  // pushed +x it is free until a second (movable, so not lethal) box 0.1 m ahead of it, pushed +y it is free.
  CostGrid costs = corridor();
  const MovableObject b = box(5, 2.8, 0.3, 3.2, 0.7, 2.0);
  const MovableObject neighbour = box(6, 3.3, 0.3, 3.7, 0.7, 2.0);
  const SearchGrid grid = buildSearchGrid(costs, { b, neighbour }, {}, SearchGridParams());
  const std::vector<std::vector<Eigen::Vector2d>> others = { neighbour.footprint };
  const Eigen::Vector2d down(0.0, -1.0), right(1.0, 0.0), up(0.0, 1.0);
  EXPECT_TRUE(pushBlocked(grid, b.footprint, down, 0.15, 0.1, others)) << "the wall's far cells";
  EXPECT_TRUE(pushBlocked(grid, b.footprint, right, 0.15, 0.1, others)) << "the neighbour";
  EXPECT_FALSE(pushBlocked(grid, b.footprint, right, 0.15, 0.1, {})) << "control: no neighbour, nothing lethal";
  EXPECT_FALSE(pushBlocked(grid, b.footprint, right, 0.05, 0.1, others)) << "the neighbour is farther than 0.05 m";
  EXPECT_FALSE(pushBlocked(grid, b.footprint, up, 0.15, 0.1, others));
  EXPECT_FALSE(pushBlocked(grid, b.footprint, down, 0.0, 0.1, others)) << "0 = off";
}

TEST(PathTools, ASidewaysPushGoesToTheSideWithRoomNotIntoTheWallBesideTheBox)
{
  // The costmap's walls are one lethal row (inflated, free beyond). A box 0.04 m above the bottom wall row has
  // been pushed along the corridor (+x jammed, the redirect); the plan leans a little towards the wall, so
  // pushDirection picks the face towards it. Within footprint_margin the wall row is forgiven by sweepClear
  // (perceived hulls take in wall points), so both sides sweep clear; pushRoom sees the wall, and roomierSide
  // sends the push up, into the open corridor.
  CostGrid costs = corridor();
  for (int y = 0; y < costs.height; ++y)
  {
    for (int x = 0; x < costs.width; ++x)
    {
      const double wy = costs.cellCenter(Cell{ x, y }).y();
      if (wy < 0.2)
      {
        costs.cost[static_cast<size_t>(y) * costs.width + x] = kCostFree;  // outside the one-row wall
      }
    }
  }
  const MovableObject b = box(5, 2.8, 0.265, 3.3, 0.865, 2.0);
  const SearchGrid grid = buildSearchGrid(costs, { b }, {}, SearchGridParams());
  const Path path = { { 1.5, 0.62 }, { 4.5, 0.5 } };
  const Eigen::Vector2d down(0.0, -1.0), up(0.0, 1.0);
  EXPECT_TRUE(sweepClear(grid, b.footprint, down, 0.5, 0.1)) << "control: the wall row is within the margin";
  EXPECT_LT(pushRoom(grid, b.footprint, down, 1.0), 0.1);
  EXPECT_NEAR(pushRoom(grid, b.footprint, up, 1.0), 1.0, 1e-9);
  EXPECT_NEAR(pushRoom(grid, b.footprint, up, 1.6), 1.28, 1e-9) << "the top wall's first lethal row at y 2.275";
  Eigen::Vector2d d;
  const std::vector<Eigen::Vector2d> ahead = { Eigen::Vector2d(1.0, 0.0) };
  ASSERT_TRUE(pushDirection(grid, path, 5, b.footprint, 0.5, &d, 0.5, 0.1, ahead));
  EXPECT_NEAR(d.y(), -1.0, 1e-9) << "control: the side the plan leans to";
  EXPECT_NEAR(roomierSide(grid, b.footprint, d, 1.0, {}).y(), 1.0, 1e-9);
  EXPECT_NEAR(roomierSide(grid, b.footprint, up, 1.0, {}).y(), 1.0, 1e-9) << "up has the room already";
  EXPECT_NEAR(roomierSide(grid, b.footprint, d, 1.0, {}, { up }).y(), -1.0, 1e-9) << "up jammed";
}

TEST(PathTools, ABackOffStopsBeforeTheDiscReversesIntoAnObstacleBesideTheRayBehindIt)
{
  // random:66 (session 20): backing off from a heavy box, the robot (radius 0.25 m) at (2.03, 1.19) facing 53 degrees
  // reversed towards a vase not tracked as fragile then -- to the costmap a LIDAR blob, lethal cells of 0.08 m radius
  // round (1.88, 0.55), 0.26 m to the side of the ray behind the robot's centre -- and touched it after 0.45 m.
  CostGrid costs = corridor();
  const MovableObject vase = box(9, 1.83, 0.50, 1.93, 0.60, 0.0);
  markLethal(&costs, vase, 0.0);
  const MovableObject heavy = box(8, 2.15, 1.45, 2.65, 1.95, 0.0);  // the box it backs off from, touching the disc
  markLethal(&costs, heavy, 0.0);
  const SearchGrid grid = buildSearchGrid(costs, {}, {}, SearchGridParams());
  const Eigen::Vector2d heading(std::cos(53.0 * M_PI / 180.0), std::sin(53.0 * M_PI / 180.0));
  Eigen::Vector2d p(2.03, 1.19);
  EXPECT_FALSE(reverseBlocked(grid, p, heading, 0.25, 0.1, 0.05)) << "the box in front gets no nearer";
  EXPECT_FALSE(blockedAhead(grid, { p, p - 0.35 * heading }, 0, 0.35, 0)) << "control: the ray behind misses it";
  double reversed = 0.0;
  while (!reverseBlocked(grid, p, heading, 0.25, 0.1, 0.05) && reversed < 1.0)
  {
    p -= 0.02 * heading;
    reversed += 0.02;
  }
  const double gap = distanceToPolygon(p, vase.footprint) - 0.25;
  EXPECT_LT(reversed, 0.45) << "stopped before the disc reaches the vase";
  EXPECT_GT(gap, 0.0);
  EXPECT_LT(gap, 0.25) << "but not far from it: only the last steps are refused";
  // Along a wall (its lethal row 0.27 m below the centre) the disc reverses freely: the wall gets no nearer.
  const Eigen::Vector2d along(1.0, 0.0);
  EXPECT_FALSE(
      reverseBlocked(buildSearchGrid(corridor(), {}, {}, SearchGridParams()), { 3.0, 0.52 }, along, 0.25, 0.1, 0.05));
  SearchGrid no_costs = grid;
  no_costs.raw_cost.clear();
  EXPECT_FALSE(reverseBlocked(no_costs, p, heading, 0.25, 0.1, 0.05)) << "nothing known";
}

TEST(PathTools, ABackOffRefusedBesideAWallTurnsInPlaceUntilTheReverseLeadsAlongIt)
{
  // random:55 (session 22): wedged between the top wall and a heavy barrel, every back-off was refused ("obstacle
  // beside the rear of the robot, not backing off further") until the goal aborted "stuck". A geometry like its (from
  // the trajectory picture): facing down and to the right, reversing takes the rear into the wall. A disc turns in
  // place sweeping nothing new: turned to face along the wall it reverses along it.
  CostGrid costs = corridor();
  const MovableObject barrel = box(8, 2.05, 1.15, 2.55, 1.65, 0.0);  // in front of the robot, below to the right
  markLethal(&costs, barrel, 0.0);
  const SearchGrid grid = buildSearchGrid(costs, {}, {}, SearchGridParams());
  const Eigen::Vector2d p(1.95, 1.93);  // the rim 0.07 m below the top wall's lethal row
  const Eigen::Vector2d heading(std::cos(-40.0 * M_PI / 180.0), std::sin(-40.0 * M_PI / 180.0));
  BackOffCheck check;
  check.pushed_object = 8;
  ASSERT_NE(backOffRefusal(grid, p, heading, {}, check), nullptr) << "reversing up and to the left, into the wall";
  double turn = 0.0;
  ASSERT_TRUE(backOffTurn(grid, p, heading, {}, check, M_PI / 3.0, M_PI / 12.0, &turn));
  EXPECT_GT(turn, 0.0) << "to the left: turning right takes the rear further into the wall";
  EXPECT_LE(turn, 45.0 * M_PI / 180.0 + 1e-9) << "the smallest turn that frees the reverse";
  const Eigen::Vector2d turned(std::cos(-40.0 * M_PI / 180.0 + turn), std::sin(-40.0 * M_PI / 180.0 + turn));
  EXPECT_EQ(backOffRefusal(grid, p, turned, {}, check), nullptr);
  EXPECT_GT(turned.dot(heading), 0.5) << "the reverse still leads away from the barrel in front";
  // A vase where that reverse would lead refuses it, and the turns further left with it: the wall refuses those to the
  // right, so no turn frees the back-off.
  const MovableObject vase = box(9, 1.35, 1.75, 1.5, 1.9, 0.0);
  EXPECT_NE(backOffRefusal(grid, p, turned, { vase.footprint }, check), nullptr) << "the vase behind it";
  double fragile_turn = 0.0;
  EXPECT_FALSE(backOffTurn(grid, p, heading, { vase.footprint }, check, M_PI / 3.0, M_PI / 12.0, &fragile_turn));
  // Walled in all round, no turn frees it.
  CostGrid closed = corridor();
  markLethal(&closed, box(10, 1.5, 1.3, 1.62, 2.3, 0.0), 0.0);
  markLethal(&closed, box(11, 1.5, 1.3, 2.6, 1.62, 0.0), 0.0);
  EXPECT_FALSE(backOffTurn(buildSearchGrid(closed, {}, {}, SearchGridParams()), { 1.9, 1.93 }, heading, {}, check,
                           M_PI / 3.0, M_PI / 12.0, &turn));
  EXPECT_FALSE(backOffTurn(grid, p, heading, {}, check, M_PI / 3.0, 0.0, &turn)) << "no step, no turn";
}

TEST(PathTools, ABackOffRefusedAtEveryTurnFacesTheRobotAwayFromWhatItsRimTouches)
{
  // random:97 (session 28): stopped beside a heavy barrel (up and to the right of it) with the bottom wall below, the
  // robot faced 117 degrees; the approach's arc (a heading error just under rotate_in_place_angle, radius 0.21 m)
  // pressed its rim into the barrel, the wheels stalled at the current limit, and every back-off was refused at every
  // turn, for 50-60 s. Turned in place to the escape heading, a move forward leads off both.
  CostGrid costs = corridor();
  const MovableObject barrel = box(8, 2.01, 0.73, 2.5, 1.2, 0.0);  // its corner 0.28 m from the centre, at 41 degrees
  markLethal(&costs, barrel, 0.0);
  const SearchGrid grid = buildSearchGrid(costs, {}, {}, SearchGridParams());
  const Eigen::Vector2d p(1.8, 0.55);  // the bottom wall's lethal row 0.325 m below the centre
  const Eigen::Vector2d heading(std::cos(117.0 * M_PI / 180.0), std::sin(117.0 * M_PI / 180.0));
  BackOffCheck check;
  ASSERT_NE(backOffRefusal(grid, p, heading, {}, check), nullptr) << "reversing down and to the right, into the wall";
  double turn = 0.0;
  ASSERT_FALSE(backOffTurn(grid, p, heading, {}, check, M_PI / 3.0, M_PI / 12.0, &turn)) << "no turn frees it";
  Eigen::Vector2d away;
  ASSERT_TRUE(escapeHeading(grid, p, check.reach, &away));
  EXPECT_NEAR(away.norm(), 1.0, 1e-9);
  const double bearing = std::atan2(away.y(), away.x()) * 180.0 / M_PI;
  EXPECT_GT(bearing, 135.0) << "past 90 degrees from the barrel's corner (41 degrees)";
  EXPECT_LT(bearing, 165.0) << "and from the wall's cells below (to 248 degrees)";
  forEachCellNear(grid, { p }, check.reach,
                  [&](const Cell& c, double d)
                  {
                    if (d < check.reach && obstacleAt(grid, c))
                    {
                      EXPECT_LT((grid.cellCenter(c) - p).dot(away), 0.0) << "a move forward leads off every one";
                    }
                  });
  EXPECT_LT(away.dot(heading), std::cos(15.0 * M_PI / 180.0)) << "facing 117 degrees, the arc pressed the barrel";
  // Beside the wall alone, straight off it.
  Eigen::Vector2d off_wall;
  ASSERT_TRUE(escapeHeading(buildSearchGrid(corridor(), {}, {}, SearchGridParams()), p, check.reach, &off_wall));
  EXPECT_GT(off_wall.y(), 0.99);
  Eigen::Vector2d none;
  EXPECT_FALSE(escapeHeading(grid, { 3.5, 1.25 }, check.reach, &none)) << "nothing within reach mid-corridor";
  EXPECT_FALSE(escapeHeading(grid, p, 0.0, &none)) << "no reach";
  SearchGrid no_costs = grid;
  no_costs.raw_cost.clear();
  EXPECT_FALSE(escapeHeading(no_costs, p, check.reach, &none)) << "nothing known";
}

TEST(PathTools, ARedirectTakesOnlyASideTheRobotCanStandBehind)
{
  // random:98 (session 19): pushed onto the goal along the corridor, a box near the bottom wall was redirected up,
  // the side with room; the robot would have stood below it, beyond the wall (unknown there, so "free"), found no
  // path to it four times and pushed the box on along the plan, onto the goal. A side is taken only where the robot
  // can get to its pre-push pose, as the node checks it (prePushPose, then A* from the robot to the run-up).
  CostGrid costs = corridor();
  for (int y = 0; y < costs.height; ++y)
  {
    for (int x = 0; x < costs.width; ++x)
    {
      if (costs.cellCenter(Cell{ x, y }).y() < 0.2)
      {
        costs.cost[static_cast<size_t>(y) * costs.width + x] = kCostUnknown;  // beyond the one-row wall
      }
    }
  }
  SearchGridParams sp;
  sp.allow_unknown = true;  // as the node plans
  AStarPlanner planner;
  const Eigen::Vector2d ahead(1.0, 0.0), up(0.0, 1.0), down(0.0, -1.0);
  // The plan leans a little towards the wall beside the box (as in random:98), so that pushDirection offers a side.
  const auto redirect =
      [&](const MovableObject& b, const Eigen::Vector2d& robot, double lean, bool check_stand, Eigen::Vector2d* out)
  {
    CostGrid marked = costs;
    markLethal(&marked, b, 0.0);
    const SearchGrid grid = buildSearchGrid(marked, { b }, {}, sp);
    const Path path = { { 1.0, robot.y() - lean }, { 5.5, robot.y() + lean } };
    Eigen::Vector2d side;
    EXPECT_TRUE(pushDirection(grid, path, b.id, b.footprint, 0.5, &side, 0.5, 0.1, { ahead }));
    const auto standable = [&](const Eigen::Vector2d& d)
    {
      if (!check_stand)
      {
        return true;
      }
      const PrePush pre = prePushPose(grid, pushLine(b.footprint, d), 0.25, 0.5, 0.15);
      planner.invalidate();
      const PlanResult r = planner.plan(grid, robot, pre.run_up);
      return pre.free && r.status == PlanStatus::kSuccess && !r.goal_escaped;
    };
    return redirectSide(grid, b.footprint, ahead, side, 0.5, 0.1, 1.0, 0.2, {}, { ahead }, standable, out);
  };
  // Near the bottom wall: up has the room, but its pre-push pose lies beyond the wall; down sweeps into the wall.
  const MovableObject low = box(5, 2.8, 0.55, 3.3, 1.05, 2.0);
  Eigen::Vector2d d;
  ASSERT_TRUE(redirect(low, { 2.45, 0.8 }, -0.1, false, &d)) << "control: without the stand check, up";
  EXPECT_NEAR(d.y(), 1.0, 1e-9);
  EXPECT_FALSE(redirect(low, { 2.45, 0.8 }, -0.1, true, &d)) << "nowhere the robot gets to: the push carries on";
  // Near the top wall: down has the room but its pre-push pose (above the box) is in the wall's band; up has 0.5 m of
  // room and a place below the box the robot gets to: the other side is taken.
  const MovableObject high = box(6, 2.8, 1.2, 3.3, 1.7, 2.0);
  ASSERT_TRUE(redirect(high, { 2.45, 1.45 }, 0.1, false, &d));
  EXPECT_NEAR(d.y(), -1.0, 1e-9) << "control: the roomier side";
  ASSERT_TRUE(redirect(high, { 2.45, 1.45 }, 0.1, true, &d));
  EXPECT_NEAR(d.y(), 1.0, 1e-9);
  EXPECT_FALSE(redirectSide(
      buildSearchGrid(costs, { high }, {}, sp), high.footprint, ahead, ahead, 0.5, 0.1, 1.0, 0.2, {}, {},
      [](const Eigen::Vector2d&) { return true; }, &d))
      << "the way it is pushed already is no redirect";
}

TEST(PathTools, APrePushPoseBesideAWallKeepsTheRobotOffIt)
{
  // paper_2: a light box 0.5 x 0.6 m stands 0.02 m above the wall's lethal row. Pushed +x, the pre-push pose on its
  // centre line leaves the robot's rim 0.1 m off the wall, and turning in behind the box the robot scraped it. With
  // keep_off (robot radius + 0.15 m) the pose slides up by 0.075 m, within a quarter of the box's width.
  CostGrid costs = corridor();
  const MovableObject b = box(5, 2.8, 0.27, 3.3, 0.87, 2.0);
  const SearchGrid grid = buildSearchGrid(costs, { b }, {}, SearchGridParams());
  const Eigen::Vector2d right(1.0, 0.0), up(0.0, 1.0);
  const PushLine line = pushLine(b.footprint, right);
  EXPECT_NEAR(line.half_width, 0.3, 1e-9);
  EXPECT_NEAR(pushLine(b.footprint, up).half_width, 0.25, 1e-9);
  const Eigen::Vector2d behind = line.centroid - right * (line.back + 0.25 + 0.5);
  EXPECT_DOUBLE_EQ(freeLateralOffset(grid, behind, up, 0.25), 0.0) << "control: a free cell already";
  EXPECT_FALSE(clearOfLethal(grid, behind, 0.4)) << "the wall's lethal row 0.345 m below";
  EXPECT_TRUE(clearOfLethal(grid, behind, 0.3));
  const double offset = freeLateralOffset(grid, behind, up, 0.5 * line.half_width, 0.4);
  EXPECT_NEAR(offset, 0.075, 1e-9);
  EXPECT_TRUE(clearOfLethal(grid, behind + offset * up, 0.4));
  // Too little room for it (a quarter of a narrow object's width): none, and the node keeps the plain offset.
  EXPECT_TRUE(std::isnan(freeLateralOffset(grid, behind, up, 0.05, 0.4)));
  SearchGrid no_costs = grid;
  no_costs.raw_cost.clear();
  EXPECT_TRUE(clearOfLethal(no_costs, behind, 0.4)) << "nothing known is lethal";
}

TEST(PathTools, APrePushPoseShortensItsRunUpWhenANeighbourStandsBehind)
{
  // A 0.4 m box pushed +x: the full run-up (0.5 m) puts the robot at x 2.25, inside the zone of a second box right
  // behind it; half the run-up (x 2.5) is clear of both zones. Control: alone, the full run-up; with no room even
  // for a quarter of it, nowhere (the pose reported is the full run-up's, on the centroid's line).
  CostGrid costs = corridor();
  const MovableObject a = box(5, 3.0, 1.0, 3.4, 1.4, 2.0);
  const MovableObject behind = box(6, 1.9, 1.0, 2.2, 1.4, 2.0);
  const Eigen::Vector2d right(1.0, 0.0);
  const PushLine line = pushLine(a.footprint, right);
  const SearchGrid alone = buildSearchGrid(costs, { a }, {}, SearchGridParams());
  const PrePush free = prePushPose(alone, line, 0.25, 0.5, 0.15);
  ASSERT_TRUE(free.free);
  EXPECT_NEAR(free.run_up.x(), 2.25, 1e-9);
  EXPECT_NEAR(free.run_up.y(), 1.2, 1e-9);
  EXPECT_NEAR(free.centre.y(), 1.2, 1e-9);
  const SearchGrid pair = buildSearchGrid(costs, { a, behind }, {}, SearchGridParams());
  Cell c;
  ASSERT_TRUE(pair.worldToCell(free.run_up, &c));
  EXPECT_NE(pair.zoneAt(c), 0) << "the full run-up stands in the neighbour's zone";
  const PrePush shorter = prePushPose(pair, line, 0.25, 0.5, 0.15);
  ASSERT_TRUE(shorter.free);
  EXPECT_NEAR(shorter.run_up.x(), 2.5, 1e-9) << "half the run-up";
  ASSERT_TRUE(pair.worldToCell(shorter.run_up, &c));
  EXPECT_EQ(pair.zoneAt(c), 0u);
  const MovableObject close = box(7, 1.9, 1.0, 2.55, 1.4, 2.0);
  const SearchGrid tight = buildSearchGrid(costs, { a, close }, {}, SearchGridParams());
  const PrePush none = prePushPose(tight, line, 0.25, 0.5, 0.15);
  EXPECT_FALSE(none.free);
  EXPECT_NEAR(none.run_up.x(), 2.25, 1e-9);
  EXPECT_NEAR(none.centre.y(), line.centroid.y(), 1e-9);
}

TEST(PathTools, PushRoomStopsAtAMovableNeighbourTheCostmapDoesNotShow)
{
  // A box in the lower half of the corridor with a second movable box 0.2 m ahead (+x) and a third 0.15 m above
  // it: movable objects are not lethal in the raw costmap, so only their footprints show how far the box can go.
  CostGrid costs = corridor();
  const MovableObject b = box(5, 2.8, 0.5, 3.2, 0.9, 2.0);
  const MovableObject ahead = box(6, 3.4, 0.45, 3.8, 0.95, 2.0);
  const MovableObject touching = box(7, 3.15, 0.5, 3.6, 0.9, 2.0);
  const SearchGrid grid = buildSearchGrid(costs, { b, ahead }, {}, SearchGridParams());
  const Eigen::Vector2d right(1.0, 0.0);
  EXPECT_TRUE(sweepMeets(grid, b.footprint, right, 0.5, { ahead.footprint }));
  EXPECT_FALSE(sweepMeets(grid, b.footprint, right, 0.15, { ahead.footprint })) << "0.2 m away";
  EXPECT_FALSE(sweepMeets(grid, b.footprint, Eigen::Vector2d(0.0, 1.0), 0.5, { ahead.footprint }));
  EXPECT_NEAR(pushRoom(grid, b.footprint, right, 1.0, { ahead.footprint }), 0.1, 1e-9);
  const MovableObject above = box(8, 2.8, 1.05, 3.2, 1.4, 2.0);
  const Eigen::Vector2d up(0.0, 1.0), down(0.0, -1.0);
  EXPECT_NEAR(pushRoom(grid, b.footprint, up, 1.0, { above.footprint }), 0.1, 1e-9);
  EXPECT_NEAR(roomierSide(grid, b.footprint, up, 1.0, { above.footprint }).y(), -1.0, 1e-9)
      << "0.2 m down to the wall row beats 0.1 m up to the neighbour";
  EXPECT_NEAR(roomierSide(grid, b.footprint, down, 1.0, {}).y(), 1.0, 1e-9) << "control: no neighbour above";
  EXPECT_TRUE(sweepMeets(grid, b.footprint, right, 0.05, { touching.footprint })) << "overlapping already";
}

TEST(PathTools, ABackOffStopsBeforeTheDiscReversesIntoAFragileObjectBesideItsRear)
{
  // random:66: backing off from a heavy box, the robot (radius 0.25 m) at (1.84, -0.57) facing 53 degrees, a vase of
  // 0.08 m radius at (1.88, -0.95) behind and to the right of it, 0.05 m from the disc. The ray behind the centre
  // passes 0.18 m from the vase; the disc reversing 0.1 m touches it.
  std::vector<Eigen::Vector2d> vase;
  for (int i = 0; i < 16; ++i)
  {
    const double a = 2.0 * M_PI * i / 16.0;
    vase.emplace_back(1.88 + 0.08 * std::cos(a), -0.95 + 0.08 * std::sin(a));
  }
  const std::vector<std::vector<Eigen::Vector2d>> fragile = { vase };
  const Eigen::Vector2d robot(1.84, -0.57);
  const double yaw = 0.93;
  const Eigen::Vector2d heading(std::cos(yaw), std::sin(yaw));
  EXPECT_TRUE(reverseApproaches(robot, heading, 0.25, 0.35, fragile, 0.1));
  EXPECT_TRUE(reverseApproaches(robot, heading, 0.25, 0.35, fragile, 0.01)) << "it would touch it";
  EXPECT_FALSE(reverseApproaches(robot, heading, 0.25, 0.35, fragile, 0.0)) << "clearance 0: off";
  EXPECT_FALSE(reverseApproaches(robot, -heading, 0.25, 0.35, fragile, 0.1)) << "facing the other way: away from it";
  EXPECT_FALSE(reverseApproaches(robot, heading, 0.25, 0.35, {}, 0.1)) << "no fragile object";
  // 0.65 m from it, reversing 0.35 m towards it stays 0.3 m away: free to back off, unless the clearance is more.
  EXPECT_FALSE(reverseApproaches(Eigen::Vector2d(1.88, 0.03), Eigen::Vector2d(0.0, 1.0), 0.25, 0.35, fragile, 0.1));
  EXPECT_TRUE(reverseApproaches(Eigen::Vector2d(1.88, 0.03), Eigen::Vector2d(0.0, 1.0), 0.25, 0.35, fragile, 0.35));
}

TEST(PathTools, APushTowardsAFragileObjectIsSeenBeforeItGetsNearerThanTheClearance)
{
  // A 0.4 m box with a vase (0.2 m square) 0.4 m ahead of it (+x), its lower edge 0.05 m above the box's upper one (the
  // box's corner leads): random:93, where a pushed box drove a vase 7.8 cm.
  const MovableObject b = box(5, 2.0, 0.5, 2.4, 0.9, 2.0);
  const MovableObject vase = box(6, 2.8, 0.95, 3.0, 1.15, 2.0);
  EXPECT_NEAR(footprintGap(b.footprint, vase.footprint), std::hypot(0.4, 0.05), 1e-9);
  EXPECT_EQ(footprintGap(b.footprint, b.footprint), 0.0);
  const Eigen::Vector2d right(1.0, 0.0), left(-1.0, 0.0), down(0.0, -1.0);
  const std::vector<std::vector<Eigen::Vector2d>> fragile = { vase.footprint };
  EXPECT_EQ(sweepApproaches(b.footprint, right, 0.2, fragile, 0.15), -1) << "0.2 m on it is still 0.2 m away";
  EXPECT_EQ(sweepApproaches(b.footprint, right, 0.3, fragile, 0.15), 0) << "0.3 m on, 0.1 m away";
  EXPECT_EQ(sweepApproaches(b.footprint, left, 1.0, fragile, 0.6), -1) << "pushed away from it";
  EXPECT_EQ(sweepApproaches(b.footprint, down, 1.0, fragile, 0.6), -1) << "pushed past it, not nearer";
  EXPECT_EQ(sweepApproaches(b.footprint, right, 0.0, fragile, 0.6), -1) << "distance 0: off";
  // Standing 0.1 m from it already: a push along it (nearer) stops, one away from it does not.
  const MovableObject beside = box(7, 2.3, 0.5, 2.7, 0.9, 2.0);
  EXPECT_EQ(sweepApproaches(beside.footprint, right, 0.05, fragile, 0.15), 0);
  EXPECT_EQ(sweepApproaches(beside.footprint, down, 0.2, fragile, 0.15), -1);
  // Touching it (the footprints overlap by 5 cm): towards it stops, away from it does not.
  const MovableObject touching = box(8, 2.45, 0.6, 2.85, 1.0, 2.0);
  EXPECT_EQ(footprintGap(touching.footprint, vase.footprint), 0.0);
  EXPECT_EQ(sweepApproaches(touching.footprint, right, 0.2, fragile, 0.15), 0);
  EXPECT_EQ(sweepApproaches(touching.footprint, left, 0.2, fragile, 0.15), -1);
  // A point (the goal) 0.6 m ahead of the box: pushed 0.5 m on it comes within 0.3 m of it; pushed up, it does not.
  const std::vector<std::vector<Eigen::Vector2d>> goal = { { Eigen::Vector2d(3.0, 0.7) } };
  EXPECT_NEAR(footprintGap(b.footprint, goal[0]), 0.6, 1e-9);
  EXPECT_EQ(sweepApproaches(b.footprint, right, 0.5, goal, 0.3), 0);
  EXPECT_EQ(sweepApproaches(b.footprint, right, 0.2, goal, 0.3), -1);
  EXPECT_EQ(sweepApproaches(b.footprint, Eigen::Vector2d(0.0, 1.0), 0.5, goal, 0.3), -1);
}

TEST(PathTools, AnObjectBesideAFragileOneIsKeptAwayFromToo)
{
  // random:121: a trolley pushed into a trash can 0.13 m from a vase moved the vase.
  const std::vector<std::vector<Eigen::Vector2d>> vase{ box(4, 2.0, 1.0, 2.2, 1.2, 0.0).footprint };
  const std::vector<std::vector<Eigen::Vector2d>> others{
    box(1, 1.4, 1.0, 1.87, 1.3, 0.0).footprint,  // 0.13 m left of the vase
    box(2, 0.5, 1.0, 0.9, 1.3, 0.0).footprint,   // 1.1 m away
    box(3, 2.3, 1.0, 2.6, 1.2, 0.0).footprint,   // 0.1 m right of it
  };
  EXPECT_EQ(besideFragile(others, vase, 0.15), (std::vector<size_t>{ 0, 2 }));
  EXPECT_EQ(besideFragile(others, vase, 0.05), std::vector<size_t>());
  EXPECT_TRUE(besideFragile(others, {}, 0.15).empty());
  // Pushed right, the trolley (0.3 m left of the trash can) comes within the clearance of the trash can.
  const std::vector<Eigen::Vector2d> trolley = box(2, 0.6, 1.0, 1.1, 1.3, 0.0).footprint;
  std::vector<std::vector<Eigen::Vector2d>> keep = vase;
  keep.push_back(others[0]);
  EXPECT_EQ(sweepApproaches(trolley, Eigen::Vector2d(1.0, 0.0), 0.2, keep, 0.15), 1);
  EXPECT_EQ(sweepApproaches(trolley, Eigen::Vector2d(1.0, 0.0), 0.2, vase, 0.15), -1);
}

TEST(SearchGrid, AFragileKeepOutIsNeverAPushedObjectsOwnLethalCells)
{
  // A vase 0.35 m above a box: its 0.3 m keep-out (lethal in the costmap) ends 0.05 m above the box, within
  // footprint_margin of it, so those cells pass for the box's own. A robot centre inside the box 0.525 m below the
  // vase touches no other lethal cell, yet its rim would be 0.275 m from the vase, inside the keep-out (random:174:
  // a rim grazed a vase while pushing). Blocked with its keep_out, the vase closes that cell; the box's far side
  // stays open.
  CostGrid costs = corridor();
  const MovableObject b = box(5, 2.8, 0.6, 3.2, 1.0, 2.0);
  MovableObject vase = box(9, 2.9, 1.35, 3.1, 1.55, 0.0);
  markLethal(&costs, b, 0.25);
  markLethal(&costs, vase, 0.25, 0.3);
  Cell near_vase, far_side;
  ASSERT_TRUE(costs.worldToCell(Eigen::Vector2d(3.0, 0.825), &near_vase));
  ASSERT_TRUE(costs.worldToCell(Eigen::Vector2d(3.0, 0.675), &far_side));
  const SearchGrid without = buildSearchGrid(costs, { b }, { vase }, SearchGridParams());
  EXPECT_EQ(without.factorAt(near_vase), 1.0f);  // the hole, with the vase blocked by the robot's radius only
  vase.keep_out = 0.3;
  const SearchGrid with = buildSearchGrid(costs, { b }, { vase }, SearchGridParams());
  EXPECT_FALSE(with.factorAt(near_vase) < kBlocked);
  EXPECT_EQ(with.factorAt(far_side), 1.0f);
  EXPECT_EQ(with.objectAt(costs.cellCenter(far_side)), 5u);
}

TEST(SearchGrid, TooHeavyNeighbourDoesNotCloseTheMovableZone)
{
  // Perceived footprints of two neighbouring boxes overlap by 0.2 m; the upper one is too heavy. Blocked as a
  // fragile/unmovable object it closes the lower box's interior; as a heavy object it yields the cells
  // nearer to the movable footprint.
  CostGrid costs = corridor();
  const MovableObject light = box(5, 2.8, 0.25, 3.2, 1.5, 2.0);
  const MovableObject heavy = box(6, 2.8, 1.3, 3.2, 2.25, 2.0);
  markLethal(&costs, light, 0.25);
  markLethal(&costs, heavy, 0.25);
  const Eigen::Vector2d p(3.0, 1.2);  // inside the light box, 0.1 m from the heavy one
  const SearchGrid blocked = buildSearchGrid(costs, { light }, { heavy }, SearchGridParams());
  const SearchGrid yielded = buildSearchGrid(costs, { light }, {}, SearchGridParams(), { heavy });
  Cell c, in_heavy;
  ASSERT_TRUE(blocked.worldToCell(p, &c));
  ASSERT_TRUE(blocked.worldToCell(Eigen::Vector2d(3.0, 1.8), &in_heavy));
  EXPECT_FALSE(blocked.factorAt(c) < kBlocked);
  EXPECT_EQ(yielded.factorAt(c), 1.0f);
  EXPECT_EQ(yielded.objectAt(p), 5u);
  EXPECT_FALSE(yielded.factorAt(in_heavy) < kBlocked);
}

TEST(PathTools, PushLineGoesThroughTheCentroidSquareOntoAFace)
{
  CostGrid costs = corridor();
  const MovableObject b = box(5, 2.8, 0.8, 3.2, 1.4, 2.0);
  markLethal(&costs, b, 0.25);
  const SearchGrid grid = buildSearchGrid(costs, { b }, {}, SearchGridParams());
  // The plan crosses the box slightly diagonally, near its upper corner.
  const Path path = { { 1.5, 1.2 }, { 3.6, 1.45 }, { 5.0, 1.45 } };
  Eigen::Vector2d d;
  ASSERT_TRUE(pushDirection(grid, path, 5, b.footprint, 0.5, &d));
  EXPECT_NEAR(d.x(), 1.0, 1e-9);  // square onto the box's left face
  EXPECT_NEAR(d.y(), 0.0, 1e-9);
  ASSERT_TRUE(pushDirection(grid, path, 5, b.footprint, 0.0, &d));  // no snapping: the crossing itself
  EXPECT_GT(d.y(), 0.05);
  EXPECT_NEAR(d.norm(), 1.0, 1e-9);
  const PushLine line = pushLine(b.footprint, Eigen::Vector2d(1.0, 0.0));
  EXPECT_NEAR(line.centroid.x(), 3.0, 1e-9);
  EXPECT_NEAR(line.centroid.y(), 1.1, 1e-9);
  EXPECT_NEAR(line.back, 0.2, 1e-9);
  EXPECT_NEAR(line.front, 0.2, 1e-9);
  EXPECT_FALSE(pushDirection(grid, { { 1.0, 1.2 }, { 1.5, 1.2 } }, 5, b.footprint, 0.5, &d));  // never crosses
  // A pre-push pose in the wall's inscribed band slides up to the nearest free cell outside the zone.
  const double offset = freeLateralOffset(grid, { 2.0, 0.45 }, { 0.0, 1.0 }, 0.25);
  EXPECT_GT(offset, 0.0);
  EXPECT_LE(offset, 0.1);
  EXPECT_DOUBLE_EQ(freeLateralOffset(grid, { 2.0, 1.1 }, { 0.0, 1.0 }, 0.25), 0.0);
  EXPECT_TRUE(std::isnan(freeLateralOffset(grid, { 2.0, 0.1 }, { 0.0, 1.0 }, 0.1)));  // deep in the wall
  // The first waypoint after the crossing; a path ending inside the zone has none.
  EXPECT_EQ(zoneExitIndex(grid, path, 5), 1u);  // the first segment crosses the zone
  EXPECT_EQ(zoneExitIndex(grid, { { 1.5, 1.2 }, { 3.0, 1.2 } }, 5), 2u);
  EXPECT_EQ(zoneExitIndex(grid, { { 1.5, 1.2 }, { 2.7, 1.2 }, { 3.0, 1.2 }, { 3.6, 1.2 } }, 5), 3u);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

TEST(PathTools, PeekViewsStandBesideTheObjectAndSeePastWhatItHidesFromBehind)
{
  // A 0.6 x 0.4 m box turned 20 degrees, pushed along +x: from behind it (the pre-push side) the object hides the push
  // line ahead of it; from the places beside it the line of sight to the look point passes it.
  const double a = 20.0 * M_PI / 180.0;
  const Eigen::Vector2d c(2.0, 1.0), u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
  const std::vector<Eigen::Vector2d> box = { c + 0.3 * u + 0.2 * v, c - 0.3 * u + 0.2 * v, c - 0.3 * u - 0.2 * v,
                                             c + 0.3 * u - 0.2 * v };
  const Eigen::Vector2d d(1.0, 0.0);
  const double radius = 0.25, clearance = 0.15;
  const PeekViews views = peekViews(box, d, radius, clearance, 1.0);
  const PushLine line = pushLine(box, d);
  EXPECT_NEAR(views.look.x(), line.centroid.x() + line.front + 1.0, 1e-9);
  EXPECT_NEAR(views.look.y(), line.centroid.y(), 1e-9);
  const auto hidden = [&](const Eigen::Vector2d& from)
  {
    for (int k = 0; k <= 100; ++k)
    {
      if (distanceToPolygon(from + (views.look - from) * (k / 100.0), box) < 1e-6)
      {
        return true;
      }
    }
    return false;
  };
  ASSERT_EQ(views.from.size(), 4u) << "front and centroid level, near and 0.25 m out, all see past it";
  EXPECT_NEAR(views.from[0][0].x(), line.centroid.x() + line.front, 1e-9) << "level with the front face first";
  EXPECT_NEAR(views.from[2][0].x(), line.centroid.x(), 1e-9) << "then level with the centroid";
  for (size_t k = 0; k < views.from.size(); ++k)
  {
    EXPECT_GT(views.from[k][0].y(), line.centroid.y()) << "left of the push line first";
    EXPECT_LT(views.from[k][1].y(), line.centroid.y());
    for (const Eigen::Vector2d& from : views.from[k])
    {
      const double gap = distanceToPolygon(from, box) - radius;
      EXPECT_GE(gap, clearance + (k % 2 == 1 ? 0.25 : 0.0) - 1e-9) << "the rim clearance off the side";
      EXPECT_FALSE(hidden(from));
    }
  }
  EXPECT_NEAR(distanceToPolygon(views.from[0][0], box) - radius, clearance, 0.1);
  EXPECT_TRUE(hidden(line.centroid - d * (line.back + radius + 0.5))) << "control: the view from the run-up";
}
