// Steep faces and drops seen by real stereo: worlds built here (a 35° ridge
// face, a ledge, a ditch, and flat grass for contrast) rendered by the real
// renderer, ranged by SGBM, labelled by the obstacle detector
// (perception/obstacles/obstacle_detector.h) and voted into cells as geometry
// mode does (perception/obstacles/stereo_obstacle_mapper.h). The cells are
// compared with the true map (sim/truth/ground_truth.h: steeper than 25° is
// OBSTACLE), with the vehicle standing well short of the hazard.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "perception/obstacles/obstacle_detector.h"
#include "perception/obstacles/stereo_obstacle_mapper.h"
#include "perception/stereo/stereo_range.h"
#include "sim/render/render_stereo.h"
#include "sim/render/renderer.h"
#include "sim/truth/ground_truth.h"
#include "sim/world/heightfield.h"
#include "sim/world/world_loader.h"
#include "vehicle/model/camera_rig_config.h"

namespace lagr {
namespace {

// A field of field grass (gentle noise) with `extra` terrain/vegetation YAML;
// the vehicle stands at the origin facing east.
sim::World FieldWorld(const std::string& name, const std::string& ramps, const std::string& vegetation = "",
                      double noise_m = 0.05) {
  return sim::LoadWorldFromString(fmt::format(R"(
name: {0}
terrain:
  min: [-20, -20]
  max: [20, 20]
  resolution_m: 0.2
  base_material: field_grass
  noise: {{amplitude_m: {1}, wavelength_m: 12, octaves: 2, persistence: 0.5}}
  ramps: [{2}]
{3}
course: {{start: [0, 0], goal: [15, 0], seed: 3}}
)", name, noise_m, ramps, vegetation), name + ".yaml");
}

// Per-cell figures over both pairs of the default rig: a cell is judged with
// at least kMinVotes labelled pixels; OBSTACLE when most of them are.
struct CellTally {
  int judged = 0, obstacle = 0;
  double fraction() const { return judged > 0 ? static_cast<double>(obstacle) / judged : 0.0; }
};
struct Seen {
  CellTally true_obstacle;   // cells the true map calls OBSTACLE
  CellTally true_ground;     // ... GROUND
  CellTally band;            // cells whose centre x lies in [band_lo, band_hi)
  int steep_pixels = 0, drop_lips = 0, ground_pixels = 0;
  double nearest_obstacle_x_m = 1e9;  // the nearest cell judged OBSTACLE
};

Seen Look(const sim::World& world, perception::PerceptionOptions options, double band_lo_m = 0,
          double band_hi_m = 0, double x_m = 0.0, double yaw_rad = 0.0) {
  const sim::Heightfield hf = sim::Heightfield::Build(world);
  const sim::TrueMap truth = sim::TrueMap::Build(world, hf);
  sim::Renderer renderer(world, hf);
  const vehicle::CameraRigConfig rig;
  const Eigen::Isometry3d X_WV = sim::StandingPose(hf, x_m, 0, yaw_rad);
  perception::StereoRange stereo(perception::StereoOptions{});
  const RobotDescription robot;
  perception::ObstacleDetector detector(options, robot);
  perception::StereoObstacleMapper mapper(options, robot);
  std::vector<perception::RangeImage> ranges;
  Seen seen;
  for (int pair = 0; pair < static_cast<int>(rig.pairs.size()); ++pair) {
    const StereoPairModel model = rig.PairModel(pair);
    const sim::StereoRenderResult r =
        sim::RenderStereoFrame(renderer, X_WV, model, pair, 0.0, {rig.noise_sigma, rig.exposure_gain}, 42 + pair, false);
    ranges.push_back(stereo.ComputeRange(r.frame, X_WV));
    perception::ObstacleLabels labels;
    detector.Detect(ranges.back(), &labels);
    seen.steep_pixels += detector.last_steep_pixels();
    seen.drop_lips += detector.last_drop_lips();
    seen.ground_pixels += labels.Count(perception::PointLabel::kGround);
  }
  std::vector<const perception::RangeImage*> views;
  for (const auto& r : ranges) views.push_back(&r);
  const TraversabilityEvidence evidence = mapper.ProcessFrame(0.0, views);
  for (const CellEvidence& c : evidence.cells) {
    const bool obstacle = c.obstacle_probability >= 0.5f;
    const sim::TrueClass t = truth.TrueClassAt(c.position_W_m.x(), c.position_W_m.y());
    CellTally& tally = t == sim::TrueClass::kObstacle ? seen.true_obstacle : seen.true_ground;
    ++tally.judged, tally.obstacle += obstacle;
    if (c.position_W_m.x() >= band_lo_m && c.position_W_m.x() < band_hi_m) ++seen.band.judged, seen.band.obstacle += obstacle;
    if (obstacle) seen.nearest_obstacle_x_m = std::min(seen.nearest_obstacle_x_m, c.position_W_m.x());
  }
  std::printf("[ seen     ] %s%s: true-obstacle cells %d/%d OBSTACLE, true-ground cells %d/%d OBSTACLE, band [%.1f, %.1f) "
              "%d/%d OBSTACLE, nearest OBSTACLE cell x %.1f m; steep pixels %d of %d GROUND, drop lips %d\n",
              world.name.c_str(), options.max_climb_slope_deg >= 90 ? " (markers off)" : "", seen.true_obstacle.obstacle,
              seen.true_obstacle.judged, seen.true_ground.obstacle, seen.true_ground.judged, band_lo_m, band_hi_m,
              seen.band.obstacle, seen.band.judged, seen.nearest_obstacle_x_m, seen.steep_pixels,
              seen.ground_pixels + seen.steep_pixels, seen.drop_lips);
  return seen;
}

perception::PerceptionOptions MarkersOff() {
  perception::PerceptionOptions o;
  o.max_climb_slope_deg = 90.0;
  o.detect_drops = false;
  return o;
}

// The defaults with the drop marker on (it is off by default: docs/learner.md).
perception::PerceptionOptions WithDrops() {
  perception::PerceptionOptions o;
  o.detect_drops = true;
  return o;
}

// A ridge 2.5 m high across the way, its near face 35° from x = 3.5 m (its
// top at x = 7.07 m, beyond stereo's 6.5 m): the face must be OBSTACLE from
// 3.5 m away, the field before it GROUND. Seen head-on from a standing
// vehicle the column scan alone already finds most of it; the steep marker
// must not lose any.
TEST(TerrainHazardsOnRenderedTest, A35DegreeFaceIsObstacleBeforeTheVehicleReachesIt) {
  const sim::World world = FieldWorld("ridge_face", "{start: [3.5, 0], heading_deg: 0, length_m: 3.57, width_m: 30, slope_deg: 35}");
  const Seen off = Look(world, MarkersOff(), 3.6, 6.0);
  const Seen on = Look(world, perception::PerceptionOptions{}, 3.6, 6.0);
  ASSERT_GT(on.true_obstacle.judged, 40) << "too few face cells in stereo range";
  EXPECT_GE(on.true_obstacle.fraction(), 0.9) << on.true_obstacle.obstacle << " of " << on.true_obstacle.judged;
  EXPECT_GE(on.band.fraction(), 0.9);
  EXPECT_GE(on.true_obstacle.obstacle, off.true_obstacle.obstacle);
  // The field's cells OBSTACLE are the column scan's (at the face's foot), not the marker's.
  EXPECT_LE(on.true_ground.fraction(), 0.08) << on.true_ground.obstacle << " of " << on.true_ground.judged;
  EXPECT_LE(on.true_ground.obstacle, off.true_ground.obstacle + 2);
  EXPECT_GT(on.nearest_obstacle_x_m, 2.9) << "OBSTACLE well in front of the face";
}

// The same face seen from its foot, driving along it (heading north, the face
// 1.5 m to the right): the right-looking pair sees it obliquely.
TEST(TerrainHazardsOnRenderedTest, A35DegreeFaceSeenAlongItsFootIsObstacle) {
  const sim::World world = FieldWorld("ridge_face", "{start: [3.5, 0], heading_deg: 0, length_m: 3.57, width_m: 30, slope_deg: 35}");
  const Seen off = Look(world, MarkersOff(), 3.6, 6.0, 2.0, M_PI / 2);
  const Seen on = Look(world, perception::PerceptionOptions{}, 3.6, 6.0, 2.0, M_PI / 2);
  ASSERT_GT(on.true_obstacle.judged, 40);
  EXPECT_GE(on.true_obstacle.fraction(), 0.8) << on.true_obstacle.obstacle << " of " << on.true_obstacle.judged;
  // The column scan alone: about half (its columns cross the face obliquely,
  // where the face climbs less steeply along them).
  EXPECT_GT(on.true_obstacle.fraction(), off.true_obstacle.fraction() + 0.3);
  EXPECT_LE(on.true_ground.fraction(), 0.08) << on.true_ground.obstacle << " of " << on.true_ground.judged;
}

// A climbable 15° ramp is not steep: the marker adds nothing. (The column
// scan itself calls about 14 % of the ramp's cells OBSTACLE: SGBM's noise
// makes some pixel pairs look steeper than max_ground_slope.)
TEST(TerrainHazardsOnRenderedTest, AClimbable15DegreeRampStaysGround) {
  const sim::World world = FieldWorld("ramp15", "{start: [3.0, 0], heading_deg: 0, length_m: 8, width_m: 30, slope_deg: 15}");
  const Seen off = Look(world, MarkersOff(), 3.2, 6.0);
  const Seen on = Look(world, perception::PerceptionOptions{}, 3.2, 6.0);
  ASSERT_GT(on.band.judged, 40);
  EXPECT_EQ(on.steep_pixels, 0);
  EXPECT_EQ(on.band.obstacle, off.band.obstacle);
  EXPECT_LE(on.band.fraction(), 0.2) << on.band.obstacle << " of " << on.band.judged << " ramp cells OBSTACLE";
}

// Flat grass with 0.15 m relief and a band of tall grass (passable, 0.9 m):
// the steep marker leaves them as the column scan labels them (almost no pixel).
TEST(TerrainHazardsOnRenderedTest, FlatFieldAndTallGrassAreLeftAlone) {
  const sim::World world = FieldWorld(
      "flat_tall_grass", "", R"(vegetation:
  - {name: g, passable: true, material: tall_grass, polygon: [[4, -6], [7, -6], [7, 6], [4, 6]], blade_height_m: 0.9, density_per_m2: 300})",
      0.15);
  for (double x : {0.0, 2.5}) {
    const Seen on = Look(world, perception::PerceptionOptions{}, 0, 0, x);
    EXPECT_LE(on.steep_pixels, 0.002 * on.ground_pixels) << "at x " << x;
  }
}

// A ledge: the ground falls 1.04 m at 60° from x = 4.0 m; from the origin the
// face is hidden behind its lip. With the drop marker on (it is off by
// default), the lip cell (x 3.8-4.0 m) and the face's cells (the true map's
// OBSTACLE) go from none OBSTACLE to about half; SGBM smears the lip, so
// many lips are found a little beyond it, on the hidden face.
TEST(TerrainHazardsOnRenderedTest, TheLipOfALedgeIsObstacleWithTheDropMarker) {
  const sim::World world = FieldWorld("ledge", "{start: [4.0, 0], heading_deg: 0, length_m: 0.6, width_m: 30, slope_deg: -60}");
  const Seen off = Look(world, MarkersOff(), 3.8, 4.0);
  const Seen on = Look(world, WithDrops(), 3.8, 4.0);
  ASSERT_GT(on.band.judged, 10);
  EXPECT_GT(on.drop_lips, 200);
  EXPECT_GE(on.band.fraction(), 0.4) << on.band.obstacle << " of " << on.band.judged << " lip cells";
  EXPECT_GE(on.band.fraction(), off.band.fraction() + 0.4);
  EXPECT_GE(on.true_obstacle.fraction(), off.true_obstacle.fraction() + 0.4);
  EXPECT_LE(on.true_ground.fraction(), 0.15);
  EXPECT_GT(on.nearest_obstacle_x_m, 3.2);
}

}  // namespace
}  // namespace lagr
