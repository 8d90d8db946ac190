// Messages between the onboard modules: what perception/ tells the world model
// in planner/. Plain data, like the robot interface (sensor_msgs.h), so both
// modules depend only on vehicle/interface and a log can replay either side.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace lagr {

// Where a piece of traversability evidence came from. The world model weighs
// each source differently (planner/world_model/world_model.h documents the rule).
enum class EvidenceSource : uint8_t {
  kStereoGeometry = 0,  // obstacle detection from stereo range (§3.1 opening)
  kLearnedNear = 1,     // the learner's model traversability, within stereo range (§3.1 step 5)
  kLearnedFar = 2,      // classification beyond stereo range (§3.2), lower weight
  kDrivenOver = 3,      // the vehicle's footprint passed here: strong evidence of traversable
  kBumper = 4,          // the bumper triggered here: strong evidence of obstacle
  kStall = 5,           // the vehicle stalled pushing here
  kInfrared = 6,        // an IR non-contact bumper return
};

// Traversability of one ground-plane location. Stored everywhere in lagr as an
// obstacle probability: 0 = surely traversable, 1 = surely obstacle.
struct CellEvidence {
  Eigen::Vector2d position_W_m = Eigen::Vector2d::Zero();
  float obstacle_probability = 0.5f;
  EvidenceSource source = EvidenceSource::kStereoGeometry;
  // The value rests on the vehicle's own experience of an obstacle: a bumper
  // press, a stall or a stuck push there, or a learned model whose experience
  // (§3.1 step 4) says obstacle. A sensed-only obstacle (stereo, or a model
  // never felt as one) is not felt; learn mode's planner may probe it
  // (planner/planning/cost_map.h).
  bool felt = false;
  // A learned model's value (kLearnedNear) for a cell whose own stereo points
  // are an OBSTACLE majority: the obstacle is one stereo measured there, not
  // only one the cell's appearance suggests. (kStereoGeometry evidence is
  // measured by its source.) Learn mode's planner may be told to probe only
  // what is not measured (cost_map.probe_measured).
  bool measured = false;
  // Near evidence (kStereoGeometry or kLearnedNear) of a cell whose own stereo
  // points are an OBSTACLE majority made mostly of relief points: the
  // ground's shape (a face too steep to climb, a drop below the vehicle's
  // ground), not something standing on it (perception/obstacles/obstacle_detector.h).
  // A horizontal IR ranger above the ground cannot see such an obstacle, so
  // the world model does not let its clear rays erase the cell.
  bool relief = false;
};

// One frame's worth of changed cells (§3.1 step 5: only changed cells are sent).
struct TraversabilityEvidence {
  double t_s = 0.0;
  std::vector<CellEvidence> cells;
  // false: each cell is a new, independent observation (one frame of stereo
  // votes, as the geometry baseline sends), to be accumulated. true: each
  // kStereoGeometry cell is the sender's current estimate of that cell (the
  // learner's cumulative label ratio, §3.1 steps 4-5), which replaces the one
  // it sent before; cells of other sources are observations either way
  // (planner/world_model/world_model.h).
  bool cell_estimates = false;
  // The sender's estimate that an obstacle it only senses is passable, learned
  // from the obstacles it has probed (perception/learner/traversability_learner.h);
  // < 0: the sender makes none (the geometry baseline).
  double sensed_obstacle_passable_probability = -1.0;
};

}  // namespace lagr
