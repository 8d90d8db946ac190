// TraversabilityLearner: the per-frame pipeline of §3.1 and §3.2, taking the
// robot-interface inputs only (images, stereo range, the pose estimate,
// bumper and motor states), never ground truth and never the simulator.
//
// ProcessFrame, for one time step and the stereo pairs seen at it:
//   0. the grid scrolls so the vehicle is in its centre cell (§3.1);
//   -  obstacle detection labels each pair's near-range pixels (§3.1 opening);
//   1. unlabelled or rangeless points are skipped;
//   2. every other point with features goes to the cell its world x, y falls
//      in, regardless of height: histograms, contrast, label counts;
//   3. a touched cell with min_cell_points points, min_label_fraction of one
//      label, is a candidate: the ModelLibrary matches, merges or founds; the
//      cell then links to that model and zeroes its distributions (it is
//      matched afresh the next time it reaches the threshold);
//   4. cells under the footprint are driven (known traversable, made less so
//      by wheel slip or motor current, beyond the paper) and their models gain
//      GROUND evidence; at a bumper press (or a stall or stuck push the
//      reflexes report) the cell ahead is known obstacle and its model gains
//      OBSTACLE evidence; other cells use numOBSTACLE /
//      (numOBSTACLE + numGROUND), their model's when linked;
//   6. every sweep_period_s of simulation time the models are swept (step 6
//      runs before step 5 so the output reflects the merged models);
//   5. only cells whose value changed by more than change_epsilon (or whose
//      source changed) are output: kDrivenOver / kBumper for cells with
//      experience, the model's traversability (kLearnedNear) when linked, the
//      cell's own label ratio (kStereoGeometry) otherwise; each marked felt
//      when it rests on experience of an obstacle (a press or stall at the
//      cell, a model whose experience says obstacle), so the planner knows
//      which obstacles are only sensed; and marked relief when the cell's
//      own points are an OBSTACLE majority made mostly of relief points (the
//      ground's shape: a steep face, a drop), which an IR ray cannot see;
//   §3.2 each pair's whole image is classified by windows; the beyond-stereo
//      results are appended as kLearnedFar.
// Values are obstacle probabilities (0 = traversable, 1 = obstacle).
// SaveState / LoadState turn the whole learner state (models, grid, clocks)
// into bytes and back exactly (learner_state.cc documents the format).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "perception/learner/appearance_histograms.h"
#include "perception/learner/model_library.h"
#include "perception/obstacles/obstacle_detector.h"
#include "perception/learner/perception_options.h"
#include "perception/learner/pixel_features.h"
#include "perception/stereo/range_image.h"
#include "perception/learner/scrolling_grid.h"
#include "perception/learner/window_classifier.h"
#include "vehicle/interface/command_msgs.h"
#include "vehicle/interface/onboard_msgs.h"
#include "vehicle/interface/robot_description.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr::perception {

enum class CellExperience : uint8_t { kNone = 0, kDriven = 1, kBumped = 2 };

struct LearnerCell {
  AppearanceHistograms acc;      // since the last match (zeroed when linked)
  uint32_t ground_total = 0;     // the cell's own label counts (never zeroed)
  uint32_t obstacle_total = 0;
  uint32_t relief_total = 0;     // of obstacle_total, relief OBSTACLE points (ObstacleLabels::relief)
  int model_id = -1;             // linked model (resolve through the library)
  CellExperience experience = CellExperience::kNone;
  float experience_probability = 0.0f;
  float sent_probability = -1.0f;  // last value output; < 0 = never
  EvidenceSource sent_source = EvidenceSource::kStereoGeometry;
  bool sent_felt = false;
  bool touched = false;          // received points this frame
  bool listed = false;           // in the learner's list of cells with data

  bool has_data() const {
    return ground_total + obstacle_total > 0 || model_id >= 0 || experience != CellExperience::kNone;
  }
};

// The vehicle's own state at a frame (robot interface only).
struct VehicleState {
  PoseEstimate pose;
  BumperState bumper;
  MotorState motor;
  // Where the reflexes felt an obstacle without a bumper press since the last
  // frame (a stall, or stuck pushing against something the IR sees): each is
  // treated like a bumper press there. Bumper presses come in `bumper`.
  std::vector<Eigen::Vector2d> felt_hits_W_m;
  // false: none of the above teaches the learner this frame (step 4 skipped,
  // the learn-no-experience ablation: cells and models learn from labels only).
  bool experience = true;
};

// One stereo pair's left image with its range (non-owning views).
struct CameraView {
  const ImageRgb8* image = nullptr;
  const RangeImage* range = nullptr;  // X_VC and the per-pixel points
  PinholeIntrinsics intrinsics;
};

class TraversabilityLearner {
 public:
  // `robot`: the footprint, the front wheels' contact and the bumper face.
  TraversabilityLearner(const PerceptionOptions& options, const RobotDescription& robot);

  // One time step (see the file comment). Throws std::invalid_argument on
  // mismatched image and range sizes.
  TraversabilityEvidence ProcessFrame(const VehicleState& state, std::span<const CameraView> views);

  // Exact round trip of the whole learner state. LoadState throws ConfigError
  // ("learner state: ...") on a truncated, corrupt or wrong-version blob, or
  // one saved with a different grid, leaving this learner unchanged.
  std::vector<uint8_t> SaveState() const;
  void LoadState(std::span<const uint8_t> bytes);
  // Only what belongs to the models, from a saved state of any course: the
  // model library and the tally of failed probes (the odds a sensed obstacle
  // is passable, which the models' own experience balances). The saved grid
  // (cells at world positions of the course it came from) and clocks (its
  // simulation times) are dropped, and this learner's grid is cleared. Same
  // errors as LoadState, except that the saved grid's size need not match.
  void LoadModels(std::span<const uint8_t> bytes);
  // Forgets the occupancy grid (every cell, its links to models and what it
  // sent), keeping the models: a run that starts without map memory.
  void ForgetMap();

  const ModelLibrary& library() const { return library_; }
  const ScrollingGrid<LearnerCell>& grid() const { return grid_; }
  // Hooks for evaluation: the last frame's labels and window classes, per view.
  const std::vector<ObstacleLabels>& last_labels() const { return labels_; }
  const std::vector<WindowClassification>& last_classifications() const { return classifications_; }
  // Counters of the last frame, for tests and reports.
  struct FrameStats {
    int points_binned = 0;
    int candidates = 0;
    bool swept = false;  // the step-6 sweep ran this frame
    int sweep_merges = 0;
    int cells_forgotten = 0;
  };
  const FrameStats& last_stats() const { return stats_; }
  const PerceptionOptions& options() const { return options_; }
  const RobotDescription& robot() const { return robot_; }

  // The cell value step 5 would output, if the cell has any data.
  struct CellValue {
    float obstacle_probability;
    EvidenceSource source;
    bool felt = false;      // CellEvidence::felt
    bool measured = false;  // CellEvidence::measured
    bool relief = false;    // CellEvidence::relief
  };
  std::optional<CellValue> ValueOf(const LearnerCell& cell) const;
  // What the cell's value said before any hit there: obstacle (>= 1/2).
  bool HeldToBeObstacle(const LearnerCell& cell) const;

 private:
  void BinPoints(const CameraView& view, const FeatureImage& features, const ObstacleLabels& labels);
  void BuildModels();
  void ApplyExperience(const VehicleState& state);
  // The cell at idx is known obstacle by experience (a press, stall or stuck push there).
  LearnerCell& MarkBumped(const CellIndex& idx);
  struct DecodedState;
  DecodedState DecodeState(std::span<const uint8_t> bytes) const;  // learner_state.cc
  void EmitChangedCells(std::vector<CellEvidence>* out);

  const PerceptionOptions options_;
  const RobotDescription robot_;
  WindowClassifier classifier_;
  ModelLibrary library_;
  ScrollingGrid<LearnerCell> grid_;

  // Clocks and edges (saved with the state).
  bool have_swept_ = false;
  double last_sweep_t_s_ = 0.0;
  bool bumper_was_pressed_ = false;
  // Presses, stalls and stuck pushes at cells the learner held to be
  // obstacles: probes of a sensed-only obstacle that found it solid.
  uint32_t failed_probes_ = 0;

  // Per-frame scratch, reused to avoid allocation; per view, so views are
  // worked on concurrently.
  std::vector<ObstacleDetector> detectors_;
  std::vector<FeatureImage> features_;
  std::vector<ObstacleLabels> labels_;
  std::vector<WindowClassification> classifications_;
  std::vector<std::size_t> touched_;
  // Slots of cells with data, so step 5 need not scan the whole grid. A cell
  // cleared by scrolling drops out at the next step 5 (sorted and deduplicated
  // there, so the output is in slot order whatever the history).
  std::vector<uint32_t> active_slots_;
  void List(std::size_t slot, LearnerCell& cell) {
    if (!cell.listed) cell.listed = true, active_slots_.push_back(static_cast<uint32_t>(slot));
  }
  FrameStats stats_;
};

}  // namespace lagr::perception
