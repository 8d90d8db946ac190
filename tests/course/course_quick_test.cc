// Automated course tests on worlds/quick.yaml: the full system —
// Bullet, OSMesa, real stereo, the learner, OMPL — three runs in learn mode,
// recorded; then determinism, replay and the report checked on that one run.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "planner/planner_options.h"
#include "sim/world/world_loader.h"
#include "tools/course/course_runner.h"
#include "tools/replay/replay.h"
#include "tools/common/atomic_file.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;

// trace.csv's fields hold no commas (the writer replaces them in `reason`).
std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// Results without the wall-clock fields, for comparing two runs.
nlohmann::json WithoutWallTime(nlohmann::json j) {
  for (auto& run : j["runs"]) {
    run.erase("wall_s");
    run.erase("realtime_factor");
  }
  return j;
}

class QuickCourseTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(::testing::TempDir() + "/quick_course");
    fs::remove_all(*dir_);
    CourseRunOptions o;
    o.world = "quick";
    o.runs = 3;
    o.out_dir = *dir_;
    o.record = true;
    o.trace = true;
    o.snapshot_period_s = 10.0;  // SameSeedTwice runs without: snapshots must not change results
    o.render_threads = 3;        // ... and with one render thread: nor must the thread count
    o.progress = false;
    o.memory_path = *dir_ + "/memory.lagrmem";
    output_ = new CourseRunOutput(RunCourse(o));
  }
  static void TearDownTestSuite() {
    delete output_;
    delete dir_;
  }
  static nlohmann::json ResultsJson() { return nlohmann::json::parse(ReadFileToString(*dir_ + "/results.json")); }

  static std::string* dir_;
  static CourseRunOutput* output_;
};
std::string* QuickCourseTest::dir_ = nullptr;
CourseRunOutput* QuickCourseTest::output_ = nullptr;

TEST_F(QuickCourseTest, AllThreeRunsReachTheGoal) {
  ASSERT_EQ(output_->results.runs.size(), 3u);
  for (const RunResult& r : output_->results.runs) {
    EXPECT_TRUE(r.reached_goal) << "run " << r.run << " did not reach the goal: time " << r.time_s << " s, path "
                                << r.path_length_m << " m, bumper hits " << r.bumper_hits;
    EXPECT_GT(r.path_length_m, 0.9 * output_->results.straight_line_m) << "run " << r.run;
    EXPECT_LT(r.time_s, 300.0) << "run " << r.run;
  }
}

// Honest arrival: every run ends with the vehicle truly inside the goal
// tolerance, whether the referee saw it arrive or the robot declared it (only
// within the tolerance less its pose-error margin, planner/driving/navigator.h).
TEST_F(QuickCourseTest, EveryRunEndsTrulyWithinTheGoalTolerance) {
  const double tolerance_m = sim::LoadWorld(sim::ResolveWorldPath("quick")).course.goal_tolerance_m;
  const nlohmann::json j = ResultsJson();
  ASSERT_EQ(j["runs"].size(), 3u);
  for (const auto& run : j["runs"]) {
    const double d = run["final_to_goal_m"].get<double>();
    std::printf("run %d: %.3f m from the goal (tolerance %.2f m), reached %d\n", run["run"].get<int>(), d, tolerance_m,
                run["reached_goal"].get<bool>() ? 1 : 0);
    EXPECT_LE(d, tolerance_m) << "run " << run["run"] << " stopped outside the goal circle";
    EXPECT_GT(d, 0.0);
    EXPECT_TRUE(run["reached_goal"].get<bool>());
    EXPECT_TRUE(run["failure"].is_null());
  }
}

TEST_F(QuickCourseTest, ResultsJsonIsCompleteAndValid) {
  const nlohmann::json j = ResultsJson();
  for (const char* key : {"world", "mode", "seed", "runs", "ratio_run2_run1", "ratio_run3_run1"}) {
    ASSERT_TRUE(j.contains(key)) << key << " missing from " << j.dump(1);
  }
  EXPECT_EQ(j["world"], "quick");
  EXPECT_EQ(j["mode"], "learn");
  ASSERT_EQ(j["runs"].size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const auto& run = j["runs"][k];
    EXPECT_EQ(run["run"], k + 1);
    for (const char* key : {"reached_goal", "time_s", "path_length_m", "bumper_hits", "wall_s", "stalls",
                            "time_in_untraversable_s", "realtime_factor"}) {
      EXPECT_TRUE(run.contains(key)) << "runs[" << k << "]." << key << " missing";
    }
    EXPECT_GT(run["time_s"].get<double>(), 0.0);
    EXPECT_GT(run["wall_s"].get<double>(), 0.0);
  }
  const double t1 = j["runs"][0]["time_s"], t2 = j["runs"][1]["time_s"], t3 = j["runs"][2]["time_s"];
  EXPECT_NEAR(j["ratio_run2_run1"].get<double>(), t2 / t1, 1e-9);
  EXPECT_NEAR(j["ratio_run3_run1"].get<double>(), t3 / t1, 1e-9);
  const std::string csv = ReadFileToString(*dir_ + "/results.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;
}

// trace.csv: a header and one row per 0.05 s control tick of every run, and
// its true positions agree with the run's path length.
TEST_F(QuickCourseTest, TraceHasOneRowPerControlTickOfEveryRun) {
  std::istringstream in(ReadFileToString(*dir_ + "/trace.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line.rfind("run,t_s,x_m,y_m,", 0), 0u) << line;
  EXPECT_TRUE(line.ends_with(",sensed_passable_p,remainder_cost,plan_cost,ir_m,speed_limit_mps")) << line;
  const std::vector<std::string> header = SplitCsvLine(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name << " missing from " << line;
    return static_cast<size_t>(it - header.begin());
  };
  const size_t roll = column("roll_deg"), pitch = column("pitch_deg");
  const size_t est_roll = column("est_roll_deg"), est_pitch = column("est_pitch_deg");
  const size_t passable = column("sensed_passable_p"), reason = column("reason");
  const size_t remainder_cost = column("remainder_cost"), plan_cost = column("plan_cost");
  const size_t status = column("status"), reflex = column("reflex");
  const size_t ir = column("ir_m"), speed_limit = column("speed_limit_mps");
  // While driving, the speed cap follows the nearer IR range as the reflexes
  // scale it (planner/planner.yaml: full speed beyond ir_slow_m, 0 within
  // ir_stop_m, linear between); the top speed is the cap with nothing seen.
  const planner::ReflexOptions reflexes;
  std::vector<std::pair<double, double>> ir_and_limit;  // ir_m (-1: none), speed_limit_mps
  int plans = 0, periodic_plans = 0;
  double worst_tilt_deg = 0.0, worst_attitude_error_deg = 0.0;
  std::map<int, int> rows;
  std::vector<double> passable_p;
  std::map<int, double> length_m;
  std::map<int, Eigen::Vector2d> last;
  while (std::getline(in, line)) {
    int run = 0;
    double t = 0, x = 0, y = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%lf,%lf,%lf", &run, &t, &x, &y), 4) << line;
    const std::vector<std::string> cells = SplitCsvLine(line);
    ASSERT_EQ(cells.size(), header.size()) << line;
    passable_p.push_back(std::stod(cells[passable]));
    if (cells[status] == "driving" && cells[reflex].empty())
      ir_and_limit.emplace_back(cells[ir].empty() ? -1.0 : std::stod(cells[ir]), std::stod(cells[speed_limit]));
    // A plan's costs appear on its row only; a periodic plan always had a
    // path to compare with, and a cost is the path's length at least.
    if (cells[reason].empty()) {
      ASSERT_TRUE(cells[remainder_cost].empty() && cells[plan_cost].empty()) << line;
    } else {
      ++plans;
      if (cells[reason] == "periodic") {
        ++periodic_plans;
        ASSERT_FALSE(cells[remainder_cost].empty()) << line;
      }
      if (!cells[plan_cost].empty()) {
        ASSERT_GT(std::stod(cells[plan_cost]), 0.0) << line;
      }
    }
    worst_tilt_deg = std::max({worst_tilt_deg, std::abs(std::stod(cells[roll])), std::abs(std::stod(cells[pitch]))});
    worst_attitude_error_deg =
        std::max({worst_attitude_error_deg, std::abs(std::stod(cells[est_roll]) - std::stod(cells[roll])),
                  std::abs(std::stod(cells[est_pitch]) - std::stod(cells[pitch]))});
    if (last.count(run)) length_m[run] += (Eigen::Vector2d(x, y) - last[run]).norm();
    last[run] = Eigen::Vector2d(x, y);
    ++rows[run];
  }
  ASSERT_FALSE(passable_p.empty());
  double top_mps = 0.0;
  int slowed = 0;
  for (const auto& [ir_m, limit_mps] : ir_and_limit) top_mps = std::max(top_mps, limit_mps);
  EXPECT_GT(top_mps, 0.5);
  EXPECT_LE(top_mps, 1.3 + 1e-9) << "vehicle/lagr.yaml's top speed";
  for (const auto& [ir_m, limit_mps] : ir_and_limit) {
    const double expected = ir_m < 0.0 || ir_m >= reflexes.ir_slow_m ? top_mps
                            : ir_m < reflexes.ir_stop_m
                                ? 0.0
                                : top_mps * (ir_m - reflexes.ir_stop_m) / (reflexes.ir_slow_m - reflexes.ir_stop_m);
    slowed += expected < top_mps;
    ASSERT_NEAR(limit_mps, expected, 3e-3) << "ir_m " << ir_m << " (-1: none)";
  }
  std::printf("%zu driving rows, %d slowed by the IR\n", ir_and_limit.size(), slowed);
  EXPECT_GT(periodic_plans, 0) << plans << " plans, none periodic";
  // quick is nearly flat (relief of about 0.1 m): a few degrees of tilt, and
  // the INS attitude within a few degrees of the truth (it levels toward the
  // accelerometers' gravity, which the vehicle's own acceleration tilts).
  std::printf("largest |roll| or |pitch| %.1f deg, INS attitude error %.1f deg\n", worst_tilt_deg,
              worst_attitude_error_deg);
  EXPECT_LT(worst_tilt_deg, 10.0);
  EXPECT_LT(worst_attitude_error_deg, 5.0);
  EXPECT_DOUBLE_EQ(passable_p.front(), 0.5) << "even odds before any probe";
  for (const double p : passable_p) ASSERT_TRUE(p > 0.0 && p < 1.0) << "sensed_passable_p " << p;
  for (const RunResult& r : output_->results.runs) {
    EXPECT_NEAR(rows[r.run], r.time_s / 0.05, 2.0) << "run " << r.run << " lasted " << r.time_s << " s";
    EXPECT_NEAR(length_m[r.run], r.path_length_m, 0.05 * r.path_length_m) << "run " << r.run;
  }
}

// --snapshots 10: a cost map and an operator view every 10 s of every run.
TEST_F(QuickCourseTest, SnapshotsAreWrittenEveryPeriodOfEveryRun) {
  std::map<int, int> maps, views;
  for (const auto& entry : fs::directory_iterator(*dir_ + "/snapshots")) {
    const std::string name = entry.path().filename().string();
    int run = 0;
    double t = 0;
    char kind[8] = {};
    ASSERT_EQ(std::sscanf(name.c_str(), "run%d_t%lf_%4[a-z].png", &run, &t, kind), 3) << name;
    EXPECT_NEAR(std::fmod(t + 1.0, 10.0), 1.0, 0.3) << name << " is not at a multiple of 10 s";
    const std::string bytes = ReadFileToString(entry.path().string());
    EXPECT_EQ(bytes.substr(0, 4), "\x89PNG") << name << " is not a PNG";
    ++(std::string(kind) == "map" ? maps : views)[run];
  }
  for (const RunResult& r : output_->results.runs) {
    const int expected = static_cast<int>(std::floor(r.time_s / 10.0));
    EXPECT_NEAR(maps[r.run], expected, 1) << "run " << r.run << " lasted " << r.time_s << " s";
    EXPECT_EQ(views[r.run], maps[r.run]) << "run " << r.run;
  }
}

TEST_F(QuickCourseTest, SameSeedTwiceGivesIdenticalResults) {
  CourseRunOptions o;
  o.world = "quick";
  o.runs = 3;
  o.out_dir = ::testing::TempDir() + "/quick_course_again";
  o.render_threads = 1;
  o.progress = false;
  o.write_report = false;
  fs::remove_all(o.out_dir);
  RunCourse(o);
  const nlohmann::json a = WithoutWallTime(ResultsJson());
  const nlohmann::json b =
      WithoutWallTime(nlohmann::json::parse(ReadFileToString(o.out_dir + "/results.json")));
  EXPECT_EQ(a, b) << "first:\n" << a.dump(1) << "\nsecond:\n" << b.dump(1);
}

TEST_F(QuickCourseTest, ReplayReproducesTheLiveLearnerOutputExactly) {
  ReplayOptions o;
  o.log_path = *dir_ + "/robot_log.db";
  o.out_dir = *dir_ + "/replay";
  const ReplayReport r = ReplayLog(o);
  EXPECT_EQ(r.runs, 3);
  EXPECT_GT(r.frames, 100);
  EXPECT_GT(r.commands_compared, 500);
  EXPECT_EQ(r.command_mismatches, 0);
  EXPECT_EQ(r.pose_mismatches, 0);
  EXPECT_EQ(r.digest, r.live_digest);
  EXPECT_EQ(r.live_digest, output_->results.output_digest);
  // The learner's models and the world model, byte for byte.
  EXPECT_TRUE(ReadFileToString(*dir_ + "/replay/memory.lagrmem") == ReadFileToString(*dir_ + "/memory.lagrmem"))
      << "the replayed memory differs from the live run's";
}

TEST_F(QuickCourseTest, ReportLoadsInHeadlessChromiumWithImagesAndNoErrors) {
  const char* chromium = "/usr/bin/chromium";
  if (!fs::exists(chromium)) GTEST_FAIL() << chromium << " is missing: tools/setup.sh installs it";
  // A copy of the report with a probe appended: it records every error event
  // (resource failures included, in the capture phase) and, after load, the
  // images that failed to decode; --dump-dom then prints the verdict.
  std::string html = ReadFileToString(*dir_ + "/report.html");
  const std::string probe = R"(<script>
var errs=[];window.addEventListener('error',function(e){errs.push(String(e.message||e.target.src||'error'))},true);
var oe=console.error;console.error=function(){errs.push('console.error:'+Array.from(arguments).join(' '));oe.apply(console,arguments)};
window.addEventListener('load',function(){var imgs=document.images,bad=0;
for(var i=0;i<imgs.length;i++){if(!(imgs[i].complete&&imgs[i].naturalWidth>0))bad++;}
var p=document.createElement('pre');p.id='probe';
p.textContent='PROBE images='+imgs.length+' broken='+bad+' svgs='+document.querySelectorAll('svg').length+' errors='+errs.length+' '+errs.join('|');
document.body.appendChild(p);});
</script>)";
  html.insert(html.rfind("</body>"), probe);
  const std::string probed = *dir_ + "/report_probe.html";
  WriteFileAtomically(probed, std::string_view(html));
  const std::string dom = *dir_ + "/report_dom.txt";
  const std::string cmd = std::string(chromium) +
                          " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                          " --disable-background-networking --disable-component-update --disable-sync"
                          " --user-data-dir=" + *dir_ + "/chromium-profile --virtual-time-budget=5000"
                          " --dump-dom file://" + probed + " > " + dom + " 2> " + *dir_ + "/chromium.log";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string out = ReadFileToString(dom);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(PROBE images=(\d+) broken=(\d+) svgs=(\d+) errors=(\d+).*)")))
      << "the probe did not run; DOM starts: " << out.substr(0, 300);
  EXPECT_GE(std::stoi(m[1]), 3) << "expected the two maps and operator views: " << m[0];
  EXPECT_EQ(std::stoi(m[2]), 0) << m[0];
  EXPECT_GE(std::stoi(m[3]), 1) << "no run-time chart: " << m[0];
  EXPECT_EQ(std::stoi(m[4]), 0) << m[0];
}

}  // namespace
}  // namespace lagr::tools
