// An experiment's light options (course_options shadows, exposure, lighting):
// each decodes to its `lagr course` flag; a bad value is a ConfigError naming
// file:line:col and the key when the experiment is loaded; through `lagr
// sweep`, the exposure is checked against the camera's own mode names and each
// solar time against every world's latitude, before anything is written.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/program_run.h"
#include "tests/sweep/experiment_file_helpers.h"
#include "tools/sweep/experiment.h"

namespace lagr::tools {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// What the exposure modes are to the program (sim::ExposureModeNames(), which this suite does not link).
const std::vector<std::string> kExposureModes = {"fixed", "auto"};

std::string WithCourseOptions(const std::string& options) {
  return "worlds: [quick]\nmodes: [learn]\nseeds: [1]\ncourse_options: " + options + "\n";
}

// The course flags of an experiment with these course_options.
std::vector<std::string> FlagsOf(const std::string& options) {
  const std::string dir = lagr::test_support::FreshDir("experiment_light_options");
  const std::string path = WriteTestFile(dir, "x.yaml", WithCourseOptions(options));
  return LoadExperiment(path, {}, {}, kExposureModes).course_flags;
}

std::string ErrorOf(const std::string& options) {
  return ExperimentErrorOf(WithCourseOptions(options), {}, {}, kExposureModes);
}

TEST(ExperimentLightOptionsTest, ShadowsTrue) { EXPECT_THAT(FlagsOf("{shadows: true}"), ElementsAre("--shadows", "on")); }
TEST(ExperimentLightOptionsTest, ShadowsFalse) { EXPECT_THAT(FlagsOf("{shadows: false}"), ElementsAre("--shadows", "off")); }
TEST(ExperimentLightOptionsTest, ExposureAuto) { EXPECT_THAT(FlagsOf("{exposure: auto}"), ElementsAre("--exposure", "auto")); }
TEST(ExperimentLightOptionsTest, ExposureFixed) { EXPECT_THAT(FlagsOf("{exposure: fixed}"), ElementsAre("--exposure", "fixed")); }
TEST(ExperimentLightOptionsTest, LightingSolarTimes) {
  EXPECT_THAT(FlagsOf("{lighting: \"09:00,15:00\"}"), ElementsAre("--lighting", "09:00,15:00"));
}
TEST(ExperimentLightOptionsTest, LightingSunAngles) {
  EXPECT_THAT(FlagsOf("{lighting: \"250/30,90/60\"}"), ElementsAre("--lighting", "250/30,90/60"));
}
TEST(ExperimentLightOptionsTest, AllThreeInAFixedOrderAfterStereo) {
  EXPECT_THAT(FlagsOf("{lighting: \"09:00\", exposure: auto, stereo: ideal, shadows: true}"),
              ElementsAre("--stereo", "ideal", "--shadows", "on", "--exposure", "auto", "--lighting", "09:00"));
}

TEST(ExperimentLightOptionsTest, ShadowsNotABool) {
  EXPECT_EQ(ErrorOf("{shadows: on}"), "x.yaml:4:18: course_options.shadows: expected true or false, got 'on'");
}
TEST(ExperimentLightOptionsTest, ExposureNotAMode) {
  EXPECT_EQ(ErrorOf("{exposure: manual}"), "x.yaml:4:18: course_options.exposure: 'manual' is not one of: fixed, auto");
}
TEST(ExperimentLightOptionsTest, LightingNotATime) {
  EXPECT_EQ(ErrorOf("{lighting: \"09:00,noon\"}"),
            "x.yaml:4:18: course_options.lighting: 'noon': neither HH:MM nor AZIMUTH/ELEVATION (give HH:MM or "
            "AZIMUTH/ELEVATION in degrees per run, separated by commas)");
}
TEST(ExperimentLightOptionsTest, LightingHourPastTheDay) {
  EXPECT_THAT(ErrorOf("{lighting: \"25:00\"}"),
              HasSubstr("x.yaml:4:18: course_options.lighting: '25:00': not a time of day (00:00 to 23:59)"));
}
TEST(ExperimentLightOptionsTest, LightingSunBelowTheHorizonByAngle) {
  EXPECT_THAT(ErrorOf("{lighting: \"100/-5\"}"),
              HasSubstr("x.yaml:4:18: course_options.lighting: '100/-5': elevation outside (0, 90] deg"));
}
TEST(ExperimentLightOptionsTest, LightingWithATab) {
  // cells.tsv separates a cell's arguments by tabs (and sscanf would skip it before a number).
  EXPECT_EQ(ErrorOf("{lighting: \"09:00,\\t15:00\"}"), "x.yaml:4:18: course_options.lighting: a tab or a line break");
}
TEST(ExperimentLightOptionsTest, LightingEmpty) {
  EXPECT_THAT(ErrorOf("{lighting: \"\"}"), HasSubstr("x.yaml:4:18: course_options.lighting: no entries"));
}

// Through the program: the exit status, the message and nothing written.
struct SweepRun {
  lagr::test_support::ProgramRun run;
  std::string dir;
};
SweepRun SweepOf(const std::string& name, const std::string& experiment) {
  const std::string dir = lagr::test_support::FreshDir(name);
  std::ofstream(dir + "/x.yaml") << experiment;
  return {lagr::test_support::RunLagr("sweep " + dir + "/x.yaml --out " + dir + "/out --slurm", dir), dir};
}

TEST(ExperimentLightOptionsTest, TheProgramRefusesAnExposureTheCameraHasNot) {
  const SweepRun s = SweepOf("sweep_bad_exposure", WithCourseOptions("{exposure: manual}"));
  EXPECT_EQ(s.run.exit_status, 2) << s.run.err;
  EXPECT_THAT(s.run.err, HasSubstr(s.dir + "/x.yaml:4:18: course_options.exposure: 'manual' is not one of: fixed, auto"));
  EXPECT_FALSE(std::filesystem::exists(s.dir + "/out")) << "nothing is written for a bad experiment";
}

// 04:00 on 21 June: the sun is up at neither barrier's latitude (39.1 deg) nor lane's (29.4 deg).
TEST(ExperimentLightOptionsTest, TheProgramRefusesASunBelowTheHorizonAtAWorld) {
  const SweepRun s = SweepOf("sweep_night", "worlds: [barrier, lane]\nmodes: [learn]\nseeds: [1]\n"
                                            "course_options: {lighting: \"09:00,04:00\"}\n");
  EXPECT_EQ(s.run.exit_status, 2) << s.run.err;
  EXPECT_THAT(s.run.err, HasSubstr(s.dir + "/x.yaml:4:18: course_options.lighting: world barrier: '04:00': the sun "
                                           "stands"));
  EXPECT_THAT(s.run.err, HasSubstr("at latitude 39.1357 deg; lighting needs it at least 2 deg above the horizon"));
  EXPECT_FALSE(std::filesystem::exists(s.dir + "/out")) << "nothing is written for a bad experiment";
}

TEST(ExperimentLightOptionsTest, TheProgramWritesEachCellsFlags) {
  const SweepRun s = SweepOf("sweep_light_cells", "worlds: [barrier, lane]\nmodes: [learn]\nseeds: [1]\n"
                                                  "course_options: {shadows: true, exposure: auto, lighting: \"09:00,15:00\"}\n");
  ASSERT_EQ(s.run.exit_status, 0) << s.run.err;
  std::ifstream tsv(s.dir + "/out/cells.tsv");
  std::string header, barrier, lane;
  std::getline(tsv, header);
  std::getline(tsv, barrier);
  std::getline(tsv, lane);
  EXPECT_THAT(barrier, HasSubstr("course\tbarrier\t"));
  EXPECT_THAT(barrier, HasSubstr("\t--shadows\ton\t--exposure\tauto\t--lighting\t09:00,15:00"));
  EXPECT_THAT(lane, HasSubstr("course\tlane\t"));
  EXPECT_THAT(lane, HasSubstr("\t--shadows\ton\t--exposure\tauto\t--lighting\t09:00,15:00"));
}

}  // namespace
}  // namespace lagr::tools
