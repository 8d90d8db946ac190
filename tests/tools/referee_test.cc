// The referee's attitude record: the largest true |roll| and |pitch| of a run,
// whether the vehicle tipped (true tilt reached Referee::kTippedTiltDeg), and
// whether the robot itself ended the run tipped.
#include "tools/course/referee.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sim/world/heightfield.h"
#include "sim/world/world.h"
#include "sim/world/world_loader.h"

namespace lagr::tools {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

Eigen::Isometry3d Pose(double x_m, double yaw_deg, double pitch_deg, double roll_deg) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(yaw_deg * kRad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch_deg * kRad, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll_deg * kRad, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(x_m, 0.0, 0.0);
  return X;
}

class RefereeTest : public ::testing::Test {
 protected:
  RefereeTest() { task_.goal_W_m = Eigen::Vector2d(8, 0); }
  sim::World world_ = sim::LoadWorldFromString(
      "name: flat\nterrain: {min: [-10, -10], max: [10, 10], base_material: dirt}\n"
      "course: {start: [0, 0], goal: [8, 0]}\n",
      "flat.yaml");
  sim::Heightfield heightfield_ = sim::Heightfield::Build(world_);
  sim::TrueMap truth_ = sim::TrueMap::Build(world_, heightfield_);
  CourseTask task_;
};

TEST_F(RefereeTest, RecordsTheLargestRollAndPitchAndNoTipOnAGrade) {
  Referee referee(truth_, task_, 0.01);
  referee.StartRun(1, 0.0, Pose(0, 0, 0, 0));
  referee.OnStep(0.01, Pose(0.1, 30, -20, 5));
  referee.OnStep(0.02, Pose(0.2, 170, 10, -35));
  referee.OnStep(0.03, Pose(0.3, -90, 3, 2));
  const RunResult r = referee.EndRun(0.03);
  EXPECT_NEAR(r.max_roll_deg, 35.0, 1e-9);
  EXPECT_NEAR(r.max_pitch_deg, 20.0, 1e-9);
  EXPECT_FALSE(r.tipped) << "a 35 deg roll with 10 deg pitch tilts about 36 deg, short of 60";
  EXPECT_FALSE(r.tip_detected);
}

TEST_F(RefereeTest, ATiltPastSixtyDegreesIsATip) {
  Referee referee(truth_, task_, 0.01);
  referee.StartRun(1, 0.0, Pose(0, 0, 0, 0));
  // 45 deg of roll and 45 of pitch: the up axis is 60 deg off the vertical.
  referee.OnStep(0.01, Pose(0.1, 0, 45.5, 45.5));
  referee.OnStep(0.02, Pose(0.1, 0, 0, 0));
  planner::NavigatorOutput out;
  out.status = planner::NavigatorStatus::kTipped;
  referee.OnNavigator(out);
  const RunResult r = referee.EndRun(0.02);
  EXPECT_TRUE(r.tipped) << "max roll " << r.max_roll_deg << ", pitch " << r.max_pitch_deg;
  EXPECT_TRUE(r.tip_detected);
  // A new run starts clean.
  referee.StartRun(2, 1.0, Pose(0, 0, 0, 0));
  referee.OnStep(1.01, Pose(0.1, 0, 1, 1));
  const RunResult r2 = referee.EndRun(1.01);
  EXPECT_FALSE(r2.tipped);
  EXPECT_NEAR(r2.max_roll_deg, 1.0, 1e-9);
}

}  // namespace
}  // namespace lagr::tools
