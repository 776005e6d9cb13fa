// The rotate recovery (look-around before a goal aborts), without ROS.
#include <gtest/gtest.h>

#include <cmath>

#include "swipebot_planner/rotate_recovery.h"

using namespace swipebot_planner;

namespace
{
/** Turns a robot at rate (a fraction of the command it follows) from yaw0 until the recovery ends; the time taken. */
double turnUntilDone(RotateRecovery* r, double yaw0, double rate, double dt, double* yaw_out)
{
  double yaw = yaw0, now = 0.0;
  r->start(Eigen::Vector2d(1.0, 2.0), yaw, now);
  for (int i = 0; i < 100000 && r->active(); ++i)
  {
    const double w = r->update(std::remainder(yaw, 2.0 * M_PI), now);
    EXPECT_GE(w, 0.0);
    yaw += rate * w * dt;
    now += dt;
  }
  *yaw_out = yaw;
  return now;
}
}  // namespace

TEST(RotateRecovery, TurnsOnceInPlaceAcrossTheWrapThenStops)
{
  RotateRecoveryParams p;
  p.speed = 0.5;
  RotateRecovery r(p);
  ASSERT_TRUE(r.available(Eigen::Vector2d(1.0, 2.0)));
  double yaw = 0.0;
  const double t = turnUntilDone(&r, 3.0, 1.0, 0.05, &yaw);  // starts just below +pi: the yaw wraps within a cycle
  EXPECT_FALSE(r.active());
  EXPECT_NEAR(r.turned(), 2.0 * M_PI, 0.5 * 0.05 + 1e-9) << "one full turn, not stopped by the wrap";
  EXPECT_NEAR(t, 2.0 * M_PI / 0.5, 0.1);
  EXPECT_DOUBLE_EQ(r.update(yaw, t + 1.0), 0.0) << "over: nothing more commanded";
}

TEST(RotateRecovery, OncePerPlaceUntilTheRobotHasMovedOrANewGoal)
{
  RotateRecoveryParams p;
  p.distance = 0.5;
  RotateRecovery r(p);
  double yaw = 0.0;
  turnUntilDone(&r, 0.0, 1.0, 0.05, &yaw);
  EXPECT_FALSE(r.available(Eigen::Vector2d(1.3, 2.0))) << "0.3 m from where it turned";
  EXPECT_TRUE(r.available(Eigen::Vector2d(1.0, 2.6))) << "0.6 m away";
  r.start(Eigen::Vector2d(1.0, 2.6), 0.0, 0.0);
  EXPECT_FALSE(r.available(Eigen::Vector2d(5.0, 5.0))) << "not while one runs";
  r.stop();
  EXPECT_FALSE(r.active());
  EXPECT_FALSE(r.available(Eigen::Vector2d(1.0, 2.7))) << "a stopped one still counts where it began";
  r.reset();
  EXPECT_TRUE(r.available(Eigen::Vector2d(1.0, 2.7))) << "a new goal forgets them";
  p.enabled = false;
  EXPECT_FALSE(RotateRecovery(p).available(Eigen::Vector2d(9.0, 9.0))) << "disabled";
}

TEST(RotateRecovery, AHeldRobotStopsTurningAfterTwiceTheTimeOfATurn)
{
  RotateRecoveryParams p;
  p.speed = 0.5;
  RotateRecovery r(p);
  double yaw = 0.0;
  const double t = turnUntilDone(&r, 0.0, 0.0, 0.05, &yaw);  // wedged: the commanded turn never happens
  EXPECT_FALSE(r.active());
  EXPECT_NEAR(t, 2.0 * 2.0 * M_PI / 0.5, 0.1);
  EXPECT_NEAR(r.turned(), 0.0, 1e-12);
}

TEST(RotateRecovery, ValidateRejectsNonsense)
{
  EXPECT_EQ(RotateRecoveryParams().validate(), "");
  RotateRecoveryParams p;
  p.speed = 0.0;
  EXPECT_NE(p.validate(), "");
  p = RotateRecoveryParams();
  p.angle = NAN;
  EXPECT_NE(p.validate(), "");
  p = RotateRecoveryParams();
  p.distance = -1.0;
  EXPECT_NE(p.validate(), "");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
