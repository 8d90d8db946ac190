// WorldModel: the global traversability map of one course, fixed to the world
// (east-north cells, 0.2 m by default), kept across runs. This is the World
// Model (WM) map of the paper's 4D/RCS architecture (Shneier et al., §1 and
// §3.1 step 5): the learner sends it only changed cells' traversability, the WM
// stores it in its own map and the planner plans over it. It is separate from
// the learner's 40 m scrolling occupancy grid, which forgets what scrolls off.
//
// Fusion rule. Every observation of a cell carries an obstacle probability p
// (0 traversable .. 1 obstacle) and a weight w set by its source:
//   stereo geometry 1.0, learned near 0.5, learned far (beyond stereo) 0.15,
//   IR 1.0, driven over (p = 0) 4.0, bumper hit and stall (p = 1) 40 each.
// The cell keeps W = sum of weights and S = sum of w*p; its obstacle
// probability is S / W. W is capped at max_weight (50): when a new observation
// would exceed the cap, the old sums are scaled down first, so old evidence
// fades and a persistent new source can overturn it. A single bumper hit thus
// outweighs any number of far classifications (0.15 * n with the cap), and
// takes about ten drives over the same cell to undo. Besides, a cell hit by
// the bumper or a stall keeps at least hit_floor_probability (0.9, lethal)
// until the vehicle has driven over it so often that its fused probability
// falls under hit_clear_probability (0.3, about 12 drives): no amount of
// sensing from afar undoes a hit, only the vehicle's own experience. Confidence =
// min(1, (W + E_w) / full_confidence_weight), E_w below. A cell never observed
// is unknown (W = E_w = 0); the cost
// map gives it an optimistic cost so the first run heads for the goal.
//
// Estimate layer. For a cell with no model the learner does not send an
// observation but its current cumulative label ratio (§3.1 steps 4-5), re-sent
// whenever it changes. Summing those re-sends counts the same points again and
// again, and the first values, from far off where stereo is noisiest, weigh as
// much as the later ones from close up. So kStereoGeometry evidence marked
// cell_estimates keeps, per cell, only the latest value with weight E_w =
// stereo_weight x estimate_weight_scale; it replaces the previous one, and the
// cell reads (S + E_w E_p) / (W + E_w), W and S the accumulated observations.
// A model's traversability (kLearnedNear) stays an observation: the model
// changes as it learns from experience (driving over, bumper), and each send
// carries that new knowledge, which must be able to outweigh what stereo alone
// said of the cell (tall grass).
//
// Long-range layer. Classification beyond stereo range (§3.2, kLearnedFar) is
// kept apart, in its own W_far / S_far with the same rule. It speaks only for
// cells that nothing nearer has observed, and then at most
// learned_far_max_probability (0.6, under the cost map's lethal 0.65): it
// raises the cost of far ground so plans lean away from what looks like an
// obstacle, but it never blocks a route — only evidence from within stereo
// range, the bumper or a stall can, once the vehicle gets there.
//
// Felt and sensed obstacles. A hit (bumper, stall, stuck) flags its cell, and
// evidence marked felt (CellEvidence::felt: a learned model whose experience
// says obstacle) flags the cells it speaks for, until unfelt model evidence
// replaces it. Learn mode's cost map makes only felt obstacles lethal and lets
// the planner probe sensed-only ones at a cost (planner/planning/cost_map.h), which is
// how the vehicle finds out that tall grass is not an obstacle (§1, §3.1 step 4).
// Near evidence also marks whether the cell's own stereo points said obstacle
// (kMeasuredFlag), so that the cost map may be told to probe only what the
// learner's appearance alone suggests (cost_map.probe_measured).
//
// IR rays. A return clears the cells along the ray (p = 0, weight
// infrared_weight each) and marks the cell it ends in (p = 1). The ranger is
// low and horizontal: its clear says the air at its height is empty, which
// speaks for grass it sees through (the simulated rangers do not see passable
// grass, and those clears are part of what lets the map forget it) but not
// for ground below it: the foot of a face too steep to climb, the bed and
// banks of a ditch. So near evidence marks relief cells (kReliefFlag, from
// CellEvidence::relief: the cell's own stereo obstacle points are mostly the
// ground's shape, perception/obstacles/obstacle_detector.h), and with
// infrared_clears_relief false a clear ray leaves a relief cell's evidence as
// it is (it still marks the cell it ends in). That is not the default: kept in
// the map, the ditch drew plans along its lip, and `ford` tipped the vehicle
// more often (docs/planner.md). The flag follows the latest near send of the cell, like kMeasuredFlag;
// it is not a change by itself (it rides on sends the value makes).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "planner/world_model/grid_geometry.h"
#include "planner/planner_options.h"
#include "vehicle/interface/onboard_msgs.h"

namespace lagr::planner {

class WorldModel {
 public:
  // Flags recording what the vehicle itself found (for images and reports).
  static constexpr uint8_t kDrivenFlag = 1;
  static constexpr uint8_t kHitFlag = 2;
  // The latest model evidence of the cell was felt (CellEvidence::felt): the
  // vehicle's experience of that model says obstacle.
  static constexpr uint8_t kFeltFlag = 4;
  // The latest near evidence of the cell said obstacle from its own stereo
  // points (kStereoGeometry at obstacle odds, or CellEvidence::measured).
  static constexpr uint8_t kMeasuredFlag = 8;
  // The latest near evidence of the cell said obstacle mostly because of the
  // ground's shape (CellEvidence::relief): with infrared_clears_relief false,
  // clear IR rays leave the cell alone.
  static constexpr uint8_t kReliefFlag = 16;

  WorldModel(const WorldModelOptions& options, const GridGeometry& geometry);
  // The grid of a course: the start/goal box plus options.margin_m on every side.
  static WorldModel ForCourse(const WorldModelOptions& options, const Eigen::Vector2d& start_W_m,
                              const Eigen::Vector2d& goal_W_m);

  // Fuses one frame of evidence. `vehicle_W_m` (the vehicle's position when the
  // evidence was made) lets stereo labels beyond stereo_max_range_m be dropped.
  // Cells outside the grid are ignored. Returns the number of cells changed.
  int AddEvidence(const TraversabilityEvidence& evidence,
                  const std::optional<Eigen::Vector2d>& vehicle_W_m = std::nullopt);
  // One observation of one point with the weight of its source.
  bool AddObservation(const Eigen::Vector2d& p_W_m, float obstacle_probability, EvidenceSource source);
  // The sender's current kStereoGeometry estimate of one point's cell,
  // replacing its previous one (the estimate layer); other sources are
  // observations (AddObservation).
  bool SetEstimate(const Eigen::Vector2d& p_W_m, float obstacle_probability, EvidenceSource source);

  // Marks every cell under the footprint (length x width, centred on the
  // vehicle origin, yawed) as driven over. Returns the cells touched.
  int MarkDrivenOver(const Eigen::Vector2d& center_W_m, double yaw_rad, double length_m, double width_m);
  // A bumper hit or a stall at a point: strong obstacle evidence there.
  bool MarkHit(const Eigen::Vector2d& p_W_m, EvidenceSource source);
  // After a hit at p_W_m: flags as hit every cell whose centre lies within
  // radius_m of it and whose obstacle probability is at least
  // min_obstacle_probability (what the cost map calls an obstacle), leaving
  // its probability as it is. The obstacle stereo saw around the point the
  // vehicle felt is taken to be the one it felt. Returns the cells flagged.
  int MarkFeltAround(const Eigen::Vector2d& p_W_m, double radius_m, double min_obstacle_probability);
  // An IR return: the ray from the sensor is clear up to range (except, with
  // infrared_clears_relief false, over cells flagged kReliefFlag), and an obstacle at range
  // when it is under max_range. Returns the cells changed.
  int AddInfraredRay(const Eigen::Vector2d& sensor_W_m, double yaw_rad, double range_m, double max_range_m);

  // Fused obstacle probability; nullopt for a cell never observed.
  std::optional<float> ObstacleProbability(int ix, int iy) const;
  float Confidence(int ix, int iy) const;
  uint8_t Flags(int ix, int iy) const { return flags_[geometry_.Flat(ix, iy)]; }
  // The cell's obstacle evidence includes the vehicle's own experience: a hit
  // there, or felt model evidence. Cheap.
  bool ObstacleIsFelt(int ix, int iy) const { return (Flags(ix, iy) & (kHitFlag | kFeltFlag)) != 0; }
  // The cell's near evidence rests on an obstacle stereo measured there
  // (kMeasuredFlag), not on its appearance alone. Cheap.
  bool ObstacleIsMeasured(int ix, int iy) const { return (Flags(ix, iy) & kMeasuredFlag) != 0; }
  // The cell's near evidence is a relief obstacle (kReliefFlag). Cheap.
  bool ObstacleIsRelief(int ix, int iy) const { return (Flags(ix, iy) & kReliefFlag) != 0; }
  // W + E_w: all near evidence of the cell.
  float Weight(int ix, int iy) const {
    const int64_t f = geometry_.Flat(ix, iy);
    return weight_[f] + estimate_weight_[f];
  }

  const GridGeometry& geometry() const { return geometry_; }
  const WorldModelOptions& options() const { return options_; }
  // Incremented on every change; the replanner compares it to know when to rebuild.
  uint64_t revision() const { return revision_; }

  // Exact binary form (for the memory file): geometry and every cell's sums and flags.
  std::string Serialize() const;
  // Throws ConfigError naming `source_name` when the bytes are not a world model.
  static WorldModel Deserialize(const WorldModelOptions& options, std::string_view bytes,
                                const std::string& source_name);
  bool SameContents(const WorldModel& other) const;

 private:
  bool Observe(int64_t flat, float p, float w);
  bool ObserveFar(int64_t flat, float p, float w);
  float WeightOf(EvidenceSource source) const;

  const WorldModelOptions options_;
  GridGeometry geometry_;
  std::vector<float> weight_;       // W per cell
  std::vector<float> weighted_p_;   // S per cell
  std::vector<float> estimate_p_;      // E_p per cell (the latest estimate)
  std::vector<float> estimate_weight_; // E_w per cell (0: none)
  std::vector<float> far_weight_;      // W_far per cell (kLearnedFar only)
  std::vector<float> far_weighted_p_;  // S_far per cell
  std::vector<uint8_t> flags_;
  uint64_t revision_ = 0;
};

}  // namespace lagr::planner
