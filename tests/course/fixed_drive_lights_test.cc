// The fixed-drive evaluation under other lights (tools/eval/fixed_drive.h,
// --light-variants) end to end on worlds/quick.yaml cut to its first 15 s:
// real Bullet, OSMesa, SGBM stereo and learner. The `world` light renders the
// drive's own images again, so its shadows score exactly what the drive's own
// shadows score; under shadows the images differ, so the scores do, on the
// same points with the same truth; eval.json names each entry's light and is
// the same, byte for byte, from a second drive.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tools/common/atomic_file.h"
#include "tools/common/data_dir.h"
#include "tools/eval/fixed_drive.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;

// worlds/quick.yaml with a 15 s time limit: a part of the drive, in seconds of test time.
std::string ShortQuickWorld() {
  std::string yaml = ReadFileToString(DataPath("worlds/quick.yaml"));
  const std::string limit = "time_limit_s: 180";
  const std::size_t at = yaml.find(limit);
  if (at == std::string::npos) throw std::runtime_error("worlds/quick.yaml: no '" + limit + "'");
  yaml.replace(at, limit.size(), "time_limit_s: 15");
  const std::string path = ::testing::TempDir() + "/quick_15s.yaml";
  WriteFileAtomically(path, std::string_view(yaml));
  return path;
}

FixedDriveOptions Options(const std::string& out_dir) {
  FixedDriveOptions o;
  o.world = ShortQuickWorld();
  o.out_dir = out_dir;
  fs::remove_all(o.out_dir);
  o.variants = {{FeatureSetting::kAll, std::nullopt}, {FeatureSetting::kNoColor, std::nullopt}};
  o.lights = ParseLightVariants("world,shadows");
  o.scoring.points_per_frame = 20;
  return o;
}

TEST(FixedDriveLightsTest, WorldLightScoresAsTheDriveAndShadowsScoreOtherwiseOnTheSameTruth) {
  const FixedDriveOptions o = Options(::testing::TempDir() + "/fixed_drive_lights");
  const FixedDriveEvaluation e = EvaluateFixedDrive(o);
  ASSERT_EQ(e.variants.size(), 2u);
  ASSERT_EQ(e.light_variants.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    std::printf("%s, drive's images: %s\n", o.variants[k].Label().c_str(), SummaryLine(e.variants[k]).c_str());
    for (std::size_t l = 0; l < 2; ++l) {
      std::printf("%s, light %s: %s\n", o.variants[k].Label().c_str(), o.lights[l].name.c_str(),
                  SummaryLine(e.light_variants[l][k]).c_str());
    }
  }
  EXPECT_GT(e.drive.scores.frames, 50);
  EXPECT_GT(e.drive.scores.all.obstacle_points, 50) << "the fence is in view in the first 15 s";
  for (std::size_t k = 0; k < 2; ++k) {
    const EvaluationScores& own = e.variants[k];
    const EvaluationScores& world = e.light_variants[0][k];
    const EvaluationScores& shadows = e.light_variants[1][k];
    EXPECT_EQ(ScoresToJson(world), ScoresToJson(own)) << o.variants[k].Label() << ": world light = the drive's images";
    // The same points and truth under shadows.
    EXPECT_EQ(shadows.frames, own.frames);
    EXPECT_EQ(shadows.all.points, own.all.points);
    EXPECT_EQ(shadows.all.ground_points, own.all.ground_points);
    EXPECT_EQ(shadows.all.obstacle_points, own.all.obstacle_points);
    // Other images: stereo and the learner answer otherwise.
    EXPECT_NE(TallyToJson(shadows.stereo_obstacle_detection), TallyToJson(own.stereo_obstacle_detection))
        << o.variants[k].Label() << ": stereo on shadowed images scored as on the drive's";
    EXPECT_NE(TallyToJson(shadows.all), TallyToJson(own.all)) << o.variants[k].Label();
  }
  const nlohmann::json j = FixedDriveToJson(o, e);
  ASSERT_EQ(j["variants"].size(), 6u);
  EXPECT_EQ(j["variants"][0]["light"], "drive");
  EXPECT_EQ(j["variants"][2]["light"], "world");
  EXPECT_EQ(j["variants"][5]["light"], "shadows");
  EXPECT_EQ(j["variants"][5]["features"], "no-color");
  ASSERT_EQ(j["lights"].size(), 3u);
  EXPECT_EQ(j["lights"][1]["lighting"], j["lights"][0]["lighting"]);
  EXPECT_FALSE(j["lights"][0]["lighting"]["shadows"].get<bool>());
  EXPECT_TRUE(j["lights"][2]["lighting"]["shadows"].get<bool>());
  const std::string md = FixedDriveMarkdown(o, e);
  EXPECT_NE(md.find("## Light: shadows"), std::string::npos) << md;
  EXPECT_NE(md.find("## Light: world"), std::string::npos) << md;

  // A second drive of the same world and seed: the same eval.json.
  const FixedDriveOptions again = Options(o.out_dir);
  const FixedDriveEvaluation e2 = EvaluateFixedDrive(again);
  EXPECT_EQ(FixedDriveToJson(again, e2).dump(2), j.dump(2));
}

}  // namespace
}  // namespace lagr::tools
