// PerceptionOptions: the `perception:` section of vehicle/lagr.yaml, every
// parameter of obstacle detection (§3.1 opening), model building (§3.1 steps
// 1-6) and scene classification (§3.2). The robot's geometry (footprint, front
// wheel contact, bumper face) is not here: it is the robot's description,
// given to the learner beside these options. Every key, its unit, default and range
// is documented in docs/learner.md. Traversability is stored as an obstacle
// probability everywhere (0 = traversable, 1 = obstacle).
#pragma once

#include <string>

#include "tools/common/settings.h"

namespace lagr::perception {

// The texture histogram of the appearance: the paper's 3x3 LBP (§3.1 step 2),
// or uniform rotation-invariant LBP at two radii (perception/learner/lbp_riu2.h),
// the multi-scale measure the paper's §6 suggests. Contrast is the 3x3 one in both.
enum class TextureFeature { kLbp, kLbpRiu2Multiscale };
const char* TextureName(TextureFeature texture);  // its `texture:` value

// w_i of Dist(c, m) = sum_i w_i f_i (§3.1 step 3). The paper used all 1; the
// ablations of Table 7 set some to 0. Of `lbp` and `lbp_riu2` only the one of
// the chosen texture counts (MatchWeights).
struct FeatureWeights {
  double rg = 1.0;         // R/G histogram
  double gb = 1.0;         // G/B histogram
  double intensity = 1.0;  // intensity histogram
  double lbp = 1.0;        // LBP texture histogram
  double contrast = 1.0;   // |contrast_m - contrast_c|
  double lbp_riu2 = 1.0;   // riu2 texture histograms (the mean of the two radii's f)

  static const Settings<FeatureWeights>& Declaration();
};

struct PerceptionOptions {
  // --- Obstacle detection from range (§3.1 opening).
  double max_step_m = 0.15;               // d: the largest step the vehicle can negotiate
  double max_ground_slope = 0.5;          // rise over run; steeper than this is "abrupt"
  // Beyond the paper: smooth faces too steep to climb (perception/obstacles/steep_ground_marker.h)
  // and drops (perception/obstacles/drop_lip_marker.h).
  double max_climb_slope_deg = 25.0;      // fitted ground steeper than this is OBSTACLE (90: off)
  double slope_patch_m = 1.0;             // side of the square of cells whose heights a cell's plane is fitted to
  double slope_fit_max_rms_m = 0.04;      // a steep fit counts only if the heights lie this close to the plane
  int slope_fit_min_points = 200;         // GROUND points a patch needs for a fit
  double steep_edge_baseline_m = 0.0;     // > 0: also steep where the ground falls that steeply over this (0: off)
  bool detect_drops = false;              // mark the lips of drops (off: false lips on flat courses, docs/learner.md)
  double drop_lip_margin_m = 0.6;         // before a drop's lip, this much of the approach is OBSTACLE

  // --- Occupancy grid (§3.1 step 2).
  int grid_cells = 201;                   // cells per side (odd, the vehicle in the centre one)
  double cell_size_m = 0.2;

  // --- Model building (§3.1 step 3, step 6).
  int min_cell_points = 510;              // sample size for 95 % confidence (Chakravarty 1999)
  double min_label_fraction = 0.95;       // share of one label a candidate cell needs
  double merge_threshold = 0.10;          // Dist under which a cell merges into a model
  int model_limit = 40;                   // prime models; past it the two most similar merge
  int model_freeze_points = 10000;        // a model stops absorbing points at this count
  double sweep_period_s = 2.0;            // period of the all-pairs model sweep (step 6)
  TextureFeature texture = TextureFeature::kLbp;  // the paper's
  FeatureWeights weights;
  double traversable_below = 0.5;         // obstacle probability under which a cell/model is traversable

  // --- Traversability from experience (§3.1 step 4). The footprint is the
  // robot's (vehicle/interface/robot_description.h).
  double bumper_ahead_m = 0.1;            // the bumper cell lies this far ahead of the bumper face
  double drive_over_model_points = 20.0;  // GROUND evidence a model gains per driven cell per frame
  double bumper_model_points = 2000.0;    // OBSTACLE evidence a model gains per bumper press
  double driven_obstacle_probability = 0.0;  // a driven cell, without slip or strain
  double bumper_obstacle_probability = 1.0;  // the cell at the bumper when it triggers
  // Beyond the paper (its authors' plan): wheel slip and motor current lower
  // the traversability of the cells being driven.
  double slip_threshold = 0.3;            // slip (0..1) below which driving is effortless
  double motor_current_threshold_a = 15.0;  // mean motor current below which driving is effortless
  double motor_current_full_a = 20.0;     // mean current of the full penalty
  double strain_max_obstacle_probability = 0.8;  // driven-cell probability at full slip/current

  // --- Output (§3.1 step 5).
  double change_epsilon = 0.01;           // a cell is re-sent when its value moved by more than this

  // --- Classification (§3.2).
  int window_px = 16;                     // square window side
  double accept_threshold = 0.35;         // Dist under which a window's best match is accepted (measured: docs/evaluation.md)
  double beyond_stereo_near_fraction = 0.5;  // a window with fewer near-range pixels is beyond stereo
  double max_projection_range_m = 60.0;   // flat-ground points farther than this are dropped

  // Throws ConfigError naming the key and value ("perception.window_px: 0 is out of range: ...").
  void Validate() const;
  static const Settings<PerceptionOptions>& Declaration();
};

// The weights Dist uses: `weights` with the texture not chosen by `texture`
// weighing 0.
FeatureWeights MatchWeights(const PerceptionOptions& options);

// Decodes a `perception:` mapping (unknown keys and bad values throw
// ConfigError with file:line:col: key; its `stereo` keys are checked too, and
// decoded by StereoOptions::FromYaml).
PerceptionOptions DecodePerceptionOptions(YamlMap& map);

// Reads the `perception:` section of a vehicle file such as vehicle/lagr.yaml
// (the other sections belong to other modules and are not checked here).
PerceptionOptions LoadPerceptionOptions(const std::string& vehicle_yaml_path);

}  // namespace lagr::perception
