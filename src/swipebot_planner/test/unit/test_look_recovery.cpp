// The look recovery's relaxed search and view point: where to look at the obstacle that closes the way (ROS-free).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "swipebot_planner/astar_planner.h"
#include "swipebot_planner/look_recovery.h"
#include "test_grids.h"

using namespace swipebot_planner;
using namespace swipebot_planner::test;

namespace
{
const Eigen::Vector2d kRobot(0.5, 1.25), kGoal(5.5, 1.25);

/** The corridor() closed at x 3.0..3.2 by an obstacle the costmap knows only as lethal cells (no tracked object),
 *  inflated by the robot's radius. */
PlanningWorld closedCorridor()
{
  PlanningWorld world;
  world.costs = corridor(6.0);
  markLethal(&world.costs, box(0, 3.0, 0.0, 3.2, 2.5, 0.0), 0.25);
  return world;
}

/** The corridor() with 1.5 m of unseen space above its top wall (as the costmap has it beyond a wall), which the
 *  planner may enter (allow_unknown). */
PlanningWorld corridorUnseenAbove()
{
  PlanningWorld world;
  const CostGrid lane = corridor(6.0);
  world.costs = lane;
  world.costs.height = lane.height + 30;
  world.costs.cost.resize(static_cast<size_t>(world.costs.width) * world.costs.height, kCostUnknown);
  world.params.allow_unknown = true;
  return world;
}

/** A* on grid from start to goal; the cell centres, from start itself, in *path. */
PlanStatus plan(const SearchGrid& grid, const Eigen::Vector2d& start, const Eigen::Vector2d& goal, Path* path)
{
  AStarPlanner planner;
  const PlanResult result = planner.plan(grid, start, goal);
  if (result.status == PlanStatus::kSuccess)
  {
    *path = cellsToPath(grid, result.cells);
    path->front() = start;
  }
  return result.status;
}
}  // namespace

TEST(LookRecovery, TheRelaxedWayCrossesTheObstacleAndIsLookedAtFromAMetreShortOfIt)
{
  const PlanningWorld world = closedCorridor();
  const LookRecoveryParams params;
  Path path;
  ASSERT_EQ(plan(buildSearchGrid(world.costs, {}, {}, world.params), kRobot, kGoal, &path), PlanStatus::kNoPath)
      << "the planner's own grid is closed";
  const SearchGrid relaxed = relaxedGrid(world, {}, params);
  ASSERT_EQ(plan(relaxed, kRobot, kGoal, &path), PlanStatus::kSuccess) << "the relaxed search crosses it";
  ObstacleView view;
  ASSERT_TRUE(obstacleView(world, relaxed, path, params, &view));
  EXPECT_GE(view.look.x(), 3.0);
  EXPECT_LE(view.look.x(), 3.05) << "the first lethal cell the way crosses, not one past it";
  EXPECT_NEAR(view.look.y(), 1.25, 0.5);
  EXPECT_NEAR((view.from - view.look).norm(), params.view_distance, 0.05) << "a metre short of it";
  EXPECT_LT(view.from.x(), 2.75) << "outside the obstacle's inscribed cells";
  Path there;
  EXPECT_EQ(plan(buildSearchGrid(world.costs, {}, {}, world.params), kRobot, view.from, &there), PlanStatus::kSuccess)
      << "the view point is open in the planner's own grid";
}

TEST(LookRecovery, ARobotNearerThanTheViewDistanceLooksFromWhereItStands)
{
  const PlanningWorld world = closedCorridor();
  const LookRecoveryParams params;
  const Eigen::Vector2d robot(2.4, 1.25);
  Path path;
  const SearchGrid relaxed = relaxedGrid(world, {}, params);
  ASSERT_EQ(plan(relaxed, robot, kGoal, &path), PlanStatus::kSuccess);
  ObstacleView view;
  ASSERT_TRUE(obstacleView(world, relaxed, path, params, &view));
  EXPECT_EQ(view.from, robot);
}

TEST(LookRecovery, AGoalInAnObstacleIsLookedAtFromAMetreShortOfItsNearFace)
{
  // A box on the goal beyond where the camera classifies it: lethal cells only (no tracked object), the goal in them.
  PlanningWorld world;
  world.costs = corridor(6.0);
  markLethal(&world.costs, box(0, 3.0, 0.8, 3.5, 1.7, 0.0), 0.25);
  const Eigen::Vector2d goal(3.15, 1.25);  // nearer the near face: the cheapest crossing is from this side
  const LookRecoveryParams params;
  Path path;
  ASSERT_EQ(plan(buildSearchGrid(world.costs, {}, {}, world.params), kRobot, goal, &path), PlanStatus::kGoalOccupied)
      << "the planner's own grid has the goal in an obstacle";
  const SearchGrid relaxed = relaxedGrid(world, {}, params);
  ASSERT_EQ(plan(relaxed, kRobot, goal, &path), PlanStatus::kSuccess) << "the relaxed search reaches the goal";
  ObstacleView view;
  ASSERT_TRUE(obstacleView(world, relaxed, path, params, &view));
  EXPECT_GE(view.look.x(), 3.0);
  EXPECT_LE(view.look.x(), 3.05) << "the block's near face, where the way first meets it";
  EXPECT_NEAR((view.from - view.look).norm(), params.view_distance, 0.05) << "a metre short of it";
  // Looked at, the goal's cell lies within looked_radius of it: lethal again, the next relaxed search ends there.
  EXPECT_EQ(plan(relaxedGrid(world, { view.look }, params), kRobot, goal, &path), PlanStatus::kGoalOccupied);
}

TEST(LookRecovery, AnObstacleLookedAtStaysClosed)
{
  const PlanningWorld world = closedCorridor();
  LookRecoveryParams params;
  params.looked_radius = 0.5;
  std::vector<Eigen::Vector2d> looked;
  for (double y = 0.0; y <= 2.5; y += 0.4)
  {
    looked.emplace_back(3.1, y);  // the whole obstacle (and the walls beside it) looked at
  }
  Path path;
  EXPECT_EQ(plan(relaxedGrid(world, looked, params), kRobot, kGoal, &path), PlanStatus::kNoPath);
  // Control: one look at its middle leaves its ends to cross and look at next, away from the first.
  ASSERT_EQ(plan(relaxedGrid(world, { Eigen::Vector2d(3.1, 1.25) }, params), kRobot, kGoal, &path),
            PlanStatus::kSuccess);
  ObstacleView view;
  ASSERT_TRUE(obstacleView(world, relaxedGrid(world, { Eigen::Vector2d(3.1, 1.25) }, params), path, params, &view));
  EXPECT_GT((view.look - Eigen::Vector2d(3.1, 1.25)).norm(), params.looked_radius);
}

TEST(LookRecovery, AFragileObjectStaysBlocked)
{
  PlanningWorld world;
  world.costs = corridor(6.0);
  MovableObject vases = box(7, 3.0, 0.0, 3.2, 2.5, 0.0);  // fragile, tracked: classified, never crossed
  vases.keep_out = 0.3;
  markLethal(&world.costs, vases, 0.25, vases.keep_out);
  const LookRecoveryParams params;
  Path path;
  ASSERT_EQ(plan(relaxedGrid(world, {}, params), kRobot, kGoal, &path), PlanStatus::kSuccess)
      << "control: untracked, the same cells are crossed";
  world.blocked = { vases };
  EXPECT_EQ(plan(relaxedGrid(world, {}, params), kRobot, kGoal, &path), PlanStatus::kNoPath);
}

TEST(LookRecovery, TheRelaxedWayKeepsToTheSeenSpaceRatherThanCrossAWallIntoTheUnseen)
{
  // The corridor with unseen space above its top wall (as the costmap has it beyond a wall), closed by a 1 m thick
  // obstacle: over the wall and round through the unseen costs less than through the obstacle at the crossing price
  // alone.
  PlanningWorld world = corridorUnseenAbove();
  markLethal(&world.costs, box(0, 3.0, 0.0, 4.0, 2.3, 0.0), 0.25);
  const LookRecoveryParams params;
  Path path;
  const SearchGrid relaxed = relaxedGrid(world, {}, params);
  ASSERT_EQ(plan(relaxed, kRobot, kGoal, &path), PlanStatus::kSuccess);
  ObstacleView view;
  ASSERT_TRUE(obstacleView(world, relaxed, path, params, &view));
  EXPECT_LE(view.look.y(), 2.25) << "the obstacle in the lane, not the wall above it";
  EXPECT_NEAR(view.look.x(), 3.0, 0.05);
  for (const Eigen::Vector2d& p : path)
  {
    EXPECT_LE(p.y(), 2.5) << "the way stays in the corridor";
  }
}

TEST(LookRecovery, AGapNarrowerThanTheRobotIsLookedAtWhereTheWayEntersIt)
{
  // Two obstacles (lethal cells only) leave a 0.3 m gap: its inscribed cells close it, no lethal cell lies on the way
  // through its middle. What closes it is the lethal cell beside it.
  PlanningWorld world;
  world.costs = corridor(6.0);
  markLethal(&world.costs, box(0, 3.0, 0.0, 3.2, 1.1, 0.0), 0.25);
  markLethal(&world.costs, box(0, 3.0, 1.4, 3.2, 2.5, 0.0), 0.25);
  const LookRecoveryParams params;
  Path path;
  ASSERT_EQ(plan(buildSearchGrid(world.costs, {}, {}, world.params), kRobot, kGoal, &path), PlanStatus::kNoPath);
  const SearchGrid relaxed = relaxedGrid(world, {}, params);
  ASSERT_EQ(plan(relaxed, kRobot, kGoal, &path), PlanStatus::kSuccess);
  ObstacleView view;
  ASSERT_TRUE(obstacleView(world, relaxed, path, params, &view));
  EXPECT_GE(view.look.x(), 3.0);
  EXPECT_LE(view.look.x(), 3.2);
  EXPECT_TRUE(view.look.y() <= 1.1 + 0.03 || view.look.y() >= 1.4 - 0.03) << view.look.transpose();
  EXPECT_NEAR(view.look.y(), 1.25, 0.3) << "beside the gap";
  // Looked at, the gap's side is not looked at again: the next look is elsewhere.
  const SearchGrid again = relaxedGrid(world, { view.look }, params);
  ASSERT_EQ(plan(again, kRobot, kGoal, &path), PlanStatus::kSuccess);
  ObstacleView next;
  ASSERT_TRUE(obstacleView(world, again, path, params, &next));
  EXPECT_GT((next.look - view.look).norm(), params.looked_radius) << next.look.transpose();
}

TEST(LookRecovery, AWallTheCameraSawAsBackgroundIsNotLookedAt)
{
  // The corridor with unseen space above its top wall, closed by a tracked object found too heavy (blocked): the only
  // relaxed way goes over the top wall and round through the unseen.
  PlanningWorld world = corridorUnseenAbove();
  const MovableObject heavy = box(3, 3.0, 0.0, 3.2, 2.5, 5.0);
  markLethal(&world.costs, heavy, 0.25);
  world.heavy = { heavy };
  LookRecoveryParams params;
  Path path;
  ASSERT_EQ(plan(relaxedGrid(world, {}, params), kRobot, kGoal, &path), PlanStatus::kSuccess)
      << "control: without the background grid the way goes over the wall";
  ObstacleView view;
  ASSERT_TRUE(obstacleView(world, relaxedGrid(world, {}, params), path, params, &view));
  EXPECT_GT(view.look.y(), 2.25) << "a look at the wall: " << view.look.transpose();

  // The camera saw the top wall's face (its lowest row of lethal cells) as background: the wall stays a wall.
  CostGrid background = world.costs;
  std::fill(background.cost.begin(), background.cost.end(), kCostFree);
  for (int x = 0; x < background.width; ++x)
  {
    background.cost[static_cast<size_t>(45) * background.width + x] = kCostLethal;  // y 2.25..2.30
  }
  EXPECT_EQ(plan(relaxedGrid(world, {}, params, &background), kRobot, kGoal, &path), PlanStatus::kNoPath)
      << "nothing left to look at";

  // Seen up to x = 2 only: the way crosses the wall where the camera has not seen it, and looks there.
  for (int x = 40; x < background.width; ++x)
  {
    background.cost[static_cast<size_t>(45) * background.width + x] = kCostFree;
  }
  ASSERT_EQ(plan(relaxedGrid(world, {}, params, &background), kRobot, kGoal, &path), PlanStatus::kSuccess);
  ASSERT_TRUE(obstacleView(world, relaxedGrid(world, {}, params, &background), path, params, &view));
  EXPECT_GT(view.look.x(), 2.0 + params.wall_radius) << view.look.transpose();

  // A background grid of another geometry than the costmap's, or wall_radius < 0: no wall taken as seen.
  for (int x = 0; x < background.width; ++x)
  {
    background.cost[static_cast<size_t>(45) * background.width + x] = kCostLethal;
  }
  CostGrid shifted = background;
  shifted.origin_x += 1.0;
  EXPECT_EQ(plan(relaxedGrid(world, {}, params, &shifted), kRobot, kGoal, &path), PlanStatus::kSuccess);
  params.wall_radius = -1.0;
  EXPECT_EQ(plan(relaxedGrid(world, {}, params, &background), kRobot, kGoal, &path), PlanStatus::kSuccess);
}

TEST(LookRecovery, ParamsValidate)
{
  LookRecoveryParams p;
  EXPECT_EQ(p.validate(), "");
  p.crossing_factor = 0.5;
  EXPECT_NE(p.validate(), "");
  p = LookRecoveryParams();
  p.max_looks = -1;
  EXPECT_NE(p.validate(), "");
  p = LookRecoveryParams();
  p.timeout = 0.0;
  EXPECT_NE(p.validate(), "");
  p = LookRecoveryParams();
  p.wall_radius = std::nan("");
  EXPECT_NE(p.validate(), "");
  p.wall_radius = -1.0;
  EXPECT_EQ(p.validate(), "") << "< 0: the background grid unused";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
