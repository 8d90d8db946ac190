#include "sim/world/world_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/world/heightfield.h"
#include "sim/world/polygon.h"
#include "tests/sim/polygon_test_helpers.h"
#include "tools/common/config_error.h"
#include "tools/common/data_dir.h"

namespace lagr::sim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
constexpr double kDeg = std::numbers::pi / 180.0;

// The smallest valid world; each case appends what it studies.
constexpr const char* kMinimal = R"(
name: minimal
terrain: {min: [-10, -10], max: [10, 10], resolution_m: 0.5}
course: {start: [-5, 0], goal: [5, 0]}
)";

World Load(const std::string& extra) { return LoadWorldFromString(std::string(kMinimal) + extra, "minimal.yaml"); }

std::string ErrorOf(const std::string& yaml) {
  try {
    LoadWorldFromString(yaml, "t.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string WorldFile(const std::string& name) { return std::string(LAGR_SOURCE_DIR) + "/worlds/" + name + ".yaml"; }

TEST(WorldLoaderTest, MinimalWorldGetsBuiltinMaterialsAndCourseDefaults) {
  const World w = Load("");
  EXPECT_EQ(w.name, "minimal");
  ASSERT_EQ(w.materials.size(), BuiltinMaterials().size());
  for (size_t i = 0; i < w.materials.size(); ++i) EXPECT_EQ(w.materials[i].id, i) << w.materials[i].name;
  EXPECT_EQ(w.material("fence").true_class, TrueClass::kObstacle);
  EXPECT_EQ(w.material("tall_grass").true_class, TrueClass::kGround);
  EXPECT_EQ(w.terrain.base_material, "dirt");
  EXPECT_EQ(w.terrain.base_material_id, w.material("dirt").id);
  EXPECT_DOUBLE_EQ(w.terrain.resolution_m, 0.5);
  EXPECT_DOUBLE_EQ(w.course.goal_tolerance_m, 1.5);
  EXPECT_EQ(w.course.seed, 1u);
}

TEST(WorldLoaderTest, AnglesInDegreesBecomeRadians) {
  const World w = LoadWorldFromString(R"(
terrain: {min: [-10, -10], max: [10, 10]}
obstacles:
  - {kind: box, position: [0, 5], yaw_deg: 30, size: [2, 1, 1]}
course: {start: [-5, 0], start_yaw_deg: 90, goal: [5, 0], sun_azimuth_deg: 180, sun_elevation_deg: 45}
)", "angles.yaml");
  EXPECT_NEAR(w.course.start_yaw_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(w.course.lighting.sun_azimuth_rad, std::numbers::pi, 1e-12);
  EXPECT_NEAR(w.course.lighting.sun_elevation_rad, 45 * kDeg, 1e-12);
  ASSERT_EQ(w.solids.size(), 1u);
  EXPECT_NEAR(w.solids[0].yaw_rad, 30 * kDeg, 1e-12);
  EXPECT_EQ(w.solids[0].material, "wall") << "a box defaults to the wall material";
}

TEST(WorldLoaderTest, MaterialsOverrideBuiltinsByNameAndAppendNewOnes) {
  const World w = LoadWorldFromString(R"(
materials:
  - {name: dirt, color: [0.6, 0.4, 0.2], friction: 0.5}
  - {name: gravel, texture: road, color: [0.55, 0.55, 0.55], class: ground, rolling_resistance: 0.05}
terrain:
  min: [-10, -10]
  max: [10, 10]
  regions: [{material: gravel, polygon: [[-1, -10], [1, -10], [1, 10], [-1, 10]]}]
course: {start: [-5, 0], goal: [5, 0]}
)", "override.yaml");
  const Material& dirt = w.material("dirt");
  EXPECT_EQ(dirt.id, 0);
  EXPECT_EQ(dirt.texture, "dirt") << "unset fields keep the built-in value";
  EXPECT_NEAR(dirt.color_rgb.x(), 0.6, 1e-12);
  EXPECT_NEAR(dirt.friction, 0.5, 1e-12);
  const Material& gravel = w.material("gravel");
  EXPECT_EQ(gravel.id, BuiltinMaterials().size());
  EXPECT_NEAR(gravel.rolling_resistance, 0.05, 1e-12);
  ASSERT_EQ(w.terrain.regions.size(), 1u);
  EXPECT_EQ(w.terrain.regions[0].material_id, gravel.id);
}

TEST(WorldLoaderTest, FenceFromToBecomesAThinPanelLengthenedByItsThickness) {
  const World w = Load("obstacles:\n  - {kind: fence, name: f, from: [-2, 3], to: [2, 6], height_m: 1.2}\n");
  ASSERT_EQ(w.solids.size(), 1u);
  const SolidObstacle& f = w.solids[0];
  EXPECT_EQ(f.kind, SolidKind::kFence);
  EXPECT_EQ(f.material, "fence");
  EXPECT_NEAR(f.position_m.x(), 0.0, 1e-12);
  EXPECT_NEAR(f.position_m.y(), 4.5, 1e-12);
  EXPECT_NEAR(f.yaw_rad, std::atan2(3.0, 4.0), 1e-12);
  EXPECT_NEAR(f.size_m.x(), 5.05, 1e-12);
  EXPECT_NEAR(f.size_m.y(), 0.05, 1e-12);
  EXPECT_NEAR(f.size_m.z(), 1.2, 1e-12);
}

TEST(WorldLoaderTest, FencePathMakesOnePanelPerSegmentWithClosedCorners) {
  const World w = Load("obstacles:\n  - {kind: fence, name: pen, path: [[-4, 2], [4, 2], [4, 8]]}\n");
  ASSERT_EQ(w.solids.size(), 2u);
  EXPECT_EQ(w.solids[0].name, "pen/0");
  EXPECT_EQ(w.solids[1].name, "pen/1");
  // The corner point (4, 2) is covered by both panels' footprints.
  EXPECT_EQ(DistanceToPolygon(SolidFootprint(w.solids[0]), {4.0, 2.0}), 0.0);
  EXPECT_EQ(DistanceToPolygon(SolidFootprint(w.solids[1]), {4.0, 2.0}), 0.0);
  EXPECT_TRUE(PointInPolygon(SolidFootprint(w.solids[0]), {4.02, 2.02})) << "outer corner closed";
}

TEST(WorldLoaderTest, TreeAndRockAndBaleTakeKindDefaults) {
  const World w = Load(R"(obstacles:
  - {kind: tree, position: [0, 5]}
  - {kind: rock, position: [3, 5]}
  - {kind: bale, position: [-3, 5]}
)");
  ASSERT_EQ(w.solids.size(), 3u);
  EXPECT_EQ(w.solids[0].kind, SolidKind::kTree);
  EXPECT_EQ(w.solids[0].material, "bark");
  EXPECT_EQ(w.solids[0].canopy_material, "canopy");
  EXPECT_NEAR(w.solids[0].size_m.x(), 0.3, 1e-12);
  EXPECT_NEAR(w.solids[0].canopy_radius_m, 2.0, 1e-12);
  EXPECT_EQ(w.solids[1].material, "rock");
  EXPECT_EQ(w.solids[2].material, "bale");
  EXPECT_EQ(w.solids[0].name, "obstacles[0]");
}

TEST(WorldLoaderTest, VegetationDefaultsFollowPassability) {
  const World w = Load(R"(vegetation:
  - {name: grass, polygon: [[0, 2], [4, 2], [4, 4], [0, 4]]}
  - {name: bush, passable: false, polygon: [[0, 5], [4, 5], [4, 8], [0, 8]]}
)");
  ASSERT_EQ(w.vegetation.size(), 2u);
  EXPECT_TRUE(w.vegetation[0].passable);
  EXPECT_EQ(w.vegetation[0].material, "tall_grass");
  EXPECT_NEAR(w.vegetation[0].blade_height_m, 0.8, 1e-12);
  EXPECT_EQ(w.vegetation[0].color_rgb, w.material("tall_grass").color_rgb) << "colour defaults to the material's";
  EXPECT_FALSE(w.vegetation[1].passable);
  EXPECT_EQ(w.vegetation[1].material, "brush");
  EXPECT_NEAR(w.vegetation[1].blade_height_m, 1.2, 1e-12);
  EXPECT_NEAR(w.vegetation[1].density_per_m2, 600.0, 1e-12);
}

TEST(WorldLoaderTest, StartJustOutsideTheClearanceIsAccepted) {
  // Fence panel face at y = 0.025; start 0.45 m beyond it.
  EXPECT_EQ(ErrorOf("terrain: {min: [-10, -10], max: [10, 10]}\n"
                    "obstacles: [{kind: fence, from: [-8, 0], to: [8, 0]}]\n"
                    "course: {start: [-5, 0.476], goal: [5, 5]}\n"),
            "(no error)");
  EXPECT_THAT(ErrorOf("terrain: {min: [-10, -10], max: [10, 10]}\n"
                      "obstacles: [{kind: fence, from: [-8, 0], to: [8, 0]}]\n"
                      "course: {start: [-5, 0.47], goal: [5, 5]}\n"),
              HasSubstr("course.start: (-5, 0.47) is inside or too close to obstacle"));
}

TEST(WorldLoaderTest, PassableGrassAtTheStartIsAllowed) {
  EXPECT_NO_THROW(Load("vegetation: [{polygon: [[-7, -2], [-3, -2], [-3, 2], [-7, 2]]}]\n"));
}

TEST(WorldLoaderTest, HeightmapResolvesAgainstAssets) {
  const World w = Load("");
  (void)w;
  const World hm = LoadWorldFromString(R"(
terrain:
  min: [-10, -10]
  max: [10, 10]
  heightmap: {png: heightmaps/rolling_hills.png, height_scale_m: 1.5}
course: {start: [-5, 0], goal: [5, 0]}
)", "hm.yaml");
  EXPECT_TRUE(hm.terrain.has_heightmap);
  // The data folder's assets/ (in a build tree it links to the source's).
  EXPECT_EQ(hm.terrain.heightmap.png_path, DataPath("assets/heightmaps/rolling_hills.png"));
  EXPECT_TRUE(std::filesystem::equivalent(hm.terrain.heightmap.png_path,
                                          std::string(LAGR_SOURCE_DIR) + "/assets/heightmaps/rolling_hills.png"));
  const Heightfield hf = Heightfield::Build(hm);
  EXPECT_GT(hf.max_height_m() - hf.min_height_m(), 0.5) << "the PNG's relief reaches the grid";
  EXPECT_LE(hf.max_height_m() - hf.min_height_m(), 1.5 + 1e-5);
}

TEST(WorldLoaderTest, ResolveWorldPathMapsBareNamesToTheWorldsFolder) {
  EXPECT_EQ(ResolveWorldPath("barrier"), DataPath("worlds/barrier.yaml"));
  EXPECT_TRUE(std::filesystem::equivalent(ResolveWorldPath("barrier"), std::string(LAGR_SOURCE_DIR) + "/worlds/barrier.yaml"));
  EXPECT_EQ(ResolveWorldPath("some/dir/x.yaml"), "some/dir/x.yaml");
  const std::string flat = WorldFile("flat");
  EXPECT_EQ(ResolveWorldPath(flat), flat);
}

TEST(WorldLoaderTest, FlatWorldIsSmallFlatDirt) {
  const World w = LoadWorld(WorldFile("flat"));
  EXPECT_EQ(w.source_path, WorldFile("flat"));
  EXPECT_NEAR((w.course.goal_m - w.course.start_m).norm(), 20.0, 1e-9);
  EXPECT_TRUE(w.solids.empty());
  EXPECT_TRUE(w.vegetation.empty());
  const Heightfield hf = Heightfield::Build(w);
  EXPECT_EQ(hf.min_height_m(), 0.0f);
  EXPECT_EQ(hf.max_height_m(), 0.0f);
  EXPECT_EQ(hf.MaterialAt(0, 0), w.material("dirt").id);
}

TEST(WorldLoaderTest, FieldWorldHasBarrierBushesAndTallGrass) {
  const World w = LoadWorld(WorldFile("field"));
  const double distance = (w.course.goal_m - w.course.start_m).norm();
  EXPECT_NEAR(distance, 60.0, 5.0);
  int fences = 0;
  for (const SolidObstacle& s : w.solids) fences += s.kind == SolidKind::kFence;
  EXPECT_GE(fences, 1);
  bool bushes = false, grass = false;
  for (const VegetationPatch& v : w.vegetation) {
    bushes |= !v.passable && PolygonArea(v.polygon) > 20.0;
    grass |= v.passable && PolygonArea(v.polygon) > 20.0;
  }
  EXPECT_TRUE(bushes);
  EXPECT_TRUE(grass);
}

// ---- every world in worlds/ loads and builds a heightfield ------------------

std::vector<std::string> ShippedWorlds() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(std::string(LAGR_SOURCE_DIR) + "/worlds")) {
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class ShippedWorldTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedWorldTest, LoadsAndCoversTheCourseWithMargin) {
  const World w = LoadWorld(WorldFile(GetParam()));
  EXPECT_EQ(w.name, GetParam());
  EXPECT_FALSE(w.description.empty());
  const Heightfield hf = Heightfield::Build(w);
  EXPECT_LE(hf.nx() * hf.ny(), 601 * 601) << "keep terrains modest for physics and rendering";
  for (const Eigen::Vector2d& p : {w.course.start_m, w.course.goal_m}) {
    EXPECT_GE(p.x() - w.terrain.min_m.x(), 10.0) << p.transpose();
    EXPECT_GE(w.terrain.max_m.x() - p.x(), 10.0) << p.transpose();
    EXPECT_GE(p.y() - w.terrain.min_m.y(), 10.0) << p.transpose();
    EXPECT_GE(w.terrain.max_m.y() - p.y(), 10.0) << p.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, ShippedWorldTest, ::testing::ValuesIn(ShippedWorlds()),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// ---- limits (docs/worlds.md "Limits") -------------------------------------------

// A world with a 100 m terrain and `body` (YAML lines) in it.
std::string LimitWorld(const std::string& body) {
  return "terrain: {min: [-50, -50], max: [50, 50]}\n" + body + "course: {start: [-47, -47], goal: [47, -47]}\n";
}

// `count` copies of `item` (with {} for its index) as a block list under `key`.
std::string ListOf(const std::string& key, int count, const std::string& item) {
  std::string out = key + ":\n";
  for (int i = 0; i < count; ++i) out += "  - " + fmt::format(fmt::runtime(item), i) + "\n";
  return out;
}

TEST(WorldLoaderTest, APolygonOfTheLargestAllowedSizeLoadsAndOneMorePointDoesNot) {
  const int n = WorldLimits::kPolygonPoints;
  const std::string patch = "vegetation:\n  - name: big\n    polygon: ";
  const World w = LoadWorldFromString(LimitWorld(patch + testing::PointListYaml(testing::WavyCircle(n, 40.0)) + "\n"),
                                      "big.yaml");
  ASSERT_EQ(w.vegetation.size(), 1u);
  EXPECT_EQ(w.vegetation[0].polygon.vertices_m.size(), static_cast<size_t>(n));
  EXPECT_NEAR(PolygonArea(w.vegetation[0].polygon), 5042.6, 1.0) << "pi 40^2 (1 + 0.08^2 / 2)";
  EXPECT_EQ(ErrorOf(LimitWorld(patch + testing::PointListYaml(testing::WavyCircle(n + 1, 40.0)) + "\n")),
            "t.yaml:4:5: vegetation[0].polygon: 10001 points are too many: at most 10000 are allowed");
  // A large polygon that crosses itself is found too (its two swapped vertices).
  Polygon crossed = testing::WavyCircle(n, 40.0);
  std::swap(crossed.vertices_m[7000], crossed.vertices_m[7001]);
  EXPECT_THAT(ErrorOf(LimitWorld(patch + testing::PointListYaml(crossed) + "\n")),
              HasSubstr("vegetation[0].polygon: the polygon is self-intersecting: edge 6999 (point 6999 to 7000) "
                        "meets edge 7001 (point 7001 to 7002)"));
}

TEST(WorldLoaderTest, ListsPastTheirLimitsAreRejectedNamingTheList) {
  const std::string square = "[[{0}, 0], [{0}.5, 0], [{0}.5, 0.5]]";
  EXPECT_EQ(ErrorOf(LimitWorld(ListOf("vegetation", WorldLimits::kVegetationPatches + 1,
                                      "{{name: p{0}, polygon: [[-40, {0}.1], [-39, {0}.1], [-39, {0}.5]]}}"))),
            "t.yaml:2:1: vegetation: 257 entries are too many: at most 256 are allowed");
  EXPECT_EQ(ErrorOf("terrain:\n  min: [-300, -300]\n  max: [300, 300]\n  resolution_m: 1\n" +
                    ListOf("  regions", WorldLimits::kRegions + 1, "  {{material: road, polygon: " + square + "}}") +
                    "course: {start: [-47, -47], goal: [47, -47]}\n"),
            "t.yaml:5:3: terrain.regions: 257 entries are too many: at most 256 are allowed");
  EXPECT_EQ(ErrorOf("terrain:\n" + ListOf("  ramps", WorldLimits::kRamps + 1, "  {{start: [0, 0], slope_deg: 1}}") +
                    "course: {start: [-47, -47], goal: [47, -47]}\n"),
            "t.yaml:2:3: terrain.ramps: 65 entries are too many: at most 64 are allowed");
  EXPECT_EQ(ErrorOf(ListOf("materials", WorldLimits::kMaterials + 1,
                           "{{name: m{0}, texture: dirt, color: [0.5, 0.5, 0.5], class: ground}}") +
                    LimitWorld("")),
            "t.yaml:1:1: materials: 129 entries are too many: at most 128 are allowed");
  EXPECT_EQ(ErrorOf(LimitWorld(ListOf("obstacles", WorldLimits::kObstacles + 1, "{{kind: bale, position: [10, 10]}}"))),
            "t.yaml:2:1: obstacles: 10001 entries are too many: at most 10000 are allowed");
}

TEST(WorldLoaderTest, SolidsMadeByFencePathsCountAgainstTheObstacleLimit) {
  // 9,999 bales, then a fence of three points: two panels, one too many.
  const std::string bales = ListOf("obstacles", WorldLimits::kObstacles - 1, "{{kind: bale, position: [10, 10]}}");
  EXPECT_EQ(ErrorOf(LimitWorld(bales + "  - {kind: fence, path: [[0, 20], [5, 20], [5, 25]]}\n")),
            "t.yaml:10002:5: obstacles[9999]: 10001 solids in all so far (a fence or wall path makes one per panel): "
            "at most 10000 are allowed");
  EXPECT_NO_THROW(LoadWorldFromString(LimitWorld(bales + "  - {kind: fence, path: [[0, 20], [5, 20]]}\n"), "t.yaml"));
}

// ---- every malformed world in tests/data/bad_worlds gives its message ---------
// Each file's first line is "# expect: <message after the file name>" (exact)
// or "# expect-contains: <text>" (for messages that hold absolute paths).

std::vector<std::string> BadWorlds() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(std::string(LAGR_SOURCE_DIR) + "/tests/data/bad_worlds")) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class BadWorldTest : public ::testing::TestWithParam<std::string> {};

TEST_P(BadWorldTest, FailsWithItsExpectedMessage) {
  const std::string path = std::string(LAGR_SOURCE_DIR) + "/tests/data/bad_worlds/" + GetParam();
  std::ifstream in(path);
  std::string first_line;
  ASSERT_TRUE(std::getline(in, first_line)) << path;
  const std::string exact = "# expect: ";
  const std::string contains = "# expect-contains: ";
  std::string message = "(no error)";
  try {
    LoadWorld(path);
  } catch (const ConfigError& e) {
    message = e.what();
  }
  if (first_line.rfind(exact, 0) == 0) {
    EXPECT_EQ(message, path + first_line.substr(exact.size()));
  } else {
    ASSERT_EQ(first_line.rfind(contains, 0), 0u) << path << " must start with '# expect: ' or '# expect-contains: '";
    EXPECT_THAT(message, HasSubstr(first_line.substr(contains.size())));
    EXPECT_EQ(message.rfind(path + ":", 0), 0u) << "the message names the file first: " << message;
  }
}

INSTANTIATE_TEST_SUITE_P(BadWorlds, BadWorldTest, ::testing::ValuesIn(BadWorlds()), [](const auto& info) {
  std::string n = fs::path(info.param).stem().string();
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
});

}  // namespace
}  // namespace lagr::sim
