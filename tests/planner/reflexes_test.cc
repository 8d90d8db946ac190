#include "planner/driving/reflexes.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "tests/planner/planner_test_helpers.h"

namespace lagr::planner {
namespace {

class ReflexesTest : public ::testing::Test {
 protected:
  ReflexOutput Update(double t, double x, bool pressed, double ir_m, double current_a, bool forward) {
    car_.t = t;
    car_.x = x;
    return reflexes_.Update(car_.Pose(), {t, pressed}, {t, ir_m, 2.0, 2.0}, {t, current_a, current_a, 0.0},
                             forward ? DriveIntent::kForward : DriveIntent::kNone);
  }
  testing::Unicycle car_;
  Reflexes reflexes_{ReflexOptions{}, RobotDescription{}, RobotDescription{}.drive.max_speed_mps};
};

TEST_F(ReflexesTest, IrSlowsThenStops) {
  EXPECT_DOUBLE_EQ(Update(0.0, 0.0, false, 2.0, 1.0, true).speed_limit_mps, 1.3);
  EXPECT_NEAR(Update(0.1, 0.0, false, 0.675, 1.0, true).speed_limit_mps, 0.65, 1e-9);
  EXPECT_DOUBLE_EQ(Update(0.2, 0.0, false, 0.3, 1.0, true).speed_limit_mps, 0.0);
}

TEST_F(ReflexesTest, BumperStopsThenBacksUpOneMetreThenAsksForAReplan) {
  const ReflexOutput hit = Update(0.0, 5.0, true, 2.0, 1.0, true);
  EXPECT_EQ(hit.event, ReflexEvent::kBumper);
  ASSERT_TRUE(hit.override_command.has_value());
  EXPECT_EQ(hit.override_command->left_mps, 0.0);
  ASSERT_EQ(hit.hit_cells.size(), 7u);
  EXPECT_NEAR(hit.hit_cells[3].position_W_m.x(), 5.7, 1e-9);
  EXPECT_EQ(hit.hit_cells[3].source, EvidenceSource::kBumper);
  const ReflexOutput back = Update(0.1, 4.7, false, 2.0, 1.0, true);
  ASSERT_TRUE(back.override_command.has_value());
  EXPECT_LT(back.override_command->left_mps, 0.0);
  EXPECT_FALSE(back.backup_finished);
  const ReflexOutput done = Update(2.6, 4.0, false, 2.0, 1.0, true);
  EXPECT_TRUE(done.backup_finished);
  EXPECT_FALSE(done.override_command.has_value());
}

TEST_F(ReflexesTest, NoProgressForStuckTimeIsHandledLikeAHit) {
  ReflexOutput o;
  for (int k = 0; k <= 41 && o.event == ReflexEvent::kNone; ++k) o = Update(0.1 * k, 1.0 + 0.001 * k, false, 2.0, 5.0, true);
  EXPECT_EQ(o.event, ReflexEvent::kStuck);
  EXPECT_NEAR(car_.t, 4.0, 0.11);
  EXPECT_EQ(o.hit_cells.front().source, EvidenceSource::kStall);
}

// Turning in place while the heading and position stand still (wedged, high-
// centred, wheels in the air): stuck after stuck_time_s, with no cells marked.
TEST_F(ReflexesTest, TurningInPlaceWithoutTurningIsStuck) {
  ReflexOutput o;
  double t = 0.0;
  for (int k = 0; k <= 60 && o.event == ReflexEvent::kNone; ++k) {
    t = 0.1 * k;
    car_.t = t;
    car_.yaw = 0.001 * k;  // gyro noise, not a turn
    o = reflexes_.Update(car_.Pose(), {t, false}, {t, 2.0, 2.0, 2.0}, {t, 25.0, 25.0, 0.0}, DriveIntent::kTurnInPlace);
  }
  std::printf("stuck turning in place at t = %.1f s (stuck_time_s %.1f)\n", t, ReflexOptions{}.stuck_time_s);
  EXPECT_EQ(o.event, ReflexEvent::kStuck);
  EXPECT_NEAR(t, ReflexOptions{}.stuck_time_s, 0.11);
  EXPECT_TRUE(o.hit_cells.empty()) << "a stuck turn says nothing of where the obstacle is";
  ASSERT_TRUE(o.override_command.has_value());
  const ReflexOutput back = reflexes_.Update(car_.Pose(), {t + 0.1, false}, {t + 0.1, 2.0, 2.0, 2.0},
                                             {t + 0.1, 1.0, 1.0, 0.0}, DriveIntent::kNone);
  ASSERT_TRUE(back.override_command.has_value());
  EXPECT_LT(back.override_command->left_mps, 0.0) << "backs up as after a hit";
}

// A turn that turns, even slowly (0.1 rad/s, a tenth of the follower's rate, as
// in tall grass), is never stuck; nor is a turn that does not turn but moves.
TEST_F(ReflexesTest, TurningInPlaceThatTurnsOrMovesIsNotStuck) {
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.1 * k;
    car_.t = t;
    car_.yaw = 0.01 * k;
    const ReflexOutput o = reflexes_.Update(car_.Pose(), {t, false}, {t, 2.0, 2.0, 2.0}, {t, 25.0, 25.0, 0.0},
                                            DriveIntent::kTurnInPlace);
    ASSERT_EQ(o.event, ReflexEvent::kNone) << "at t = " << t << " s, yaw " << car_.yaw << " rad";
  }
  Reflexes fresh{ReflexOptions{}, RobotDescription{}, RobotDescription{}.drive.max_speed_mps};
  testing::Unicycle car;
  for (int k = 0; k <= 200; ++k) {
    car.t = 0.1 * k;
    car.x = 0.01 * k;  // sliding sideways down a slope while trying to turn: it moves
    const ReflexOutput o = fresh.Update(car.Pose(), {car.t, false}, {car.t, 2.0, 2.0, 2.0},
                                        {car.t, 25.0, 25.0, 0.0}, DriveIntent::kTurnInPlace);
    ASSERT_EQ(o.event, ReflexEvent::kNone) << "at t = " << car.t << " s";
  }
}

TEST_F(ReflexesTest, HighCurrentAtRestForStallTimeIsAStall) {
  EXPECT_EQ(Update(0.0, 0.0, false, 2.0, 25.0, true).event, ReflexEvent::kNone);
  EXPECT_EQ(Update(0.4, 0.0, false, 2.0, 25.0, true).event, ReflexEvent::kNone);
  const ReflexOutput o = Update(0.5, 0.0, false, 2.0, 25.0, true);
  EXPECT_EQ(o.event, ReflexEvent::kStall);
  ASSERT_FALSE(o.hit_cells.empty());
  EXPECT_EQ(o.hit_cells.front().source, EvidenceSource::kStall);
}

TEST_F(ReflexesTest, HighCurrentWhileMovingIsNoStall) {
  // Accelerating, or pushing through tall grass, draws high current too.
  car_.v = 0.8;
  for (int k = 0; k <= 20; ++k) {
    EXPECT_EQ(Update(0.1 * k, 0.08 * k, false, 2.0, 25.0, true).event, ReflexEvent::kNone) << "at t = " << 0.1 * k;
  }
}

}  // namespace
}  // namespace lagr::planner
