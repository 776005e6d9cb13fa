// Pure pursuit and the push supervisor with synthetic poses and timestamps, without ROS.
#include <gtest/gtest.h>

#include <cmath>

#include "swipebot_planner/pure_pursuit.h"
#include "swipebot_planner/push_supervisor.h"

using namespace swipebot_planner;

namespace
{
Path circle(double radius, int n)
{
  Path p;
  for (int i = 0; i <= n; ++i)
  {
    const double a = -M_PI / 2 + M_PI * i / n;  // half circle, counter-clockwise, centre (0, 0)
    p.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return p;
}

Observation pushingObs(double now, double current, double x)
{
  Observation o;
  o.now = now;
  o.has_goal = true;
  o.has_path = true;
  o.path_object = 7;
  o.distance_to_object = 0.0;
  o.driving = true;
  o.currents_valid = true;
  o.current = current;
  o.current_limit = 8.0;
  o.position = Eigen::Vector2d(x, 0.0);
  return o;
}
}  // namespace

TEST(PurePursuit, CirclePathYieldsTheCircleCurvature)
{
  const double radius = 2.0;
  PurePursuit pp;
  pp.setPath(circle(radius, 400));
  // On the circle at angle -60 deg, heading along the tangent (counter-clockwise).
  const double a = -M_PI / 3;
  Pose2D pose{ radius * std::cos(a), radius * std::sin(a), a + M_PI / 2 };
  PursuitCommand cmd;
  for (int i = 0; i < 60; ++i)  // let the speed ramp up
  {
    cmd = pp.compute(pose, 0.05, nullptr, 1e9);
  }
  EXPECT_NEAR(cmd.curvature, 1.0 / radius, 0.02);
  ASSERT_GT(cmd.cmd.linear, 0.1);
  EXPECT_NEAR(cmd.cmd.angular / cmd.cmd.linear, 1.0 / radius, 0.02);
  EXPECT_FALSE(cmd.rotating_in_place);
  EXPECT_LE(cmd.cmd.linear, pp.params().max_linear_speed + 1e-9);
}

TEST(PurePursuit, RotatesInPlaceWhenThePathIsBehind)
{
  PurePursuit pp;
  pp.setPath({ { 0.0, 0.0 }, { -1.0, 0.0 }, { -2.0, 0.0 } });
  PursuitCommand cmd;
  for (int i = 0; i < 20; ++i)
  {
    cmd = pp.compute(Pose2D{ 0.0, 0.0, 0.0 }, 0.05, nullptr, 1e9);
  }
  EXPECT_TRUE(cmd.rotating_in_place);
  EXPECT_DOUBLE_EQ(cmd.cmd.linear, 0.0);
  EXPECT_NEAR(std::abs(cmd.cmd.angular), pp.params().max_angular_speed, 1e-9);
}

TEST(PurePursuit, AnArcThatPressesWhatTheRobotTouchesTurnsOnTheSpotFirst)
{
  // random:97 (session 28): facing 117 degrees, a barrel touching the rim at 41 degrees, the path turning left to a
  // lookahead point at 163 degrees: a heading error of 46 degrees, just under rotate_in_place_angle. The arc (radius
  // 0.21 m) starts along the heading, 76 degrees off the barrel's bearing, and pressed the rim into it: the robot
  // stalled, the right wheel at its current limit. Turned on the spot first, the line to that point leads off it.
  const double deg = M_PI / 180.0;
  const Eigen::Vector2d robot(1.78, -0.79), to_barrel(std::cos(41.0 * deg), std::sin(41.0 * deg));
  const Eigen::Vector2d to_point(std::cos(163.0 * deg), std::sin(163.0 * deg));
  const Path path = { robot, robot + 0.1 * to_point, robot + 0.3 * to_point, robot + 1.0 * to_point };
  const Pose2D pose{ robot.x(), robot.y(), 117.5 * deg };
  const auto presses_barrel = [&](const Eigen::Vector2d& direction) { return direction.dot(to_barrel) > 0.0; };
  PurePursuit free_arc, turned;
  free_arc.setPath(path);
  turned.setPath(path);
  PursuitCommand arc, turn;
  for (int i = 0; i < 20; ++i)
  {
    arc = free_arc.compute(pose, 0.05, nullptr, 1e9);
    turn = turned.compute(pose, 0.05, nullptr, 1e9, 0.0, presses_barrel);
  }
  EXPECT_FALSE(arc.rotating_in_place) << "control: under rotate_in_place_angle the robot arcs";
  EXPECT_GT(arc.cmd.linear, 0.1);
  EXPECT_LT(1.0 / arc.curvature, 0.25) << "a tight arc, setting off along the heading";
  EXPECT_TRUE(turn.rotating_in_place);
  EXPECT_TRUE(turn.contact_turn);
  EXPECT_FALSE(arc.contact_turn);
  EXPECT_DOUBLE_EQ(turn.cmd.linear, 0.0);
  EXPECT_GT(turn.cmd.angular, 0.0) << "left, towards the lookahead point";
  // Where the line to the lookahead point presses too (the plan's own way leads there), the arc is left alone.
  PurePursuit both;
  both.setPath(path);
  PursuitCommand on;
  for (int i = 0; i < 20; ++i)
  {
    on = both.compute(pose, 0.05, nullptr, 1e9, 0.0, [](const Eigen::Vector2d&) { return true; });
  }
  EXPECT_FALSE(on.rotating_in_place);
  EXPECT_GT(on.cmd.linear, 0.1);
  // Nearly on the line (a heading error under 0.1 rad), the robot arcs on.
  PurePursuit aligned;
  aligned.setPath(path);
  for (int i = 0; i < 20; ++i)
  {
    on = aligned.compute(Pose2D{ robot.x(), robot.y(), 160.0 * deg }, 0.05, nullptr, 1e9, 0.0,
                         [&](const Eigen::Vector2d& direction) { return direction.dot(to_point) < 0.9999; });
  }
  EXPECT_FALSE(on.rotating_in_place);
}

TEST(PurePursuit, PushSpeedGoalApproachAndAccelerationLimits)
{
  PurePursuit pp;
  pp.setPath({ { 0.0, 0.0 }, { 5.0, 0.0 } });
  const auto in_zone = [](const Eigen::Vector2d& p) { return p.x() > 0.2; };
  PursuitCommand cmd = pp.compute(Pose2D{ 0.0, 0.0, 0.0 }, 0.05, nullptr, 1e9);
  EXPECT_NEAR(cmd.cmd.linear, pp.params().max_linear_accel * 0.05, 1e-9);  // ramped
  for (int i = 0; i < 100; ++i)
  {
    cmd = pp.compute(Pose2D{ 0.0, 0.0, 0.0 }, 0.05, in_zone, 1e9);
  }
  EXPECT_TRUE(cmd.pushing);
  EXPECT_NEAR(cmd.cmd.linear, pp.params().push_speed, 1e-9);
  PurePursuit near_goal;
  near_goal.setPath({ { 0.0, 0.0 }, { 5.0, 0.0 } });
  for (int i = 0; i < 100; ++i)
  {
    cmd = near_goal.compute(Pose2D{ 4.7, 0.0, 0.0 }, 0.05, nullptr, 1e9);
  }
  EXPECT_LT(cmd.cmd.linear, std::sqrt(2.0 * near_goal.params().approach_decel * 0.3) + 1e-9);
  cmd = near_goal.compute(Pose2D{ 4.85, 0.0, 0.0 }, 0.05, nullptr, 1e9);
  EXPECT_TRUE(cmd.goal_reached);
}

TEST(PushSupervisor, ShortCurrentSpikeIsIgnored)
{
  PushSupervisor sup;
  double t = 0.0, x = 0.0;
  for (; t < 1.0; t += 0.02, x += 0.0024)
  {
    EXPECT_EQ(sup.update(pushingObs(t, 3.0, x)).mode, Mode::kPushing);
  }
  for (double end = t + 0.3; t < end; t += 0.02, x += 0.0024)  // 0.3 s spike < 0.5 s hold
  {
    const Decision d = sup.update(pushingObs(t, 12.0, x));
    EXPECT_FALSE(d.report_too_heavy);
  }
  for (double end = t + 2.0; t < end; t += 0.02, x += 0.0024)
  {
    const Decision d = sup.update(pushingObs(t, 3.0, x));
    EXPECT_EQ(d.mode, Mode::kPushing);
    EXPECT_TRUE(d.pushing);
    EXPECT_TRUE(d.replan_now);
  }
}

TEST(PushSupervisor, SustainedCurrentAbortsReportsBacksOffAndReplans)
{
  PushSupervisor sup;
  double t = 0.0, x = 0.0;
  for (; t < 1.0; t += 0.02, x += 0.0024)
  {
    sup.update(pushingObs(t, 3.0, x));
  }
  Decision d;
  double stall_start = t;
  for (; t < stall_start + 2.0; t += 0.02)
  {
    d = sup.update(pushingObs(t, 7.9, x));
    if (d.report_too_heavy)
    {
      break;
    }
  }
  ASSERT_TRUE(d.report_too_heavy);
  EXPECT_EQ(d.heavy_object, 7u);
  EXPECT_EQ(d.mode, Mode::kBackingOff);
  EXPECT_NE(d.reason.find("> 7.2 A"), std::string::npos) << d.reason;
  EXPECT_GE(t - stall_start, sup.params().current_hold_time);
  // Reversing until back_off_distance, then replanning.
  d = sup.update(pushingObs(t += 0.02, 0.5, x - 0.1));
  EXPECT_TRUE(d.reverse);
  EXPECT_FALSE(d.report_too_heavy);
  d = sup.update(pushingObs(t += 0.02, 0.5, x - 0.45));
  EXPECT_EQ(d.mode, Mode::kReplanning);
  EXPECT_TRUE(d.replan_now);
  Observation free_path = pushingObs(t += 0.02, 0.5, x - 0.45);
  free_path.path_object = 0;
  EXPECT_EQ(sup.update(free_path).mode, Mode::kFollowing);
}

TEST(PushSupervisor, AHazardAheadStopsThePushAtOnceWithoutAVerdict)
{
  PushSupervisor sup;
  double t = 0.0, x = 0.0;
  Decision d;
  for (; t < 1.0; t += 0.02, x += 0.0024)
  {
    d = sup.update(pushingObs(t, 3.0, x));
  }
  ASSERT_EQ(d.mode, Mode::kPushing);
  EXPECT_FALSE(d.hazard);
  Observation o = pushingObs(t += 0.02, 3.0, x);
  o.push_hazard = "object 7 pushed (1.00, 0.00) would come within 0.15 m of fragile object 3";
  d = sup.update(o);
  EXPECT_EQ(d.mode, Mode::kBackingOff);
  EXPECT_TRUE(d.hazard);
  EXPECT_TRUE(d.reverse);
  EXPECT_FALSE(d.report_too_heavy) << "nothing is known about its weight";
  EXPECT_EQ(d.pushed_object, 7u);
  EXPECT_EQ(d.reason, o.push_hazard);
  // Approaching (not yet pushing), a hazard is not the supervisor's to act on.
  PushSupervisor fresh;
  Observation far = pushingObs(0.0, 0.0, 0.0);
  far.distance_to_object = 1.0;
  far.push_hazard = o.push_hazard;
  d = fresh.update(far);
  EXPECT_EQ(d.mode, Mode::kApproaching);
  EXPECT_FALSE(d.hazard);
}

namespace
{
/** The current of a 5.9 kg trash can pushed at 0.1 m/s in random:81 (session 19's recording): about 1.4 A, with a
 *  single-sample spike to 2.0 A and a dip to 0.6 A every half second. */
double trashCanCurrent(double t)
{
  const int sample = static_cast<int>(std::lround(t * 50.0)) % 25;
  return sample == 5 ? 2.0 : sample == 17 ? 0.6 : 1.4;
}

/** A push as the supervisor sees it: time, the robot's x, the pushed object's centroid x (it moves with the robot
 *  once pressed). */
struct PushRun
{
  double t = 0.0, x = 0.0, object = 0.6;
};

/** Pushes for duration s with current(t), the step check on (check), the object moving with the robot (moving) or
 *  standing (the robot closing the last of the gap, or pressing what does not move); returns the first decision
 *  that is not pushing, or the last one. */
template <typename Current>
Decision pushFor(PushSupervisor* sup, PushRun* run, double duration, Current current, bool check = true,
                 bool moving = true)
{
  Decision d;
  for (const double end = run->t + duration; run->t < end - 1e-9; run->t += 0.02, run->x += 0.002)
  {
    run->object += moving ? 0.002 : 0.0;
    Observation o = pushingObs(run->t, current(run->t), run->x);
    o.contact_step_check = check;
    o.object_valid = true;
    o.object_centroid = Eigen::Vector2d(run->object, 0.0);
    d = sup->update(o);
    if (d.mode != Mode::kPushing)
    {
      break;
    }
  }
  return d;
}

/** The supervisor with the rise check on (contact_step_current 0.5 A; off by default). */
SupervisorParams stepOn()
{
  SupervisorParams p;
  p.contact_step_current = 0.5;
  return p;
}

const auto kFreeDriving = [](double) { return 0.3; };
const auto kTwoObjects = [](double) { return 2.0; };
}  // namespace

TEST(PushSupervisor, ACurrentRiseWhileDrivingTheObjectOnStopsThePushWithoutAVerdict)
{
  // random:52 (session 18): a 3 kg box driven along the plan into a 4 kg neighbour it hid from the camera; the robot
  // pushed both until they wedged and the box was declared too heavy. The rise when they met is the sign.
  PushSupervisor sup(stepOn());
  PushRun run;
  // Closing the last 0.2 m at the free-driving 0.3 A (the object standing), then pressing it: under way.
  Decision d = pushFor(&sup, &run, 1.5, kFreeDriving, true, false);
  d = pushFor(&sup, &run, 4.0, trashCanCurrent);
  ASSERT_EQ(d.mode, Mode::kPushing) << "the spikes and dips of a steady push are no rise, nor is pressing it";
  const double met = run.t;
  d = pushFor(&sup, &run, 1.5, kTwoObjects);
  ASSERT_EQ(d.mode, Mode::kBackingOff);
  EXPECT_TRUE(d.contact_step);
  EXPECT_TRUE(d.reverse);
  EXPECT_FALSE(d.report_too_heavy) << "nothing is known about its weight";
  EXPECT_FALSE(d.hazard);
  EXPECT_EQ(d.pushed_object, 7u);
  EXPECT_GE(run.t - met, sup.params().current_hold_time);
  EXPECT_LE(run.t - met, sup.params().current_hold_time + 0.4);
  EXPECT_NE(d.reason.find("current rose from 1.4 A to 2.0 A"), std::string::npos) << d.reason;
  // The same push with the check off (the node: this way was stopped so before) goes on.
  PushSupervisor again(stepOn());
  PushRun second;
  pushFor(&again, &second, 1.5, kFreeDriving, false, false);
  pushFor(&again, &second, 4.0, trashCanCurrent, false);
  EXPECT_EQ(pushFor(&again, &second, 1.5, kTwoObjects, false).mode, Mode::kPushing);
}

TEST(PushSupervisor, ASlowRiseARiseAsThePushBeginsAndAStallAreNoCurrentRise)
{
  // 1.4 A rising by 0.05 A/s for 20 s (a box turning against the wall it slides along): the level follows.
  PushSupervisor slow(stepOn());
  PushRun run;
  pushFor(&slow, &run, 4.0, trashCanCurrent);
  const double t0 = run.t;
  EXPECT_EQ(pushFor(&slow, &run, 20.0, [t0](double now) { return trashCanCurrent(now) + 0.05 * (now - t0); }).mode,
            Mode::kPushing);
  // Pressing an object that does not move yet (the current rising from the free-driving level as the robot takes
  // the load): no level before it is under way, so no rise; its level is taken once it moves.
  PushSupervisor start(stepOn());
  run = PushRun();
  pushFor(&start, &run, 2.0, kFreeDriving, true, false);
  EXPECT_EQ(pushFor(&start, &run, 3.0, kTwoObjects, true, false).mode, Mode::kPushing);
  EXPECT_EQ(pushFor(&start, &run, 6.0, kTwoObjects).mode, Mode::kPushing);
  // Stopping (turning in place, held by the look-ahead check) starts the contact afresh: no level, no step.
  PushSupervisor paused(stepOn());
  run = PushRun();
  pushFor(&paused, &run, 4.0, trashCanCurrent);
  Observation turning = pushingObs(run.t, 0.3, run.x);
  turning.driving = false;
  turning.contact_step_check = true;
  paused.update(turning);
  run.t += 0.02;
  EXPECT_EQ(pushFor(&paused, &run, 1.6, kTwoObjects).mode, Mode::kPushing);
  // Driven into a wall, the current goes to the limit: a stall, judged as before (reported), not a rise.
  PushSupervisor wall(stepOn());
  run = PushRun();
  pushFor(&wall, &run, 4.0, trashCanCurrent);
  const Decision d = pushFor(&wall, &run, 2.0, [](double) { return 7.9; });
  ASSERT_EQ(d.mode, Mode::kBackingOff);
  EXPECT_TRUE(d.report_too_heavy);
  EXPECT_FALSE(d.contact_step);
  // Off with contact_step_current 0 (the default), and without the object's centroid.
  PushSupervisor none;
  run = PushRun();
  pushFor(&none, &run, 4.0, trashCanCurrent);
  EXPECT_EQ(pushFor(&none, &run, 1.5, kTwoObjects).mode, Mode::kPushing);
  PushSupervisor blind(stepOn());
  for (double t = 0.0; t < 8.0; t += 0.02)
  {
    Observation o = pushingObs(t, t < 5.0 ? 1.4 : 2.0, 0.1 * t);
    o.contact_step_check = true;  // object_valid false: no tracked object to see under way
    ASSERT_EQ(blind.update(o).mode, Mode::kPushing) << t;
  }
}

TEST(PushSupervisor, AStallAwayFromTheObjectIsNotTheObjects)
{
  // paper_2, box against the wall: turning in behind it the robot scrapes the wall 0.43 m short of the box, in
  // the push zone, and the current rises. That says nothing about the box: back off without a report, like a
  // stuck approach, and such back-offs run out like one (max_recoveries). Touching the box, the same stall is
  // the box's (control).
  auto scraping = [](double now, double gap)
  {
    Observation o = pushingObs(now, 7.9, 1.0);
    o.object_gap = gap;
    return o;
  };
  PushSupervisor sup;
  Decision d;
  double t = 0.0;
  for (; t < 5.0 && d.mode != Mode::kBackingOff; t += 0.02)
  {
    d = sup.update(scraping(t, 0.43));
  }
  ASSERT_EQ(d.mode, Mode::kBackingOff);
  EXPECT_FALSE(d.report_too_heavy);
  EXPECT_EQ(d.heavy_object, 0u);
  EXPECT_NE(d.reason.find("> 7.2 A"), std::string::npos) << d.reason;
  EXPECT_NE(d.reason.find("0.43 m short of object 7"), std::string::npos) << d.reason;
  EXPECT_EQ(d.approached, 7u) << "still on the way to its pre-push pose: a back-off on the way in";

  int back_offs = 1;
  for (; t < 2000.0 && d.mode != Mode::kFailed; t += 0.02)
  {
    const Mode before = sup.mode();
    d = sup.update(scraping(t, 0.43));
    back_offs += d.mode == Mode::kBackingOff && before != Mode::kBackingOff ? 1 : 0;
  }
  ASSERT_EQ(d.mode, Mode::kFailed) << "never gave up";
  EXPECT_EQ(back_offs, sup.params().max_recoveries);
  EXPECT_NE(d.reason.find("short of object 7"), std::string::npos) << d.reason;

  PushSupervisor touching;
  d = Decision();
  int reports = 0;
  for (t = 0.0; t < 500.0 && d.mode != Mode::kFailed; t += 0.02)
  {
    d = touching.update(scraping(t, 0.1));
    reports += d.report_too_heavy ? 1 : 0;
  }
  EXPECT_NE(d.mode, Mode::kFailed) << "control: a push of the object is no recovery";
  EXPECT_GT(reports, sup.params().max_recoveries);
  SupervisorParams bad;
  bad.contact_distance = -0.1;
  EXPECT_NE(bad.validate(), "");
}

TEST(PushSupervisor, NoProgressAbortsAndFreePathIsTaken)
{
  PushSupervisor sup;
  Decision d;
  double t = 0.0;
  for (; t < 10.0 && !d.report_too_heavy; t += 0.05)
  {
    d = sup.update(pushingObs(t, 2.0, 1.0));  // not moving
  }
  ASSERT_TRUE(d.report_too_heavy);
  EXPECT_NE(d.reason.find("no progress"), std::string::npos);
  EXPECT_NEAR(t, sup.params().progress_timeout, 0.2);

  PushSupervisor other;
  Observation far = pushingObs(0.0, 0.0, 0.0);
  far.distance_to_object = 2.0;
  EXPECT_EQ(other.update(far).mode, Mode::kApproaching);
  EXPECT_EQ(other.update(pushingObs(0.1, 2.0, 0.0)).mode, Mode::kPushing);
  Observation opened = pushingObs(0.2, 2.0, 0.0);
  opened.path_object = 0;
  EXPECT_EQ(other.update(opened).mode, Mode::kFollowing);
  Observation reached = opened;
  reached.goal_reached = true;
  EXPECT_EQ(other.update(reached).mode, Mode::kSucceeded);
  Observation failed = opened;
  failed.plan_failed = true;
  EXPECT_EQ(other.update(failed).mode, Mode::kFailed);
  EXPECT_STREQ(modeName(Mode::kBackingOff), "backing_off");
}

TEST(PushSupervisor, StuckWhileFollowingBacksOffWithoutReporting)
{
  PushSupervisor sup;
  Observation o = pushingObs(0.0, 8.0, 1.0);
  o.path_object = 0;
  Decision d;
  for (; o.now < 10.0 && d.mode != Mode::kBackingOff; o.now += 0.05)
  {
    d = sup.update(o);
  }
  EXPECT_EQ(d.mode, Mode::kBackingOff);
  EXPECT_FALSE(d.report_too_heavy);
  EXPECT_NE(d.reason.find("while following"), std::string::npos) << d.reason;
  // Turning on the spot (not driving) is not a stall ... until it has gone on for stuck_timeout without the
  // robot getting anywhere (e.g. held by the look-ahead check): then it backs off too.
  PushSupervisor turning;
  o.now = 0.0;
  o.driving = false;
  for (; o.now < turning.params().stuck_timeout - 0.1; o.now += 0.05)
  {
    EXPECT_EQ(turning.update(o).mode, Mode::kFollowing);
  }
  for (; o.now < turning.params().stuck_timeout + 0.5 && d.mode != Mode::kBackingOff; o.now += 0.05)
  {
    d = turning.update(o);
  }
  EXPECT_EQ(d.mode, Mode::kBackingOff);
  EXPECT_FALSE(d.report_too_heavy);
  // A gap in the observations (the node held the robot on stale inputs) restarts the clock.
  PushSupervisor held;
  o.now = 0.0;
  held.update(o);
  o.now = 7.0;
  EXPECT_EQ(held.update(o).mode, Mode::kFollowing);
  o.now = 7.05;
  EXPECT_EQ(held.update(o).mode, Mode::kFollowing);
}

TEST(PushSupervisor, StuckWhilePushingWithoutDrivingIsAStallOfTheObject)
{
  // Pushing, but the look-ahead check keeps stopping the robot: no motion for stuck_timeout reports it.
  PushSupervisor sup;
  Observation o = pushingObs(0.0, 1.0, 1.0);
  o.driving = false;
  Decision d;
  for (; o.now < 20.0 && d.mode != Mode::kBackingOff; o.now += 0.05)
  {
    d = sup.update(o);
  }
  EXPECT_EQ(d.mode, Mode::kBackingOff);
  EXPECT_TRUE(d.report_too_heavy);
  EXPECT_EQ(d.heavy_object, 7u);
  EXPECT_NEAR(o.now, sup.params().stuck_timeout, 0.2);
  EXPECT_NE(d.reason.find("while pushing"), std::string::npos) << d.reason;
}

namespace
{
/** Approaching object 7 two metres on, driving back and forth over 0.2 m (each wiggle defeats the stuck check). */
Observation wiggling(double now)
{
  Observation o = pushingObs(now, 1.0, 1.0 + 0.2 * std::abs(std::remainder(now, 1.0)) * 2.0);
  o.distance_to_object = 2.0;
  return o;
}

/** Runs sup from t until it backs off or until end; the last decision. */
Decision runUntilBackOff(PushSupervisor* sup, double* t, double end, Observation (*obs)(double))
{
  Decision d;
  for (; *t < end && d.mode != Mode::kBackingOff; *t += 0.05)
  {
    d = sup->update(obs(*t));
  }
  return d;
}
}  // namespace

TEST(PushSupervisor, DitheringWhileApproachingOscillatesAndNamesTheObject)
{
  PushSupervisor sup;
  double t = 0.0;
  const Decision d = runUntilBackOff(&sup, &t, 60.0, wiggling);
  ASSERT_EQ(d.mode, Mode::kBackingOff) << "never noticed";
  EXPECT_TRUE(d.oscillating);
  EXPECT_EQ(d.pushed_object, 7u);
  EXPECT_EQ(d.approached, 7u) << "a back-off on the way to its pre-push pose";
  EXPECT_FALSE(d.report_too_heavy);
  EXPECT_NEAR(t, sup.params().oscillation_timeout, 0.2);
  EXPECT_NE(d.reason.find("oscillating"), std::string::npos) << d.reason;
  EXPECT_NE(d.reason.find("while approaching"), std::string::npos) << d.reason;

  // Steady progress at 0.4 m/s never oscillates.
  PushSupervisor steady;
  t = 0.0;
  const Decision s = runUntilBackOff(&steady, &t, 60.0,
                                     [](double now)
                                     {
                                       Observation o = pushingObs(now, 1.0, 0.4 * now);
                                       o.distance_to_object = 2.0;
                                       return o;
                                     });
  EXPECT_NE(s.mode, Mode::kBackingOff) << s.reason;

  // Off with oscillation_timeout 0.
  SupervisorParams off;
  off.oscillation_timeout = 0.0;
  ASSERT_EQ(off.validate(), "");
  PushSupervisor never(off);
  t = 0.0;
  EXPECT_NE(runUntilBackOff(&never, &t, 60.0, wiggling).mode, Mode::kBackingOff);
  off.oscillation_distance = 0.0;
  EXPECT_NE(off.validate(), "");
}

TEST(PushSupervisor, AStuckApproachNamesTheObjectApproachedAndAStuckFollowNone)
{
  // Held still two metres before object 7 (a corner of the way to its pre-push pose): stuck, a back-off that names
  // the object approached, though no push of it is under way.
  PushSupervisor sup;
  double t = 0.0;
  const Decision d = runUntilBackOff(&sup, &t, 30.0,
                                     [](double now)
                                     {
                                       Observation o = pushingObs(now, 1.0, 1.0);
                                       o.distance_to_object = 2.0;
                                       return o;
                                     });
  ASSERT_EQ(d.mode, Mode::kBackingOff) << "never noticed";
  EXPECT_NE(d.reason.find("no progress"), std::string::npos) << d.reason;
  EXPECT_EQ(d.approached, 7u);
  EXPECT_EQ(d.pushed_object, 0u);
  EXPECT_FALSE(d.oscillating);
  // The same with no object on the path (following): nothing approached.
  PushSupervisor follow;
  t = 0.0;
  const Decision f = runUntilBackOff(&follow, &t, 30.0,
                                     [](double now)
                                     {
                                       Observation o = pushingObs(now, 1.0, 1.0);
                                       o.path_object = 0;
                                       o.distance_to_object = 2.0;
                                       return o;
                                     });
  ASSERT_EQ(f.mode, Mode::kBackingOff);
  EXPECT_EQ(f.approached, 0u);
}

TEST(LineUps, BackOffsOnTheWayToOnePrePushPoseGiveItUpAfterTheMaximum)
{
  LineUps line_ups(3, 0.2);
  const Eigen::Vector2d down(0.23, -0.97);  // random:52: re-latched within a few degrees after each back-off
  const Eigen::Vector2d at(3.3, -0.3);
  EXPECT_FALSE(line_ups.backedOff(1, down, at));
  // Re-latched a few degrees off; a push that stalled short of it nudged it 5 cm: the same way in.
  EXPECT_FALSE(line_ups.backedOff(1, Eigen::Vector2d(0.22, -0.98).normalized(), at + Eigen::Vector2d(0.05, 0.0)));
  EXPECT_EQ(line_ups.count(1), 2);
  EXPECT_EQ(line_ups.count(2), 0) << "per object";
  EXPECT_TRUE(line_ups.backedOff(1, down, at)) << "the third back-off";
  EXPECT_EQ(line_ups.count(1), 0) << "counted afresh once given up";
  // Another direction (more than 45 degrees off) counts afresh.
  EXPECT_FALSE(line_ups.backedOff(1, down, at));
  EXPECT_FALSE(line_ups.backedOff(1, down, at));
  const Eigen::Vector2d up = Eigen::Vector2d(-0.04, 1.0).normalized();
  EXPECT_FALSE(line_ups.backedOff(1, up, at));
  EXPECT_EQ(line_ups.count(1), 1);
  // A push that moved it (0.2 m) starts it afresh, as does a new goal.
  EXPECT_FALSE(line_ups.backedOff(1, up, at));
  EXPECT_EQ(line_ups.count(1), 2);
  EXPECT_FALSE(line_ups.backedOff(1, up, at + Eigen::Vector2d(0.0, 0.25))) << "moved: the first of a new count";
  EXPECT_EQ(line_ups.count(1), 1);
  EXPECT_FALSE(line_ups.backedOff(3, down, at));
  line_ups.reset();
  EXPECT_EQ(line_ups.count(3), 0);
  // 0 = never given up.
  LineUps never(0);
  for (int i = 0; i < 10; ++i)
  {
    EXPECT_FALSE(never.backedOff(1, down, at));
  }
}

TEST(PushSupervisor, APushRestartsTheOscillationClock)
{
  PushSupervisor sup;
  double t = 0.0;
  const double half = 0.6 * sup.params().oscillation_timeout;
  EXPECT_NE(runUntilBackOff(&sup, &t, half, wiggling).mode, Mode::kBackingOff);
  for (const double end = t + 1.0; t < end; t += 0.05)
  {
    EXPECT_EQ(sup.update(pushingObs(t, 1.0, 1.0 + 0.1 * (t - end + 1.0))).mode, Mode::kPushing);
  }
  const double resumed = t;
  const Decision d = runUntilBackOff(&sup, &t, resumed + 2.0 * half, wiggling);
  ASSERT_EQ(d.mode, Mode::kBackingOff);
  EXPECT_TRUE(d.oscillating);
  EXPECT_NEAR(t - resumed, sup.params().oscillation_timeout, 0.3);
}

TEST(PushSupervisor, RecoveriesThatGetNowhereRunOutAndFailTheGoal)
{
  // Following, wiggling in place: each oscillation backs off (0.4 m), the robot comes back, again. After
  // max_recoveries of them within recovery_distance the goal fails with the reason, the robot stopped.
  auto stuck_here = [](double now)
  {
    Observation o = wiggling(now);
    o.path_object = 0;  // following: no object on the way
    return o;
  };
  PushSupervisor sup;
  double t = 0.0;
  int back_offs = 0;
  Decision d;
  for (; t < 2000.0 && d.mode != Mode::kFailed; t += 0.05)
  {
    const Mode before = sup.mode();
    d = sup.update(stuck_here(t));
    back_offs += d.mode == Mode::kBackingOff && before != Mode::kBackingOff ? 1 : 0;
  }
  ASSERT_EQ(d.mode, Mode::kFailed) << "never gave up";
  EXPECT_EQ(back_offs, sup.params().max_recoveries);
  EXPECT_TRUE(d.stop);
  EXPECT_NE(d.reason.find("stuck: 8 back-offs"), std::string::npos) << d.reason;
  EXPECT_NE(d.reason.find("oscillating"), std::string::npos) << d.reason;

  // The same dithering, but the robot gets 1.5 m on between its bouts: it never gives up.
  PushSupervisor moving;
  t = 0.0;
  d = Decision();
  for (; t < 2000.0 && d.mode != Mode::kFailed; t += 0.05)
  {
    Observation o = stuck_here(t);
    o.position.x() += 1.5 * std::floor(t / 45.0);
    d = moving.update(o);
  }
  EXPECT_NE(d.mode, Mode::kFailed) << d.reason;

  // Off with max_recoveries 0.
  SupervisorParams off;
  off.max_recoveries = 0;
  ASSERT_EQ(off.validate(), "");
  PushSupervisor never(off);
  d = Decision();
  for (t = 0.0; t < 1000.0 && d.mode != Mode::kFailed; t += 0.05)
  {
    d = never.update(stuck_here(t));
  }
  EXPECT_NE(d.mode, Mode::kFailed);
  off.max_recoveries = -1;
  EXPECT_NE(off.validate(), "");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

TEST(JamMemory, AnObjectThatMovedThenStalledIsJammedNotTooHeavy)
{
  JamMemory jams(0.2, 2);
  // Too heavy: it never moved (perception noise of a few centimetres).
  jams.pushing(3, Eigen::Vector2d(2.0, 0.0));
  jams.pushing(3, Eigen::Vector2d(2.03, 0.01));  // only the first position of a push counts
  double moved = -1.0;
  EXPECT_FALSE(jams.stalled(3, Eigen::Vector2d(2.05, 0.02), &moved));
  EXPECT_NEAR(moved, 0.054, 0.001);
  EXPECT_TRUE(jams.jammed(3).empty());
  // Light but driven into a wall: moved 0.3 m along (0.8, -0.6), then stalled.
  jams.pushing(4, Eigen::Vector2d(2.0, -0.8));
  EXPECT_TRUE(jams.stalled(4, Eigen::Vector2d(2.24, -0.98), &moved));
  EXPECT_NEAR(moved, 0.3, 1e-9);
  ASSERT_EQ(jams.jammed(4).size(), 1u);
  EXPECT_NEAR(jams.jammed(4)[0].x(), 0.8, 1e-9);
  EXPECT_NEAR(jams.jammed(4)[0].y(), -0.6, 1e-9);
  // A stall without a recorded push start (never seen pushing) is too heavy.
  EXPECT_FALSE(jams.stalled(5, Eigen::Vector2d(0.0, 0.0)));
  // Bounded: after max_jams jams the next stall is too heavy even though it moved.
  jams.pushing(4, Eigen::Vector2d(2.24, -0.98));
  EXPECT_TRUE(jams.stalled(4, Eigen::Vector2d(2.54, -0.98)));
  jams.pushing(4, Eigen::Vector2d(2.54, -0.98));
  EXPECT_FALSE(jams.stalled(4, Eigen::Vector2d(2.84, -0.98)));
  EXPECT_EQ(jams.jammed(4).size(), 2u);
  jams.reset();
  EXPECT_TRUE(jams.jammed(4).empty());
}

TEST(JamMemory, AnUnmovedObjectHeldByAnObstacleIsBlockedUpToMaxJams)
{
  JamMemory jams(0.2, 2);
  jams.pushing(3, Eigen::Vector2d(2.0, 0.0));
  EXPECT_FALSE(jams.stalled(3, Eigen::Vector2d(2.02, 0.0))) << "it did not move";
  EXPECT_TRUE(jams.blocked(3, Eigen::Vector2d(0.0, 1.0)));  // a wall right ahead of it held it
  ASSERT_EQ(jams.jammed(3).size(), 1u);
  EXPECT_NEAR(jams.jammed(3)[0].y(), 1.0, 1e-12);
  // The push begins afresh: the next stall is measured from the next push's start.
  double moved = -1.0;
  EXPECT_FALSE(jams.stalled(3, Eigen::Vector2d(9.0, 0.0), &moved));
  EXPECT_EQ(moved, 0.0);
  jams.pushing(3, Eigen::Vector2d(2.0, 0.0));
  EXPECT_TRUE(jams.stalled(3, Eigen::Vector2d(2.3, 0.0))) << "moved, then jammed: the second jam";
  EXPECT_FALSE(jams.blocked(3, Eigen::Vector2d(-1.0, 0.0))) << "max_jams used up: too heavy after all";
  EXPECT_EQ(jams.jammed(3).size(), 2u);
  JamMemory never(0.2, 0);
  EXPECT_FALSE(never.blocked(4, Eigen::Vector2d(1.0, 0.0))) << "max_jams 0: every stall is too heavy";
}

TEST(JamMemory, HeldAgainTheWayItWasHeldBeforeIsTooHeavy)
{
  // random:11: a 2 kg box driven into a trolley, then pushed towards the wall four times, "blocked" each time,
  // because no other face within 90 degrees of the plan was left. The second push that way is no new jam.
  JamMemory jams(0.2, 2, 4);
  const Eigen::Vector2d south(-0.08, -1.0);
  jams.pushing(1, Eigen::Vector2d(1.0, -0.2));
  ASSERT_TRUE(jams.stalled(1, Eigen::Vector2d(2.3, -0.37))) << "moved 1.3 m, then jammed";
  EXPECT_TRUE(jams.blocked(1, south.normalized())) << "a new way, held: a jam";
  jams.pushing(1, Eigen::Vector2d(2.3, -0.37));
  EXPECT_FALSE(jams.stalled(1, Eigen::Vector2d(2.31, -0.38)));
  EXPECT_FALSE(jams.blocked(1, Eigen::Vector2d(-0.12, -0.99).normalized()))
      << "the same way again (9 degrees off), held again: nowhere to go from here, too heavy";
  EXPECT_FALSE(jams.wedged(1, Eigen::Vector2d(0.3, -0.95).normalized())) << "wedged the same way: too heavy too";
  EXPECT_TRUE(jams.wedged(1, Eigen::Vector2d(0.0, 1.0))) << "a way not tried yet is still a jam";
  EXPECT_EQ(jams.jammed(1).size(), 3u);
}

TEST(JamMemory, AnObjectDrivenAheadAlongThePlanIsMovedFar)
{
  JamMemory jams(0.2, 2);
  Eigen::Vector2d ahead;
  jams.pushing(7, Eigen::Vector2d(2.0, 0.0));
  EXPECT_FALSE(jams.movedFar(7, Eigen::Vector2d(2.9, 0.0), 1.0, &ahead)) << "0.9 m: keep pushing";
  ASSERT_TRUE(jams.movedFar(7, Eigen::Vector2d(3.0, 0.05), 1.0, &ahead));
  EXPECT_GT(ahead.x(), 0.99);
  EXPECT_TRUE(jams.jammed(7).empty()) << "the caller decides";
  EXPECT_FALSE(jams.movedFar(7, Eigen::Vector2d(3.5, 0.05), 1.0, &ahead)) << "measured afresh from 3.0";
  EXPECT_TRUE(jams.movedFar(7, Eigen::Vector2d(4.0, 0.05), 1.0, &ahead));
  jams.addJam(7, ahead);
  ASSERT_EQ(jams.jammed(7).size(), 1u);
  // A push that ended (free path) and a later one: measured from the later start.
  jams.notPushing();
  jams.pushing(7, Eigen::Vector2d(4.0, 0.05));
  double moved = -1.0;
  EXPECT_FALSE(jams.stalled(7, Eigen::Vector2d(4.05, 0.05), &moved));
  EXPECT_NEAR(moved, 0.05, 1e-9);
  jams.pushing(7, Eigen::Vector2d(4.0, 0.05));
  EXPECT_FALSE(jams.movedFar(7, Eigen::Vector2d(9.0, 0.0), 0.0, &ahead)) << "0 = off";
  jams.addJam(7, ahead);
  EXPECT_FALSE(jams.movedFar(7, Eigen::Vector2d(9.0, 0.0), 1.0, &ahead)) << "max_jams used up";
}

TEST(JamMemory, AStallRightAfterARedirectIsAJamAndTheRedirectIsNone)
{
  // Driven 1 m ahead along the plan (movedFar), redirected (avoid), and the current, already high against the
  // wall ahead, stalls the push 0.3 s later: the object moved 1 m in this push, so it is jammed, not too heavy.
  JamMemory jams(0.2, 1);
  Eigen::Vector2d ahead;
  jams.pushing(7, Eigen::Vector2d(2.0, 0.0));
  ASSERT_TRUE(jams.movedFar(7, Eigen::Vector2d(3.0, 0.0), 1.0, &ahead));
  jams.avoid(7, ahead);
  jams.pushing(7, Eigen::Vector2d(3.0, 0.0));  // still the same push: its start stays at 2.0
  double moved = -1.0;
  EXPECT_TRUE(jams.stalled(7, Eigen::Vector2d(3.02, 0.0), &moved)) << "the redirect used up no jam";
  EXPECT_NEAR(moved, 1.02, 1e-9);
  EXPECT_EQ(jams.jammed(7).size(), 2u) << "both directions are avoided";
  jams.pushing(7, Eigen::Vector2d(3.02, 0.0));
  EXPECT_FALSE(jams.stalled(7, Eigen::Vector2d(3.5, 0.0))) << "max_jams 1 used up by the jam: too heavy now";
  jams.avoid(7, Eigen::Vector2d(0.0, 1.0));
  EXPECT_EQ(jams.jammed(7).size(), 3u);
}

TEST(JamMemory, AnObjectThatMovedBeforeIsWedgedNotTooHeavyUntilItsJamsRunOut)
{
  JamMemory jams(0.2, 1, 3);
  const Eigen::Vector2d up(0.0, 1.0);
  // Never moved: a stall without an obstacle ahead is too heavy at once.
  jams.pushing(2, Eigen::Vector2d(1.0, 0.0));
  EXPECT_FALSE(jams.stalled(2, Eigen::Vector2d(1.02, 0.0)));
  EXPECT_FALSE(jams.wedged(2, up)) << "a heavy object never moved";
  EXPECT_FALSE(jams.movedBefore(2));
  // Object 5 moved 0.5 m in a push that ended without a stall (the way opened), then stalls where it is.
  jams.pushing(5, Eigen::Vector2d(2.0, 0.0));
  jams.pushing(5, Eigen::Vector2d(2.5, 0.0));
  EXPECT_TRUE(jams.movedBefore(5));
  jams.notPushing();
  jams.pushing(5, Eigen::Vector2d(2.5, 0.0));
  EXPECT_FALSE(jams.stalled(5, Eigen::Vector2d(2.51, 0.0))) << "it did not move in this push";
  EXPECT_TRUE(jams.wedged(5, up)) << "it moved before: light enough, something holds it";
  ASSERT_EQ(jams.jammed(5).size(), 1u);
  EXPECT_NEAR(jams.jammed(5)[0].y(), 1.0, 1e-12);
  EXPECT_TRUE(jams.wedged(5, Eigen::Vector2d(1.0, 0.0)));
  EXPECT_TRUE(jams.wedged(5, Eigen::Vector2d(0.0, -1.0)));
  EXPECT_FALSE(jams.wedged(5, Eigen::Vector2d(-1.0, 0.0))) << "max_jams_moved (3) used up: too heavy after all";
  JamMemory same(0.2, 1);
  same.pushing(5, Eigen::Vector2d(2.0, 0.0));
  EXPECT_TRUE(same.stalled(5, Eigen::Vector2d(2.5, 0.0)));
  EXPECT_FALSE(same.wedged(5, up)) << "max_jams_moved defaults to max_jams";
}

TEST(HeavyVerdicts, AVerdictThatLeavesNoPathIsWithdrawnLatestFirstUntilItsRetriesRunOut)
{
  HeavyVerdicts verdicts(1);
  const Eigen::Vector2d east(1.0, 0.0), north(0.0, 1.0);
  std::vector<Eigen::Vector2d> stalls;
  EXPECT_EQ(verdicts.retry(&stalls), 0u) << "nothing found too heavy: nothing to withdraw";
  verdicts.found(3, east);
  verdicts.found(7, north);
  EXPECT_FALSE(verdicts.withdrawn(7));
  // No path: the latest verdict goes first, with the way it stalled (to push it another way).
  ASSERT_EQ(verdicts.retry(&stalls), 7u);
  EXPECT_TRUE(verdicts.withdrawn(7));
  EXPECT_FALSE(verdicts.withdrawn(3));
  ASSERT_EQ(stalls.size(), 1u);
  EXPECT_NEAR(stalls[0].y(), 1.0, 1e-12);
  // Found too heavy again (the other way too): it is lethal for good, the older verdict is withdrawn next.
  verdicts.found(7, east);
  EXPECT_FALSE(verdicts.withdrawn(7));
  EXPECT_EQ(verdicts.count(7), 2);
  ASSERT_EQ(verdicts.retry(&stalls), 3u);
  EXPECT_NEAR(stalls[0].x(), 1.0, 1e-12);
  verdicts.found(3, north);
  EXPECT_EQ(verdicts.retry(&stalls), 0u) << "every verdict used its retry";
  EXPECT_FALSE(verdicts.withdrawn(3));
  EXPECT_FALSE(verdicts.withdrawn(7));
  // A new goal starts afresh; with no retries a verdict is never withdrawn.
  verdicts.reset();
  EXPECT_EQ(verdicts.count(7), 0);
  HeavyVerdicts never(0);
  never.found(3, east);
  EXPECT_EQ(never.retry(&stalls), 0u);
}

TEST(HeavyVerdicts, StartingOverWithdrawsAllButTheKeptVerdictsAndGivesTheirObjectsTheirRetriesAfresh)
{
  HeavyVerdicts verdicts(1);
  const Eigen::Vector2d east(1.0, 0.0), north(0.0, 1.0);
  std::vector<Eigen::Vector2d> stalls;
  verdicts.found(3, east);   // a barrel that stalled the drive unmoved: kept
  verdicts.found(7, north);  // a box that moved first: in doubt
  verdicts.found(9, east);
  ASSERT_EQ(verdicts.retry(&stalls), 9u);  // 9's retry used, then found again
  verdicts.found(9, north);
  EXPECT_EQ(verdicts.count(9), 2);
  const std::vector<uint32_t> withdrawn = verdicts.startOver({ 3 });
  EXPECT_EQ(withdrawn, (std::vector<uint32_t>{ 7, 9 })) << "in the order found";
  EXPECT_TRUE(verdicts.withdrawn(7));
  EXPECT_TRUE(verdicts.withdrawn(9));
  EXPECT_FALSE(verdicts.withdrawn(3));
  EXPECT_EQ(verdicts.inForce(), (std::vector<uint32_t>{ 3 }));
  EXPECT_EQ(verdicts.count(3), 1) << "a kept verdict keeps its count";
  EXPECT_EQ(verdicts.count(9), 0) << "a withdrawn one starts afresh";
  // Found too heavy again after the start over: 9 has its retry again, and goes first (found last).
  verdicts.found(9, east);
  EXPECT_FALSE(verdicts.withdrawn(9));
  ASSERT_EQ(verdicts.retry(&stalls), 9u);
  ASSERT_EQ(stalls.size(), 1u) << "only the stall since the start over is avoided";
  EXPECT_NEAR(stalls[0].x(), 1.0, 1e-12);
  // Keeping everything withdraws nothing.
  HeavyVerdicts all(1);
  all.found(4, east);
  EXPECT_TRUE(all.startOver({ 4 }).empty());
  EXPECT_EQ(all.inForce(), (std::vector<uint32_t>{ 4 }));
}

TEST(PushSupervisor, AStalledPushThatNeverPressedSaysSo)
{
  // Pushing mode, but the robot stands still (stopped for an obstacle ahead, turning in place) at low current for
  // the stuck timeout: reported as not pressed (the node takes it as a jam). Control: at the limit it pressed.
  for (const double amps : { 0.4, 2.8 })
  {
    SupervisorParams p;
    p.current_hold_time = 100.0;  // only the progress rules can fire
    PushSupervisor sup(p);
    Observation o;
    o.has_goal = o.has_path = o.currents_valid = true;
    o.path_object = 4;
    o.distance_to_object = 0.0;
    o.current_limit = 3.0;
    o.current = amps;
    Decision d;
    for (int k = 0; k <= 100 && d.mode != Mode::kBackingOff; ++k)
    {
      o.now = 0.1 * k;
      d = sup.update(o);
    }
    ASSERT_EQ(d.mode, Mode::kBackingOff) << amps << " A";
    ASSERT_TRUE(d.report_too_heavy) << d.reason;
    EXPECT_EQ(d.heavy_object, 4u);
    EXPECT_EQ(d.pressed, amps > 1.5) << amps << " A: " << d.reason;
    EXPECT_EQ(d.reason.find("current at most") != std::string::npos, amps < 1.5) << d.reason;
  }
}
