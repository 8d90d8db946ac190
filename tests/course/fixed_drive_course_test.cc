// The fixed-drive evaluation end to end on worlds/quick.yaml
// (tools/eval/fixed_drive.h): one drive, three learner settings scored on
// its frames. Every setting scores the same points (the same truth counts
// and the same stereo tally); a shadow with the drive's own settings scores
// exactly what the drive did; the settings differ in the learner's answers
// only; and the drive's log replays exactly.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tools/eval/fixed_drive.h"
#include "tools/replay/replay.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;

TEST(FixedDriveCourseTest, EverySettingIsScoredOnTheSamePointsOfOneDrive) {
  FixedDriveOptions o;
  o.world = "quick";
  o.out_dir = ::testing::TempDir() + "/fixed_drive_quick";
  fs::remove_all(o.out_dir);
  o.variants = {{FeatureSetting::kAll, std::nullopt},
                {FeatureSetting::kNoColor, std::nullopt},
                {FeatureSetting::kAll, 0.2}};
  const FixedDriveEvaluation e = EvaluateFixedDrive(o);
  ASSERT_EQ(e.variants.size(), 3u);
  const EvaluationScores& d = e.drive.scores;
  std::printf("drive: %s\n", SummaryLine(d).c_str());
  for (std::size_t k = 0; k < 3; ++k) std::printf("%s: %s\n", o.variants[k].Label().c_str(), SummaryLine(e.variants[k]).c_str());
  EXPECT_TRUE(e.drive.reached_goal);
  EXPECT_GT(d.frames, 300);
  EXPECT_GT(d.all.points, 900);
  EXPECT_GT(d.all.obstacle_points, 30) << "quick has obstacles in view";
  // The shadow with the drive's own settings is the drive, point for point.
  EXPECT_EQ(ScoresToJson(e.variants[0]), ScoresToJson(d));
  for (const EvaluationScores& v : e.variants) {
    EXPECT_EQ(v.frames, d.frames);
    EXPECT_EQ(v.all.points, d.all.points);
    EXPECT_EQ(v.all.ground_points, d.all.ground_points);
    EXPECT_EQ(v.all.obstacle_points, d.all.obstacle_points);
    EXPECT_EQ(TallyToJson(v.stereo_obstacle_detection), TallyToJson(d.stereo_obstacle_detection))
        << "stereo does not depend on the learner's settings";
  }
  // The settings' answers differ.
  EXPECT_NE(e.variants[1].all.correct, d.all.correct) << "no-color scored as all";
  EXPECT_GT(e.variants[2].all.unknown, d.all.unknown) << "a stricter accept threshold leaves more windows unknown";

  ASSERT_TRUE(fs::exists(e.log_path));
  ReplayOptions replay;
  replay.log_path = e.log_path;
  replay.out_dir = o.out_dir + "/replay";
  const ReplayReport r = ReplayLog(replay);
  EXPECT_TRUE(r.identical()) << r.command_mismatches << " of " << r.commands_compared << " commands differ";
}

}  // namespace
}  // namespace lagr::tools
