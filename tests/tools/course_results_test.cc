#include "tools/course/course_report.h"
#include "tools/course/course_results.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace lagr::tools {
namespace {

using ::testing::DoubleNear;
using ::testing::HasSubstr;

CourseResults ThreeRuns(double t1, double t2, double t3) {
  CourseResults r;
  r.world = "quick";
  r.mode = "learn";
  r.seed = 7;
  for (int k = 1; k <= 3; ++k) {
    RunResult run;
    run.run = k;
    run.reached_goal = true;
    run.time_s = k == 1 ? t1 : k == 2 ? t2 : t3;
    run.path_length_m = 30.0 + k;
    run.wall_s = 2.0;
    run.realtime_factor = run.time_s / run.wall_s;
    r.runs.push_back(run);
  }
  return r;
}

TEST(CourseResultsTest, JsonHasTheDocumentedKeysAndRatios) {
  const nlohmann::json j = ToJson(ThreeRuns(100.0, 60.0, 40.0));
  for (const char* key : {"world", "mode", "seed", "runs", "ratio_run2_run1", "ratio_run3_run1"}) {
    EXPECT_TRUE(j.contains(key)) << "missing " << key << " in " << j.dump();
  }
  ASSERT_EQ(j["runs"].size(), 3u);
  for (const char* key : {"run", "reached_goal", "time_s", "path_length_m", "bumper_hits", "wall_s", "stalls",
                          "time_in_untraversable_s", "realtime_factor", "tipped", "max_roll_deg", "max_pitch_deg",
                          "tip_detected"}) {
    EXPECT_TRUE(j["runs"][0].contains(key)) << "missing runs[].'" << key << "'";
  }
  EXPECT_THAT(j["ratio_run2_run1"].get<double>(), DoubleNear(0.6, 1e-12));
  EXPECT_THAT(j["ratio_run3_run1"].get<double>(), DoubleNear(0.4, 1e-12));
}

TEST(CourseResultsTest, JsonRecordsTheComponentsInForce) {
  CourseResults r = ThreeRuns(100.0, 60.0, 40.0);
  r.mode = "learn-no-far";
  r.components = onboard::ParseOnboardMode("learn-no-far").components;
  r.models_path = "other.lagrmem";
  r.start_models = 12;
  r.models_digest = "00112233445566ff";
  const nlohmann::json j = ToJson(r);
  EXPECT_EQ(j["mode"], "learn-no-far");
  const nlohmann::json expected = {{"memory", true}, {"appearance", true}, {"far", false},
                                   {"probing", true}, {"experience", true}};
  EXPECT_EQ(j["components"], expected);
  EXPECT_EQ(j["models_file"], "other.lagrmem");
  EXPECT_EQ(j["start_models"], 12);
  EXPECT_EQ(j["models_digest"], "00112233445566ff");
  EXPECT_TRUE(ToJson(ThreeRuns(1, 1, 1))["models_file"].is_null());
  EXPECT_TRUE(ToJson(ThreeRuns(1, 1, 1))["models_digest"].is_null());
}

TEST(CourseResultsTest, RatioIsNullWithOneRun) {
  CourseResults r = ThreeRuns(100.0, 60.0, 40.0);
  r.runs.resize(1);
  EXPECT_TRUE(ToJson(r)["ratio_run2_run1"].is_null());
}

TEST(CourseResultsTest, CsvHasHeaderAndOneRowPerRun) {
  const std::string csv = ToCsv(ThreeRuns(100.0, 60.0, 40.0));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;
  EXPECT_THAT(csv, HasSubstr("\n2,1,60.000,32.000,"));
}

TEST(CourseResultsTest, CsvAndJsonCarryTheTipRecord) {
  CourseResults r = ThreeRuns(100.0, 60.0, 40.0);
  r.runs[1].tipped = true;
  r.runs[1].tip_detected = true;
  r.runs[1].max_roll_deg = 87.25;
  r.runs[1].max_pitch_deg = 12.5;
  const std::string csv = ToCsv(r);
  EXPECT_THAT(csv, HasSubstr(",tipped,max_roll_deg,max_pitch_deg,tip_detected,output_digest\n"));
  EXPECT_THAT(csv, HasSubstr(",1,87.2,12.5,1,")) << csv;
  const nlohmann::json j = ToJson(r);
  EXPECT_TRUE(j["runs"][1]["tipped"].get<bool>());
  EXPECT_FALSE(j["runs"][0]["tipped"].get<bool>());
  EXPECT_DOUBLE_EQ(j["runs"][1]["max_roll_deg"].get<double>(), 87.25);
}

TEST(CourseReportTest, Base64MatchesRfc4648Vectors) {
  auto b = [](const std::string& s) { return Base64(std::vector<uint8_t>(s.begin(), s.end())); };
  EXPECT_EQ(b(""), "");
  EXPECT_EQ(b("f"), "Zg==");
  EXPECT_EQ(b("fo"), "Zm8=");
  EXPECT_EQ(b("foo"), "Zm9v");
  EXPECT_EQ(b("foobar"), "Zm9vYmFy");
}

TEST(CourseReportTest, PageIsSelfContained) {
  CourseReportInputs in;
  in.results = ThreeRuns(100.0, 60.0, 40.0);
  in.baseline_times_s["geometry"] = {110.0, 105.0, 108.0};
  in.maps.push_back({"true map", "paths", {0x89, 'P', 'N', 'G'}});
  const std::string html = RenderCourseReportHtml(in);
  EXPECT_THAT(html, HasSubstr("<svg"));
  EXPECT_THAT(html, HasSubstr("src=\"data:image/png;base64,iVBORw==\""));
  EXPECT_THAT(html, HasSubstr("geometry run 3: 108.0 s"));
  EXPECT_THAT(html, ::testing::Not(HasSubstr("http://example")));
  EXPECT_THAT(html, ::testing::Not(HasSubstr("<script src")));
}

}  // namespace
}  // namespace lagr::tools
