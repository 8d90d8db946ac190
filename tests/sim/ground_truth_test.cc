#include "sim/truth/ground_truth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sim/world/polygon.h"
#include "sim/world/world_loader.h"

namespace lagr::sim {
namespace {

// A 30 m x 20 m fixture: a fence along x = 0, a brush thicket, a tall-grass
// meadow, a tree, a gravel region of obstacle class, and ramps of 15 and 35
// degrees.
constexpr const char* kFixture = R"(
name: truth_fixture
materials:
  - {name: slab, texture: rock, color: [0.4, 0.4, 0.4], class: obstacle}
terrain:
  min: [-15, -10]
  max: [15, 10]
  resolution_m: 0.2
  base_material: dirt
  ramps:
    - {start: [-14, -9], heading_deg: 0, length_m: 4, width_m: 3, slope_deg: 15, plateau: false}
    - {start: [8, -9], heading_deg: 0, length_m: 4, width_m: 3, slope_deg: 35, plateau: false}
  regions:
    - {material: slab, polygon: [[10, 6], [12, 6], [12, 8], [10, 8]]}
vegetation:
  - {name: thicket, passable: false, polygon: [[3, 2], [7, 2], [7, 6], [3, 6]]}
  - {name: meadow, passable: true, polygon: [[3, -6], [7, -6], [7, -2], [3, -2]]}
obstacles:
  - {kind: fence, name: barrier, from: [0, -5], to: [0, 5]}
  - {kind: tree, name: elm, position: [-6, 5], trunk_diameter_m: 0.5}
course: {start: [-10, 0], goal: [12, 0]}
)";

class GroundTruthTest : public ::testing::Test {
 protected:
  GroundTruthTest()
      : world_(LoadWorldFromString(kFixture, "truth_fixture.yaml")),
        heightfield_(Heightfield::Build(world_)),
        map_(TrueMap::Build(world_, heightfield_)) {}
  World world_;
  Heightfield heightfield_;
  TrueMap map_;
};

TEST_F(GroundTruthTest, CoversTheTerrainAtTheDefaultCellSize) {
  EXPECT_EQ(map_.width(), 150);
  EXPECT_EQ(map_.height(), 100);
  EXPECT_DOUBLE_EQ(map_.cell_m(), 0.2);
  EXPECT_EQ(map_.TrueClassAt(-10, 0), TrueClass::kGround);
  EXPECT_EQ(map_.TrueClassAt(-16, 0), TrueClass::kNone) << "outside the map";
  EXPECT_FALSE(map_.MaterialIdAt(0, 11).has_value());
  EXPECT_EQ(map_.MaterialIdAt(-10, 0), world_.material("dirt").id);
}

TEST_F(GroundTruthTest, ThinFenceIsAnUnbrokenLineOfObstacleCells) {
  for (double y = -4.95; y <= 4.95; y += 0.05) {
    ASSERT_EQ(map_.TrueClassAt(0.0, y), TrueClass::kObstacle) << "gap in the fence at y = " << y;
  }
  EXPECT_EQ(map_.MaterialIdAt(0.0, 0.0), world_.material("fence").id);
  EXPECT_EQ(map_.TrueClassAt(0.3, 0.0), TrueClass::kGround) << "one cell beside the fence";
  EXPECT_EQ(map_.TrueClassAt(0.0, 5.5), TrueClass::kGround) << "beyond the fence's end";
  const auto c = map_.CellAt(0.0, 0.0);
  ASSERT_TRUE(c);
  EXPECT_EQ(map_.cell_cause(c->x(), c->y()), TrueCause::kSolid);
}

TEST_F(GroundTruthTest, BrushIsObstacleGrassIsGroundWithItsMaterial) {
  EXPECT_EQ(map_.TrueClassAt(5, 4), TrueClass::kObstacle);
  EXPECT_EQ(map_.MaterialIdAt(5, 4), world_.material("brush").id);
  EXPECT_EQ(map_.TrueClassAt(5, -4), TrueClass::kGround);
  EXPECT_EQ(map_.MaterialIdAt(5, -4), world_.material("tall_grass").id);
  // The thicket's area in cells matches its polygon (16 m^2 = 400 cells) to the boundary row.
  int thicket = 0;
  for (int j = 0; j < map_.height(); ++j)
    for (int i = 0; i < map_.width(); ++i) thicket += map_.cell_cause(i, j) == TrueCause::kVegetation;
  EXPECT_NEAR(thicket, 400, 40);
}

TEST_F(GroundTruthTest, TreeTrunkAndObstacleMaterialRegionAreObstacles) {
  EXPECT_EQ(map_.TrueClassAt(-6, 5), TrueClass::kObstacle);
  EXPECT_EQ(map_.MaterialIdAt(-6, 5), world_.material("bark").id);
  EXPECT_EQ(map_.TrueClassAt(-6, 5.6), TrueClass::kGround) << "canopy overhead is not an obstacle";
  EXPECT_EQ(map_.TrueClassAt(11, 7), TrueClass::kObstacle);
  const auto c = map_.CellAt(11, 7);
  EXPECT_EQ(map_.cell_cause(c->x(), c->y()), TrueCause::kMaterial);
}

TEST_F(GroundTruthTest, SlopesSteeperThan25DegreesAreObstacles) {
  EXPECT_EQ(map_.TrueClassAt(-12, -9), TrueClass::kGround) << "15 degree ramp";
  EXPECT_EQ(map_.TrueClassAt(10, -9), TrueClass::kObstacle) << "35 degree ramp";
  const auto c = map_.CellAt(10, -9);
  EXPECT_EQ(map_.cell_cause(c->x(), c->y()), TrueCause::kSlope);
  const TrueMap lenient = TrueMap::Build(world_, heightfield_, TrueMapOptions{.cell_m = 0.2, .max_slope_deg = 40});
  EXPECT_EQ(lenient.TrueClassAt(10, -9), TrueClass::kGround) << "with a 40 degree limit";
}

// The number of cells of each cause, indexed by its value.
std::array<int64_t, kTrueCauseCount> CauseCounts(const TrueMap& map) {
  std::array<int64_t, kTrueCauseCount> counts{};
  for (int j = 0; j < map.height(); ++j) {
    for (int i = 0; i < map.width(); ++i) ++counts[static_cast<int>(map.cell_cause(i, j))];
  }
  return counts;
}

// A ridge (2 m, 35 degree faces) and a ditch (1 m deep, 40 degree banks)
// across a flat field: the ridge's faces stand up from the field (cause
// slope), the ditch's banks lead down below it (cause drop), whichever way
// each steep cell faces.
TEST(TrueCauseTest, FacesStandUpAndDropsLeadDown) {
  const World world = LoadWorldFromString(R"(
terrain:
  min: [-20, -10]
  max: [20, 10]
  base_material: field_grass
  ramps:
    - {start: [-10, 0], heading_deg: 0, length_m: 2.856, width_m: 20, slope_deg: 35}
    - {start: [-6.144, 0], heading_deg: 0, length_m: 2.856, width_m: 20, slope_deg: -35}
    - {start: [6, 0], heading_deg: 0, length_m: 1.192, width_m: 20, slope_deg: -40}
    - {start: [8.192, 0], heading_deg: 0, length_m: 1.192, width_m: 20, slope_deg: 40}
course: {start: [-16, 0], goal: [16, 0]}
)", "faces_and_drops.yaml");
  const Heightfield hf = Heightfield::Build(world);
  const TrueMap map = TrueMap::Build(world, hf);
  const auto counts = CauseCounts(map);
  std::printf("[ figures  ] cells: %lld slope, %lld drop, %lld ground\n", static_cast<long long>(counts[4]),
              static_cast<long long>(counts[5]), static_cast<long long>(counts[0]));
  for (double x : {-9.0, -8.0, -6.0, -4.0}) {
    const auto c = map.CellAt(x, 3);
    EXPECT_EQ(map.cell_class(c->x(), c->y()), TrueClass::kObstacle) << "ridge face at x = " << x;
    EXPECT_EQ(map.cell_cause(c->x(), c->y()), TrueCause::kSlope) << "ridge face at x = " << x;
  }
  for (double x : {6.3, 6.9, 8.5, 9.1}) {
    const auto c = map.CellAt(x, 3);
    EXPECT_EQ(map.cell_class(c->x(), c->y()), TrueClass::kObstacle) << "ditch bank at x = " << x;
    EXPECT_EQ(map.cell_cause(c->x(), c->y()), TrueCause::kDrop) << "ditch bank at x = " << x;
  }
  EXPECT_EQ(map.TrueClassAt(7.7, 3), TrueClass::kGround) << "the ditch's bed";
  EXPECT_EQ(map.TrueClassAt(-7.0, 3), TrueClass::kGround) << "the ridge's crest";
  // Two faces of 2.856 m and two banks of 1.192 m, 20 m long, in 0.2 m cells.
  EXPECT_NEAR(counts[static_cast<int>(TrueCause::kSlope)], 2 * 2.856 / 0.2 * 100, 2 * 100);
  EXPECT_NEAR(counts[static_cast<int>(TrueCause::kDrop)], 2 * 1.192 / 0.2 * 100, 2 * 100);
}

TEST_F(GroundTruthTest, PngIsNorthUpObstaclesDark) {
  const std::vector<uint8_t> png = EncodeTrueMapPng(map_, world_);
  const cv::Mat img = cv::imdecode(png, cv::IMREAD_COLOR);
  ASSERT_EQ(img.cols, map_.width());
  ASSERT_EQ(img.rows, map_.height());
  auto pixel_at = [&](double x, double y) {
    const auto c = map_.CellAt(x, y);
    const cv::Vec3b p = img.at<cv::Vec3b>(map_.height() - 1 - c->y(), c->x());
    return (p[0] + p[1] + p[2]) / 3.0;
  };
  EXPECT_LT(pixel_at(5, 4), 60.0) << "brush dark";
  EXPECT_GT(pixel_at(-10, 0), 150.0) << "dirt light";
  EXPECT_LT(pixel_at(0, 0), 90.0) << "fence dark";
}

TEST_F(GroundTruthTest, ShortestPathGoesRoundTheFenceAndRespectsClearance) {
  // From west of the fence to east of it: round an end, longer than straight.
  const auto around = TrueShortestPathLength(map_, {-2, 0}, {2, 0}, 0.35);
  ASSERT_TRUE(around.has_value());
  EXPECT_GT(*around, 2.0 * std::hypot(2.0, 5.0)) << "must go round an end of the 10 m fence";
  EXPECT_LT(*around, 2.0 * std::hypot(2.0, 5.6) + 1.5);
  // Blocking the south end leaves only the north one.
  Polygon south_gap;
  south_gap.vertices_m = {{-1, -10}, {1, -10}, {1, -5}, {-1, -5}};
  const auto north_only = TrueShortestPathLength(map_, {-2, -3}, {2, -3}, 0.35, {south_gap});
  ASSERT_TRUE(north_only.has_value());
  EXPECT_GT(*north_only, 2.0 * std::hypot(2.0, 8.0));
  // A goal inside the thicket is unreachable.
  EXPECT_FALSE(TrueShortestPathLength(map_, {-10, 0}, {5, 4}, 0.35).has_value());
}

// ---- the course suite: does each world's geometry produce its intended behaviour?
// Path lengths are for a disc of radius 0.75 m: every opening the robot is meant
// to use must be at least 1.5 m wide.

constexpr double kPassClearance_m = 0.75;

struct Course {
  World world;
  Heightfield heightfield;
  TrueMap map;
  explicit Course(const std::string& name)
      : world(LoadWorld(ResolveWorldPath(name))), heightfield(Heightfield::Build(world)),
        map(TrueMap::Build(world, heightfield)) {}
  double straight_m() const { return (world.course.goal_m - world.course.start_m).norm(); }
  std::optional<double> Path(const std::vector<Polygon>& blocked = {}) const {
    return TrueShortestPathLength(map, world.course.start_m, world.course.goal_m, kPassClearance_m, blocked);
  }
  std::optional<double> PathFrom(const Eigen::Vector2d& from, const std::vector<Polygon>& blocked = {}) const {
    return TrueShortestPathLength(map, from, world.course.goal_m, kPassClearance_m, blocked);
  }
};

Polygon Rect(double x0, double y0, double x1, double y1) {
  Polygon p;
  p.vertices_m = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  return p;
}

TEST(CourseSuiteTest, BarrierRoadIsEasyAndTheBushSideIsLongAndWinding) {
  const Course c("barrier");
  const auto best = c.Path();
  ASSERT_TRUE(best.has_value());
  EXPECT_LT(*best, 1.4 * c.straight_m()) << "the road side leads easily to the goal";
  // Close the road side (everything south of the fence and bushes): the only way is the corridor.
  const auto bush_side = c.Path({Rect(-42, -26, 50, -4.5), Rect(-42, -26, -27, -3)});
  ASSERT_TRUE(bush_side.has_value()) << "the corridor through the bushes must be passable";
  EXPECT_GT(*bush_side, 2.0 * *best) << "bush side " << *bush_side << " m vs road " << *best << " m";
  EXPECT_LT(*bush_side, 3.0 * *best);
  // Close the corridor's entrance: the road side alone gives the best path.
  const auto road_only = c.Path({Rect(-12, -0.5, -4, 3.5)});
  ASSERT_TRUE(road_only.has_value());
  EXPECT_NEAR(*road_only, *best, 0.5);
  // The fence is continuous and joins the bushes: from the bush front (north of
  // the fence) the road side is reached only round the fence's west end.
  const auto from_bush_front = TrueShortestPathLength(c.map, {-14, -1}, {-14, -6}, 0.35);
  ASSERT_TRUE(from_bush_front.has_value());
  EXPECT_GT(*from_bush_front, 20.0) << "a gap between fence and bushes, or in the fence";
}

TEST(CourseSuiteTest, LaneChannelsBothPassAndTheNorthBranchDeadEnds) {
  const Course c("lane");
  const auto best = c.Path();
  ASSERT_TRUE(best.has_value());
  EXPECT_GT(*best, 95.0);
  EXPECT_LT(*best, 115.0);
  // Each channel of the split alone is passable at the same cost.
  const auto north_channel = c.Path({Rect(7, -4.5, 21, -1.5)});
  const auto south_channel = c.Path({Rect(7, 1.5, 21, 4.5)});
  ASSERT_TRUE(north_channel && south_channel);
  EXPECT_NEAR(*north_channel, *best, 1.5);
  EXPECT_NEAR(*south_channel, *best, 1.5);
  // From the end of the branch's east arm, 11 m west of the goal's easting,
  // the way to the goal is back along the arm and down the branch.
  const Eigen::Vector2d arm_end(54.5, 38);
  const auto from_branch_end = c.PathFrom(arm_end);
  ASSERT_TRUE(from_branch_end.has_value());
  // Back at least 17 m along the arm (to x = 37) and 34 m down the branch (to
  // y = 2), then the lane route from the crossing on (best less its first 37 m).
  EXPECT_GT(*from_branch_end, 17.0 + 34.0 + (*best - 37.0));
  EXPECT_GT(*from_branch_end, 4.0 * (c.world.course.goal_m - arm_end).norm());
  // The arm leads straight at the goal: its end is no farther from it than the crossing is.
  EXPECT_LT((c.world.course.goal_m - arm_end).norm(), (c.world.course.goal_m - Eigen::Vector2d(35, 0)).norm());
  // The straight line from the crossing to the goal is blocked by vegetation.
  EXPECT_EQ(c.map.TrueClassAt(45, 10), TrueClass::kObstacle);
  // Where the lane meets the field, the tall grass on the left is not traversable.
  EXPECT_EQ(c.map.TrueClassAt(61, 7), TrueClass::kObstacle);
}

TEST(CourseSuiteTest, CulDeSacPocketIsClosedAndTheWayRoundIsShort) {
  const Course c("cul-de-sac");
  const auto best = c.Path();
  ASSERT_TRUE(best.has_value());
  EXPECT_LT(*best, 1.25 * c.straight_m());
  // From deep in the pocket the way to the goal leads back out of the mouth.
  const auto from_inside = c.PathFrom({10, 0});
  ASSERT_TRUE(from_inside.has_value());
  EXPECT_GT(*from_inside, 2.0 * (c.world.course.goal_m - Eigen::Vector2d(10, 0)).norm() + 20.0);
  // The pocket's mouth is wide open (7 m) toward the start.
  EXPECT_TRUE(TrueShortestPathLength(c.map, c.world.course.start_m, {10, 0}, kPassClearance_m).has_value());
}

TEST(CourseSuiteTest, TallGrassShortcutIsPassableAndTheWayRoundIsLong) {
  const Course c("tall-grass");
  const auto best = c.Path();
  ASSERT_TRUE(best.has_value());
  EXPECT_LT(*best, 1.1 * c.straight_m()) << "the shortcut through the grass";
  // Treated as an obstacle (as stereo sees it), the grass forces the long way round.
  const auto round = c.Path({Rect(-3, -8, 3, 8)});
  ASSERT_TRUE(round.has_value());
  EXPECT_GT(*round, 2.0 * *best) << "way round " << *round << " m vs shortcut " << *best << " m";
}

TEST(CourseSuiteTest, QuickIsAbout25MetresWithOneBarrier) {
  const Course c("quick");
  EXPECT_NEAR(c.straight_m(), 25.0, 1e-9);
  const auto best = c.Path();
  ASSERT_TRUE(best.has_value());
  EXPECT_GT(*best, c.straight_m() + 1.0) << "the barrier is in the way";
  EXPECT_LT(*best, 1.25 * c.straight_m());
}

TEST(CourseSuiteTest, FieldCourseIsReachableRoundItsBarrier) {
  const Course c("field");
  const auto best = c.Path();
  ASSERT_TRUE(best.has_value());
  EXPECT_GT(*best, c.straight_m() + 0.5);
  EXPECT_LT(*best, 1.2 * c.straight_m());
}

// A suite course's face and drop cells, printed.
std::pair<int64_t, int64_t> FacesAndDrops(const Course& c, const char* name) {
  const auto counts = CauseCounts(c.map);
  const int64_t faces = counts[static_cast<int>(TrueCause::kSlope)], drops = counts[static_cast<int>(TrueCause::kDrop)];
  std::printf("[ figures  ] %s: %lld face cells, %lld drop cells\n", name, static_cast<long long>(faces),
              static_cast<long long>(drops));
  return {faces, drops};
}

TEST(CourseSuiteTest, RidgeFacesAreObstaclesAndTheWayRoundIsItsSouthEnd) {
  const Course c("ridge");
  const auto [faces, drops] = FacesAndDrops(c, "ridge");
  // Two faces of 3.57 m from y = -7 to 15 (22 m), and the ridge's end.
  EXPECT_GT(faces, 2 * 3.4 / 0.2 * 22 / 0.2);
  EXPECT_EQ(drops, 0);
  for (double x : {-3.5, -2.0, -1.0, 1.0, 2.0, 3.5}) {
    EXPECT_EQ(c.map.TrueClassAt(x, 0), TrueClass::kObstacle) << "face on the straight line at x = " << x;
  }
  EXPECT_NEAR(c.heightfield.HeightAt(0, 0), 2.5, 0.1) << "the crest";
  const auto best = c.Path();
  ASSERT_TRUE(best.has_value());
  EXPECT_GT(*best, c.straight_m() + 4.0) << "round the ridge's end";
  EXPECT_LT(*best, 1.45 * c.straight_m());
  // The way round is the 8 m of flat field south of the ridge's end (y < -7).
  EXPECT_FALSE(c.Path({Rect(-6, -15, 6, -7.5)}).has_value()) << "no other way";
  for (double y : {-8.0, -11.0, -14.0}) EXPECT_EQ(c.map.TrueClassAt(0, y), TrueClass::kGround) << "y = " << y;
}

TEST(CourseSuiteTest, FordDitchBanksAreDropsAndTheFordIsTheOnlyCrossing) {
  const Course c("ford");
  const auto [faces, drops] = FacesAndDrops(c, "ford");
  // Only the shallow ends of the ford's side walls, steps down of less than
  // drop_depth_m where the ramps begin, count as faces.
  EXPECT_LT(faces, 0.02 * drops);
  // Both banks (1.19 m each) over the 25 m of ditch outside the ford.
  EXPECT_GT(drops, 2 * 1.0 / 0.2 * 25 / 0.2);
  for (double x : {-1.6, 1.6}) {
    const auto cell = c.map.CellAt(x, 0);
    EXPECT_EQ(c.map.cell_class(cell->x(), cell->y()), TrueClass::kObstacle) << "bank at x = " << x;
    EXPECT_EQ(c.map.cell_cause(cell->x(), cell->y()), TrueCause::kDrop) << "bank at x = " << x;
  }
  EXPECT_NEAR(c.heightfield.HeightAt(0, 0), -1.0, 0.1) << "the bed";
  for (double x : {-4.0, -2.0, 0.0, 2.0, 4.0}) EXPECT_EQ(c.map.TrueClassAt(x, -6), TrueClass::kGround) << "ford, x = " << x;
  const auto best = c.Path();
  ASSERT_TRUE(best.has_value());
  EXPECT_GT(*best, c.straight_m() + 2.0) << "through the ford, 6 m south of the line";
  EXPECT_LT(*best, 1.3 * c.straight_m());
  EXPECT_FALSE(c.Path({Rect(-1, -8.5, 1, -3.5)}).has_value()) << "the ford is the only crossing";
}

TEST(CourseSuiteTest, HillsHaveGradesButNothingLethal) {
  const Course c("hills");
  int64_t steep = 0;
  double max_slope_deg = 0.0, max_on_line_deg = 0.0;
  for (int j = 0; j < c.map.height(); ++j) {
    for (int i = 0; i < c.map.width(); ++i) {
      const TrueCause cause = c.map.cell_cause(i, j);
      steep += cause == TrueCause::kSlope || cause == TrueCause::kDrop;
      const Eigen::Vector2d p = c.map.CellCentre(i, j);
      max_slope_deg = std::max(max_slope_deg, c.heightfield.SlopeRadAt(p.x(), p.y()) * 180.0 / std::numbers::pi);
    }
  }
  for (double x = -13; x <= 13; x += 0.1) {
    max_on_line_deg = std::max(max_on_line_deg, c.heightfield.SlopeRadAt(x, 0) * 180.0 / std::numbers::pi);
  }
  const double rise_m = c.heightfield.HeightAt(0, 0) - c.heightfield.HeightAt(-13, 0);
  std::printf("[ figures  ] hills: steepest %.1f deg, %.1f deg on the straight line, which rises %.2f m\n",
              max_slope_deg, max_on_line_deg, rise_m);
  EXPECT_EQ(steep, 0);
  EXPECT_LT(max_slope_deg, 23.0);
  EXPECT_GT(max_on_line_deg, 15.0) << "grades matter on the straight line";
  EXPECT_GT(rise_m, 1.5);
  const auto best = c.Path();
  ASSERT_TRUE(best.has_value());
  EXPECT_LT(*best, 1.05 * c.straight_m()) << "nothing blocks the straight line";
}

TEST(TrueMapOptionsTest, RejectsNonPositiveCell) {
  EXPECT_THROW(TrueMapOptions{.cell_m = 0.0}.Validate(), ConfigError);
  EXPECT_THROW(TrueMapOptions{.max_slope_deg = 90.0}.Validate(), ConfigError);
}

}  // namespace
}  // namespace lagr::sim
