// pushOutcome / wayAround: does a push open a way past the object, or run it into the only gap? (ROS-free)
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "swipebot_planner/path_tools.h"
#include "swipebot_planner/push_outcome.h"
#include "test_grids.h"

using namespace swipebot_planner;
using namespace swipebot_planner::test;

namespace
{
const Eigen::Vector2d kRobot(0.6, 0.75), kGoal(6.5, 0.75), kAlong(1.0, 0.0);

/** An 8 m corridor() narrowed to a 1 m lane (y 0.25..1.25) by an inner wall up to x = 3.5, open (2 m) beyond; with
 *  pillar, a 0.2 x 0.55 m post beyond the lane's end (x 4.2..4.4, y 0.2..0.75) that the robot passes above but a
 *  0.8 m box pushed along the lane runs into. The goal is beyond, at the lane's height. */
PlanningWorld lane(bool pillar, const MovableObject& object)
{
  PlanningWorld world;
  world.costs = corridor(8.0);
  markLethal(&world.costs, box(100, 0.0, 1.25, 3.5, 2.3, 0.0), 0.25);
  if (pillar)
  {
    markLethal(&world.costs, box(101, 4.2, 0.2, 4.4, 0.75, 0.0), 0.25);
  }
  markLethal(&world.costs, object, 0.25);  // the costmap shows a movable object's points as obstacles
  world.movable = { object };
  return world;
}

/** Every cell of world whose centre p and cost c satisfy unknown(p, c) made unknown (no sensor has looked there). */
template <typename Predicate>
void markUnknown(PlanningWorld* world, Predicate unknown)
{
  for (int y = 0; y < world->costs.height; ++y)
  {
    for (int x = 0; x < world->costs.width; ++x)
    {
      uint8_t& c = world->costs.cost[static_cast<size_t>(y) * world->costs.width + x];
      if (unknown(world->costs.cellCenter(Cell{ x, y }), c))
      {
        c = kCostUnknown;
      }
    }
  }
}

double msSince(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

TEST(PushOutcome, APushAlongTheLaneOpensTheWayOnceTheBoxIsInTheOpen)
{
  const MovableObject b = box(1, 1.6, 0.35, 2.4, 1.15, 3.0);
  const PlanningWorld world = lane(false, b);
  AStarPlanner planner{ AStarParams() };
  EXPECT_FALSE(wayAround(world, 1, kRobot, kGoal, &planner)) << "the box fills the lane";
  const auto t0 = std::chrono::steady_clock::now();
  const PushOutcome out = pushOutcome(world, 1, kAlong, kRobot, kGoal, &planner);  // 3 m by default
  std::printf("pushOutcome: %d plans in %.1f ms\n", out.plans, msSince(t0));
  EXPECT_NEAR(out.room, 3.0, 1e-9) << "nothing ahead within 3 m";
  ASSERT_TRUE(out.clears());
  // The robot, out of the lane (x >= 3.75 clears the inner wall's inflation), turns up past the box once the box's
  // rear (1.6 + s) is a robot diameter or so beyond: s of about 2.5.
  EXPECT_GE(out.clears_at, 2.0);
  EXPECT_LE(out.clears_at, 3.0);
  EXPECT_EQ(out.plans, static_cast<int>(std::lround(out.clears_at / 0.25)));
  PushOutcomeParams near;
  near.max_distance = 2.0;
  EXPECT_FALSE(pushOutcome(world, 1, kAlong, kRobot, kGoal, &planner, near).clears()) << "2 m is not far enough";
}

TEST(PushOutcome, APushIntoThePillarAtTheLanesEndIsADeadEnd)
{
  const MovableObject b = box(1, 1.6, 0.35, 2.4, 1.15, 3.0);
  const PlanningWorld world = lane(true, b);
  AStarPlanner planner{ AStarParams() };
  const PushOutcome out = pushOutcome(world, 1, kAlong, kRobot, kGoal, &planner);
  // The box's front (2.4 + s) meets the pillar's lethal cells (x >= 4.2, less the 0.1 m margin) after about 1.7 m.
  EXPECT_GE(out.room, 1.5);
  EXPECT_LE(out.room, 1.75);
  EXPECT_FALSE(out.clears()) << "the box is still in the lane wherever it stops";
  EXPECT_FALSE(wayAround(world, 1, kRobot, kGoal, &planner));
  // Without the box the robot passes above the pillar: the lane itself is no dead end.
  PlanningWorld empty = world;
  empty.movable.clear();
  empty.costs = lane(true, box(1, 0.0, 0.0, 0.0, 0.0, 0.0)).costs;
  planner.invalidate();
  EXPECT_EQ(planner.plan(buildSearchGrid(empty.costs, {}, {}, empty.params), kRobot, kGoal).status,
            PlanStatus::kSuccess);
}

TEST(PushOutcome, AnObjectInTheOpenHasAWayRoundAndABackwardPushHasNoRoom)
{
  const MovableObject b = box(1, 4.6, 0.35, 5.2, 1.15, 3.0);  // beyond the lane, below the way on
  const PlanningWorld world = lane(false, b);
  AStarPlanner planner{ AStarParams() };
  EXPECT_TRUE(wayAround(world, 1, kRobot, kGoal, &planner));
  const MovableObject in_lane = box(1, 1.6, 0.35, 2.4, 1.15, 3.0);
  const PushOutcome back = pushOutcome(lane(false, in_lane), 1, Eigen::Vector2d(0.0, 1.0), kRobot, kGoal, &planner);
  EXPECT_NEAR(back.room, 0.0, 1e-9) << "the inner wall is right above the box";
  EXPECT_FALSE(back.clears());
  EXPECT_EQ(back.plans, 0);
  EXPECT_FALSE(pushOutcome(world, 7, kAlong, kRobot, kGoal, &planner).clears()) << "no such object";
}

TEST(PushOutcome, AWayRoundThroughAnotherObjectIsNoWayWithoutPushing)
{
  // The box beyond the lane, and a second box above it that fills the way over it wall to box.
  const MovableObject b = box(1, 4.6, 0.35, 5.2, 1.15, 3.0);
  const MovableObject above = box(2, 4.6, 1.3, 5.2, 2.2, 3.0);
  PlanningWorld world = lane(false, b);
  markLethal(&world.costs, above, 0.25);
  world.movable.push_back(above);
  AStarPlanner planner{ AStarParams() };
  EXPECT_TRUE(wayAround(world, 1, kRobot, kGoal, &planner)) << "pushing the second box is a way";
  std::vector<uint32_t> pushed = { 9 };
  EXPECT_FALSE(wayAround(world, 1, kRobot, kGoal, &planner, 0.1, true, &pushed));
  EXPECT_EQ(pushed, std::vector<uint32_t>{ 2 }) << "the way round the first box pushes the second";
  // A second box lower down, the way over it 0.9 m wide: the cheapest way round pushes nothing.
  PlanningWorld open = lane(false, b);
  const MovableObject low = box(2, 4.6, 1.3, 5.2, 1.4, 3.0);
  markLethal(&open.costs, low, 0.25);
  open.movable.push_back(low);
  EXPECT_TRUE(wayAround(open, 1, kRobot, kGoal, &planner, 0.1, true, &pushed));
  EXPECT_TRUE(pushed.empty()) << "round both boxes";
  // A push of the first box opens a way at once -- through the second; alone, only once it is out from under it.
  const PushOutcome through = pushOutcome(world, 1, kAlong, kRobot, kGoal, &planner);
  ASSERT_TRUE(through.clears());
  EXPECT_NEAR(through.clears_at, 0.25, 1e-9);
  PushOutcomeParams alone;
  alone.alone = true;
  const PushOutcome past = pushOutcome(world, 1, kAlong, kRobot, kGoal, &planner, alone);
  ASSERT_TRUE(past.clears());
  EXPECT_GE(past.clears_at, 0.6) << "the second box spans 0.6 m";
  EXPECT_TRUE(pushOutcome(open, 1, kAlong, kRobot, kGoal, &planner, alone).clears()) << "the way over it is free";
  world.movable.pop_back();
  EXPECT_FALSE(wayAround(world, 1, kRobot, kGoal, &planner)) << "the second box not movable: no way at all";
}

TEST(PushOutcome, AWayThroughSpaceNeverSeenIsNoneWhenTheLookAheadBlocksUnknownCells)
{
  // random:62 (session 16): the way round a pushed box left the corridor through a stretch of wall the LIDAR had
  // not seen. Here the inner wall above the lane is unknown from x = 0.8 on: the robot has never looked there.
  const MovableObject b = box(1, 1.6, 0.35, 2.4, 1.15, 3.0);
  PlanningWorld world = lane(false, b);
  markUnknown(&world,
              [&b](const Eigen::Vector2d& p, uint8_t) {
                return p.x() > 0.8 && p.x() < 3.8 && p.y() > 0.95 && p.y() < 2.25 &&
                       distanceToPolygon(p, b.footprint) > 0.25;
              });
  AStarPlanner planner{ AStarParams() };
  world.params.allow_unknown = true;  // as the plan sees it: unknown space may be explored ...
  world.params.unknown_cost = 0.0;
  EXPECT_TRUE(wayAround(world, 1, kRobot, kGoal, &planner, 0.1, true)) << "over the unseen wall";
  const PushOutcome seen_anything = pushOutcome(world, 1, kAlong, kRobot, kGoal, &planner);
  ASSERT_TRUE(seen_anything.clears());
  EXPECT_LE(seen_anything.clears_at, 0.5) << "the way over the unseen wall opens at once";
  world.params.allow_unknown = false;  // ... but a way the look-ahead counts is one through space seen
  planner.invalidate();
  EXPECT_FALSE(wayAround(world, 1, kRobot, kGoal, &planner, 0.1, true));
  const PushOutcome seen_only = pushOutcome(world, 1, kAlong, kRobot, kGoal, &planner);
  ASSERT_TRUE(seen_only.clears());
  EXPECT_GE(seen_only.clears_at, 2.0) << "only once the box is out of the lane, as with the wall seen";
}

TEST(PushOutcome, WhatAnObjectHidesIsUnveiledForTheLookAheadAndNothingElse)
{
  // The box fills the lane; everything beyond x = 2.45 is unknown, as the costmap has it when the robot lines up
  // behind the box at the lane's start (random:61, 62, 94, 97 in session 16: the goal cell unknown every time), and so
  // is the lane's end behind the robot (x < 0.3), which the LIDAR does not see.
  const MovableObject b = box(1, 1.6, 0.35, 2.4, 1.15, 3.0);
  PlanningWorld world = lane(false, b);
  markUnknown(&world,
              [](const Eigen::Vector2d& p, uint8_t c) { return (p.x() > 2.45 || p.x() < 0.3) && c == kCostFree; });
  world.params.allow_unknown = false;  // the look-ahead's grids
  const PlanningWorld view = world.unveiled(kRobot);
  EXPECT_TRUE(world.unseen(Eigen::Vector2d(3.0, 0.75)));
  EXPECT_FALSE(view.unseen(Eigen::Vector2d(3.0, 0.75))) << "right behind the box: in its shadow";
  EXPECT_FALSE(view.unseen(kGoal)) << "the goal, hidden by the box";
  EXPECT_FALSE(view.unseen(Eigen::Vector2d(5.0, 2.0))) << "the open corridor beyond, within the box's span";
  EXPECT_TRUE(view.unseen(Eigen::Vector2d(0.2, 0.75))) << "behind the robot: not hidden by the box";
  EXPECT_TRUE(world.unveiled(Eigen::Vector2d(2.0, 0.75)).unseen(Eigen::Vector2d(3.0, 0.75))) << "seen from inside";
  const Eigen::Vector2d near_goal(6.3, 0.75);
  EXPECT_TRUE(world.unveiled(Eigen::Vector2d(2.0, 0.75)).unseen(near_goal));
  EXPECT_FALSE(world.unveiled(Eigen::Vector2d(2.0, 0.75), &kGoal, 0.25).unseen(near_goal))
      << "the goal's neighbourhood";
  EXPECT_TRUE(world.unveiled(Eigen::Vector2d(2.0, 0.75), &kGoal, 0.25).unseen(Eigen::Vector2d(6.0, 0.75)));
  PlanningWorld nothing = world;
  nothing.movable.clear();
  EXPECT_TRUE(nothing.unveiled(kRobot).unseen(Eigen::Vector2d(3.0, 0.75))) << "no object: nothing unveiled";
  // A second object, out of the lane beyond the corridor's widening, hides its own shadow (blocked ones too).
  nothing.blocked = { box(2, 4.2, 1.6, 4.6, 1.9, 3.0) };
  EXPECT_TRUE(nothing.unseen(Eigen::Vector2d(5.5, 1.9)));
  EXPECT_FALSE(nothing.unveiled(kRobot).unseen(Eigen::Vector2d(5.5, 1.9)));
  EXPECT_TRUE(nothing.unveiled(kRobot).unseen(Eigen::Vector2d(3.0, 0.75)));
  AStarPlanner planner{ AStarParams() };
  EXPECT_FALSE(pushOutcome(world, 1, kAlong, kRobot, kGoal, &planner).clears()) << "the goal unknown";
  const PushOutcome out = pushOutcome(view, 1, kAlong, kRobot, kGoal, &planner);
  ASSERT_TRUE(out.clears());
  EXPECT_GE(out.clears_at, 2.0) << "once the box is out of the lane, as with everything seen";
  EXPECT_LE(out.clears_at, 3.0);
  EXPECT_FALSE(wayAround(view, 1, kRobot, kGoal, &planner, 0.1, true)) << "the box fills the lane";
}

TEST(PushOutcome, WhileTheGoalIsUnseenTheLookAheadAsksForAWayToWhereThePlanLeavesTheSeenSpace)
{
  // The pillar lane, everything beyond x = 4.9 unknown: the plan runs through the box (its zone left at path[1]),
  // out of the lane above the pillar and on to the goal in unseen space.
  const MovableObject b = box(1, 1.6, 0.35, 2.4, 1.15, 3.0);
  PlanningWorld world = lane(true, b);
  markUnknown(&world, [](const Eigen::Vector2d& p, uint8_t c) { return p.x() > 4.9 && c == kCostFree; });
  world.params.allow_unknown = false;  // the look-ahead's grids
  const Path path = { kRobot, Eigen::Vector2d(2.7, 0.75), Eigen::Vector2d(3.7, 0.75), Eigen::Vector2d(4.6, 1.3),
                      kGoal };
  Eigen::Vector2d target;
  ASSERT_TRUE(lastSeenOnPath(world, path, 1, 0.05, 0.5, &target));
  EXPECT_GT(target.x(), 4.8) << "the last sample before the plan enters the unknown";
  EXPECT_LE(target.x(), 4.9 + 1e-9);
  EXPECT_FALSE(world.unseen(target));
  Eigen::Vector2d unchanged(-1.0, -1.0);
  EXPECT_FALSE(lastSeenOnPath(world, path, 1, 0.05, 3.0, &unchanged)) << "2.5 m of seen plan: less than 3";
  EXPECT_FALSE(lastSeenOnPath(world, path, 4, 0.05, 0.0, &unchanged)) << "starting in unseen space";
  EXPECT_FALSE(lastSeenOnPath(world, path, 5, 0.05, 0.0, &unchanged)) << "past the end";
  // The push along the lane runs the box into the pillar, where it closes the lane: no way to the target.
  AStarPlanner planner{ AStarParams() };
  const PushOutcome along = pushOutcome(world, 1, kAlong, kRobot, target, &planner);
  EXPECT_GT(along.room, 1.0);
  EXPECT_FALSE(along.clears()) << "the box stops in the lane";
  // Nothing unseen on the plan: its end (the goal).
  ASSERT_TRUE(lastSeenOnPath(lane(true, b), path, 1, 0.05, 0.5, &target));
  EXPECT_NEAR((target - kGoal).norm(), 0.0, 1e-9);
  // The goal in the box's shadow, as at a first push (unknown beyond x = 2.45): from the zone's exit the plan is in
  // unseen space at once; with what the box hides unveiled, the way is seen to the goal.
  PlanningWorld hidden = lane(false, b);
  markUnknown(&hidden, [](const Eigen::Vector2d& p, uint8_t c) { return p.x() > 2.45 && c == kCostFree; });
  EXPECT_FALSE(lastSeenOnPath(hidden, path, 1, 0.05, 0.5, &unchanged));
  ASSERT_TRUE(lastSeenOnPath(hidden.unveiled(kRobot), path, 1, 0.05, 0.5, &target));
  EXPECT_NEAR((target - kGoal).norm(), 0.0, 1e-9);
  EXPECT_NEAR(unchanged.x(), -1.0, 1e-12) << "the point is left alone when there is none";
}

namespace
{
/** random:54 (session 18): a 0.44 x 0.32 m box standing 32 degrees askew against the bottom wall, a trolley (not
 *  movable here) right above it, a barrel post beyond that reaches the top wall and leaves a 0.7 m passage below it:
 *  the only way on is through the box and under the post. */
PlanningWorld askewBoxBesideTheWall(MovableObject* out)
{
  PlanningWorld world;
  world.costs = corridor(8.0);
  const double a = -32.0 * M_PI / 180.0;
  const Eigen::Vector2d c(1.3, 0.55), u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
  MovableObject b;
  b.id = 1;
  b.push_cost = 3.0;
  b.footprint = { c - 0.22 * u - 0.16 * v, c + 0.22 * u - 0.16 * v, c + 0.22 * u + 0.16 * v, c - 0.22 * u + 0.16 * v };
  markLethal(&world.costs, box(100, 1.1, 0.9, 1.6, 1.75, 0.0), 0.25);  // the trolley above it
  markLethal(&world.costs, box(101, 1.1, 1.75, 1.6, 2.3, 0.0), 0.25);  // ... and the stuff between it and the wall
  markLethal(&world.costs, box(102, 2.5, 0.95, 3.1, 2.3, 0.0), 0.25);  // the post, up to the top wall
  markLethal(&world.costs, b, 0.25);
  world.movable = { b };
  *out = b;
  return world;
}
}  // namespace

TEST(PushOutcome, OffFaceDirectionsAreTheCrossingThenTowardsTheGoalFarFromTheFacesTried)
{
  const double a = 32.0 * M_PI / 180.0;
  const std::vector<Eigen::Vector2d> faces = { { std::cos(a), -std::sin(a) }, { std::sin(a), std::cos(a) } };
  const Eigen::Vector2d centroid(1.0, 1.0), crossing(1.0, 0.0);
  const Eigen::Vector2d up_right = centroid + Eigen::Vector2d(std::cos(0.45), std::sin(0.45));  // 26 deg up
  std::vector<Eigen::Vector2d> off = offFaceDirections(crossing, centroid, up_right, faces, 0.26);
  ASSERT_EQ(off.size(), 2u) << "the crossing (32 deg from a face), then the goal's way (26 deg from it)";
  EXPECT_NEAR(off[0].x(), 1.0, 1e-9);
  EXPECT_NEAR(std::atan2(off[1].y(), off[1].x()), 0.45, 1e-9);
  EXPECT_EQ(offFaceDirections(crossing, centroid, centroid + Eigen::Vector2d(3.0, 0.1), faces, 0.26).size(), 1u)
      << "the goal's way 2 deg from the crossing is the crossing";
  EXPECT_EQ(offFaceDirections(crossing, centroid, centroid + Eigen::Vector2d(3.0, 0.5), faces, 0.26).size(), 2u)
      << "9.5 deg from it is another way";
  EXPECT_EQ(offFaceDirections(crossing, centroid, centroid - Eigen::Vector2d(2.0, 0.0), faces, 0.26).size(), 1u)
      << "a goal behind the object is no way to push it";
  EXPECT_TRUE(offFaceDirections(crossing, centroid, up_right, faces, 0.0).empty()) << "0 = off";
  EXPECT_TRUE(offFaceDirections(crossing, centroid, up_right, faces, 0.6).empty()) << "both within 34 deg of a face";
  const std::vector<Eigen::Vector2d> square = { { 1.0, 0.0 }, { 0.0, 1.0 } };
  EXPECT_EQ(offFaceDirections(crossing, centroid, up_right, square, 0.26).size(), 1u)
      << "a crossing onto a face was looked at with the faces";
}

TEST(PushOutcome, AnAskewBoxBesideTheWallOpensTheWayOnlyPushedOffItsFacesAlongTheCorridor)
{
  MovableObject b;
  const PlanningWorld world = askewBoxBesideTheWall(&b);
  const Eigen::Vector2d robot(0.4, 0.8), goal(6.0, 0.6);
  AStarPlanner planner{ AStarParams() };
  const SearchGrid grid = buildSearchGrid(world.costs, world.movable, {}, world.params);
  const PlanResult plan = planner.plan(grid, robot, goal);
  ASSERT_EQ(plan.status, PlanStatus::kSuccess);
  ASSERT_EQ(plan.objects, std::vector<uint32_t>{ 1 }) << "the way on goes through the box";
  EXPECT_FALSE(wayAround(world, 1, robot, goal, &planner)) << "and nowhere else";
  const double a = 32.0 * M_PI / 180.0;
  const Eigen::Vector2d into_wall(std::cos(a), -std::sin(a)), up(std::sin(a), std::cos(a));
  const PushOutcome wall = pushOutcome(world, 1, into_wall, robot, goal, &planner);
  EXPECT_LE(wall.room, 0.25) << "the wall is right below it";
  EXPECT_FALSE(wall.clears());
  EXPECT_FALSE(pushOutcome(world, 1, up, robot, goal, &planner).clears()) << "the trolley is right above it";
  Eigen::Vector2d crossing;
  ASSERT_TRUE(crossingDirection(grid, cellsToPath(grid, plan.cells), 1, &crossing));
  EXPECT_GT(crossing.x(), std::cos(0.26)) << "the plan crosses the box along the corridor";
  const std::vector<Eigen::Vector2d> off =
      offFaceDirections(crossing, Eigen::Vector2d(1.3, 0.55), goal, { into_wall, up }, 0.26);
  ASSERT_EQ(off.size(), 2u) << "the crossing, then the goal's way";
  // The plan crosses the box 5 degrees down, into the wall after 0.75 m; towards the goal it slides along the wall.
  const PushOutcome crossed = pushOutcome(world, 1, off[0], robot, goal, &planner);
  EXPECT_FALSE(crossed.clears()) << "room " << crossed.room;
  const PushOutcome along = pushOutcome(world, 1, off[1], robot, goal, &planner);
  ASSERT_TRUE(along.clears()) << "room " << along.room;
  // Its rear (x 1.03 + s) must be past the post (x 3.1) and its inflation before the robot gets above it.
  EXPECT_GE(along.clears_at, 1.75);
  EXPECT_LE(along.clears_at, 3.0);
}

TEST(PushOutcome, APushWithNoRoomInTheLookAheadsStepsOpensTheWayInFinerOnes)
{
  // The rostest "tight" world (random:62's kind, push_outcome_tight_step): a box with 0.2 m of floor below it in the
  // mouth of a passage 0.6 m wide (y 1.1..1.7), a wall block right ahead of it, a block above it. A push down opens the
  // passage, but the look-ahead's 0.25 m steps find no room for it; 0.1 m steps do, sooner with the box not grown.
  PlanningWorld world;
  world.costs = corridor(6.0);
  const MovableObject b = box(1, 2.0, 0.45, 2.6, 1.25, 3.0);
  for (const MovableObject& wall :
       { box(100, 2.6, 0.0, 3.2, 1.1, 0.0), box(101, 2.6, 1.7, 3.2, 2.5, 0.0), box(102, 2.0, 1.9, 2.6, 2.5, 0.0) })
  {
    markLethal(&world.costs, wall, 0.25);
  }
  markLethal(&world.costs, b, 0.25);
  world.movable = { b };
  const Eigen::Vector2d start(1.0, 1.6), goal(5.0, 0.75), down(0.0, -1.0);
  AStarPlanner planner{ AStarParams() };
  ASSERT_FALSE(wayAround(world, 1, start, goal, &planner, 0.0)) << "the box closes the passage's mouth";
  const PushOutcome coarse = pushOutcome(world, 1, down, start, goal, &planner);
  EXPECT_FALSE(coarse.clears()) << "0.25 m steps: no room below the box";
  EXPECT_NEAR(coarse.room, 0.0, 1e-9);
  PushOutcomeParams tight;
  tight.step = 0.1;
  tight.clearance = 0.0;
  const PushOutcome fine = pushOutcome(world, 1, down, start, goal, &planner, tight);
  EXPECT_NEAR(fine.room, 0.2, 1e-9) << "down to the floor";
  ASSERT_TRUE(fine.clears());
  EXPECT_LE(fine.clears_at, 0.2 + 1e-9);
  tight.clearance = PushOutcomeParams().clearance;
  const PushOutcome grown = pushOutcome(world, 1, down, start, goal, &planner, tight);
  EXPECT_GT(grown.clears_at, fine.clears_at) << "grown by the look-ahead's clearance the box must go further";
  tight.clearance = 0.0;
  tight.min_distance = tight.margin;
  EXPECT_TRUE(pushOutcome(world, 1, down, start, goal, &planner, tight).clears()) << "0.2 m down is beyond the margin";
}

TEST(PushOutcome, APushNoLongerThanTheFootprintMarginIntoWhatTheObjectTouchesOpensNoWay)
{
  // The rostest "two_lanes" world: box 1 fills the lower lane wall to wall with a block right ahead of it, box 2 the
  // upper lane. The room check lets box 1 into the block as far as the footprint margin (the slack for a perceived
  // footprint), and every way from there runs through box 2: in 0.1 m steps that "opens" a way after 0.1 m.
  PlanningWorld world;
  world.costs = corridor(6.0);
  const MovableObject lower = box(1, 2.6, 0.25, 3.0, 1.15, 1.0), upper = box(2, 2.6, 1.35, 3.0, 2.25, 20.0);
  for (const MovableObject& wall : { box(100, 1.8, 1.15, 4.2, 1.35, 0.0), box(101, 3.0, 0.0, 3.6, 0.6, 0.0) })
  {
    markLethal(&world.costs, wall, 0.25);
  }
  markLethal(&world.costs, lower, 0.25);
  markLethal(&world.costs, upper, 0.25);
  world.movable = { lower, upper };
  const Eigen::Vector2d start(1.0, 0.7), goal(5.0, 0.7), along(1.0, 0.0);
  AStarPlanner planner{ AStarParams() };
  PushOutcomeParams tight;
  tight.step = 0.1;
  tight.clearance = 0.0;
  const PushOutcome into = pushOutcome(world, 1, along, start, goal, &planner, tight);
  EXPECT_NEAR(into.room, tight.margin, 1e-9) << "the block stands right ahead";
  EXPECT_TRUE(into.clears()) << "through box 2, after a push into the block";
  tight.min_distance = tight.margin;
  EXPECT_FALSE(pushOutcome(world, 1, along, start, goal, &planner, tight).clears());
  EXPECT_FALSE(pushOutcome(world, 1, along, start, goal, &planner).clears()) << "0.25 m steps: no room at all";
}

TEST(PushOutcome, AGrownFootprintMovesARectanglesFacesOut)
{
  const std::vector<Eigen::Vector2d> grown = grownFootprint(box(1, 0.0, 0.0, 1.0, 0.5, 0.0).footprint, 0.1);
  ASSERT_EQ(grown.size(), 4u);
  EXPECT_NEAR(distanceToPolygon(Eigen::Vector2d(0.5, -0.1), grown), 0.0, 1e-6) << "the bottom face moved 0.1 m down";
  EXPECT_GT(distanceToPolygon(Eigen::Vector2d(0.5, -0.12), grown), 0.0);
  EXPECT_NEAR(distanceToPolygon(Eigen::Vector2d(-0.1, 0.25), grown), 0.0, 1e-6) << "the left face 0.1 m left";
  EXPECT_GT(distanceToPolygon(Eigen::Vector2d(-0.12, 0.25), grown), 0.0);
  EXPECT_NEAR(distanceToPolygon(Eigen::Vector2d(1.1, 0.6), grown), 0.0, 1e-6) << "the corner mitred";
  std::vector<Eigen::Vector2d> clockwise = box(1, 0.0, 0.0, 1.0, 0.5, 0.0).footprint;
  std::reverse(clockwise.begin(), clockwise.end());
  EXPECT_NEAR(distanceToPolygon(Eigen::Vector2d(0.5, -0.1), grownFootprint(clockwise, 0.1)), 0.0, 1e-6)
      << "either winding";
  EXPECT_EQ(grownFootprint({ Eigen::Vector2d(1.0, 2.0) }, 0.1).front(), Eigen::Vector2d(1.0, 2.0)) << "a point stays";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
