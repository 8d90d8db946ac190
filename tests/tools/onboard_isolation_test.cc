// The onboard software (perception/, planner/, the pose filter) and the robot
// interface must never include the simulator, Bullet or OpenGL: that is what
// lets them run from a log and guarantees nothing is learned by peeking at
// ground truth (docs/ARCHITECTURE.md).
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> ForbiddenIncludes(const fs::path& dir, const std::string& name_prefix) {
  static const std::regex kForbidden(
      R"re(^\s*#\s*include\s*[<"](sim/|vehicle/(?!interface/|pose_filter)|btBullet|Bullet|bullet/|GL/|LinearMath/|BulletDynamics/|BulletCollision/))re");
  std::vector<std::string> hits;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    if (!entry.is_regular_file() || file.rfind(name_prefix, 0) != 0) continue;
    if (entry.path().extension() != ".h" && entry.path().extension() != ".cc") continue;
    std::ifstream in(entry.path());
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
      ++n;
      if (std::regex_search(line, kForbidden)) hits.push_back(entry.path().string() + ":" + std::to_string(n) + ": " + line);
    }
  }
  return hits;
}

void ExpectIsolated(const std::string& folder, const std::string& prefix = "") {
  const fs::path dir = fs::path(LAGR_SOURCE_DIR) / folder;
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  const auto hits = ForbiddenIncludes(dir, prefix);
  std::string all;
  for (const auto& h : hits) all += "\n  " + h;
  EXPECT_TRUE(hits.empty()) << folder << " includes simulator code:" << all;
}

TEST(OnboardIsolationTest, InterfaceIncludesNoSimulator) { ExpectIsolated("vehicle/interface"); }
TEST(OnboardIsolationTest, PerceptionIncludesNoSimulator) { ExpectIsolated("perception"); }
TEST(OnboardIsolationTest, PlannerIncludesNoSimulator) { ExpectIsolated("planner"); }
TEST(OnboardIsolationTest, PoseFilterIncludesNoSimulator) { ExpectIsolated("vehicle", "pose_filter"); }

}  // namespace
