#include "perception/learner/traversability_learner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tools/common/concurrent_for_each.h"

namespace lagr::perception {

TraversabilityLearner::TraversabilityLearner(const PerceptionOptions& options, const RobotDescription& robot)
    : options_([&] {
        options.Validate();
        return options;
      }()),
      robot_([&] {
        robot.Validate();
        return robot;
      }()),
      classifier_(options_),
      library_(options_),
      grid_(options_.grid_cells, options_.cell_size_m) {}

TraversabilityEvidence TraversabilityLearner::ProcessFrame(const VehicleState& state,
                                                           std::span<const CameraView> views) {
  stats_ = FrameStats{};
  TraversabilityEvidence evidence;
  evidence.t_s = state.pose.t_s;
  evidence.cell_estimates = true;  // step 5 sends each changed cell's current value

  // The map scrolls so the vehicle occupies the centre cell.
  stats_.cells_forgotten = static_cast<int>(grid_.ScrollTo(state.pose.X_WV.translation().head<2>()));

  for (const CameraView& view : views) {
    if (!view.image || !view.range) throw std::invalid_argument("ProcessFrame: a view needs an image and a range");
    if (view.image->width != view.range->width || view.image->height != view.range->height)
      throw std::invalid_argument("ProcessFrame: image and range sizes differ");
  }
  while (detectors_.size() < views.size()) detectors_.emplace_back(options_, robot_);
  features_.resize(views.size());
  labels_.resize(views.size());
  classifications_.resize(views.size());
  // Features and labels of each view are independent of the others: the views
  // are worked on side by side, then binned in order (binning order decides
  // which cells are listed first).
  ForEachIndexConcurrently(views.size(), [&](std::size_t k) {
    features_[k].Compute(*views[k].image, options_.texture);
    detectors_[k].Detect(*views[k].range, &labels_[k]);
  });
  for (std::size_t k = 0; k < views.size(); ++k) BinPoints(views[k], features_[k], labels_[k]);  // steps 1 and 2
  BuildModels();              // step 3
  if (state.experience) ApplyExperience(state);  // step 4
  if (!have_swept_ || state.pose.t_s - last_sweep_t_s_ >= options_.sweep_period_s) {
    if (have_swept_) {  // step 6 (the first frame only starts the clock)
      stats_.swept = true;
      stats_.sweep_merges = library_.Sweep();
    }
    have_swept_ = true;
    last_sweep_t_s_ = state.pose.t_s;
  }
  EmitChangedCells(&evidence.cells);  // step 5
  {
    // Laplace's rule over the probes so far: 1/2 before any. A success is an
    // obstacle model that driving made traversable; a failure, each press,
    // stall or stuck push at what the learner held to be an obstacle.
    const int passable = library_.CountPassableObstacleModels();
    evidence.sensed_obstacle_passable_probability = (passable + 1.0) / (passable + failed_probes_ + 2.0);
  }

  // §3.2: classify every pair's whole image with the models as they now are
  // (side by side: the library is only read), then emit in view order.
  ForEachIndexConcurrently(views.size(), [&](std::size_t k) {
    const FlatGroundCamera camera{views[k].intrinsics, state.pose.X_WV, views[k].range->X_VC};
    classifier_.Classify(features_[k], views[k].range, library_, camera, &classifications_[k]);
  });
  for (const WindowClassification& c : classifications_) WindowClassifier::AppendFarEvidence(c, &evidence.cells);
  return evidence;
}

void TraversabilityLearner::BinPoints(const CameraView& view, const FeatureImage& features,
                                      const ObstacleLabels& labels) {
  const RangeImage& range = *view.range;
  const std::size_t n = static_cast<std::size_t>(range.width) * range.height;
  if (range.points_W.size() != n) throw std::invalid_argument("ProcessFrame: range points_W size mismatch");
  const auto& f = features.features();
  constexpr std::size_t kOff = static_cast<std::size_t>(-1);
  CellIndex last_index{std::numeric_limits<int>::min(), 0};
  std::size_t last_slot = kOff;
  for (std::size_t i = 0; i < n; ++i) {
    const PointLabel label = labels.label[i];
    if (label == PointLabel::kNone || !f[i].valid()) continue;  // step 1
    const Eigen::Vector3f& p = range.points_W[i];
    // Neighbouring pixels mostly fall in the same cell: reuse its lookup.
    const CellIndex index = grid_.IndexOf(Eigen::Vector2d(p.x(), p.y()));
    if (!(index == last_index)) {
      last_index = index;
      last_slot = grid_.Contains(index) ? grid_.StorageIndex(index) : kOff;
    }
    if (last_slot == kOff) continue;  // projects outside the map
    const std::size_t slot = last_slot;
    LearnerCell& cell = grid_.slot(slot);
    cell.acc.AddLabelled(f[i], label);  // step 2, whatever the point's height
    if (label == PointLabel::kGround) {
      ++cell.ground_total;
    } else {
      ++cell.obstacle_total;
      if (!labels.relief.empty() && labels.relief[i]) ++cell.relief_total;
    }
    if (!cell.touched) {
      cell.touched = true;
      touched_.push_back(slot);
      List(slot, cell);
    }
    ++stats_.points_binned;
  }
}

void TraversabilityLearner::BuildModels() {
  for (const std::size_t slot : touched_) {
    LearnerCell& cell = grid_.slot(slot);
    cell.touched = false;
    const AppearanceHistograms& a = cell.acc;
    if (a.points < static_cast<uint32_t>(options_.min_cell_points)) continue;  // 510-point rule
    const uint32_t major = std::max(a.ground, a.obstacle);
    if (major < options_.min_label_fraction * (a.ground + a.obstacle)) continue;  // 95 % rule
    ++stats_.candidates;
    // The cell's traversability type: its experience if it has any, else its labels.
    const double p = cell.experience != CellExperience::kNone ? cell.experience_probability
                                                               : a.LabelObstacleProbability();
    const auto match = library_.AddCandidate(a, library_.IsTraversable(p));
    cell.model_id = match.model_id;  // link ...
    cell.acc.Clear();                // ... and zero the local distributions
  }
  touched_.clear();
}

void TraversabilityLearner::ApplyExperience(const VehicleState& state) {
  const Eigen::Isometry3d& X_WV = state.pose.X_WV;
  const Eigen::Isometry3d X_VW = X_WV.inverse();
  // Beyond the paper: slip and motor strain make driven cells less traversable.
  const auto excess = [](double value, double lo, double hi) { return std::clamp((value - lo) / (hi - lo), 0.0, 1.0); };
  const double current_a = 0.5 * (std::fabs(state.motor.left_current_a) + std::fabs(state.motor.right_current_a));
  const double strain = std::max(excess(state.motor.slip, options_.slip_threshold, 1.0),
                                 excess(current_a, options_.motor_current_threshold_a, options_.motor_current_full_a));
  const float driven_p = static_cast<float>(options_.driven_obstacle_probability +
                                            (options_.strain_max_obstacle_probability -
                                             options_.driven_obstacle_probability) * strain);

  // Cells whose centres lie under the footprint rectangle.
  const double hl = robot_.body.front_x_m(), hw = 0.5 * robot_.body.width_m;
  const double reach = std::hypot(hl, hw);
  const Eigen::Vector2d c = X_WV.translation().head<2>();
  const CellIndex lo = grid_.IndexOf(c - Eigen::Vector2d(reach, reach));
  const CellIndex hi = grid_.IndexOf(c + Eigen::Vector2d(reach, reach));
  for (int iy = lo.iy; iy <= hi.iy; ++iy)
    for (int ix = lo.ix; ix <= hi.ix; ++ix) {
      const CellIndex idx{ix, iy};
      if (!grid_.Contains(idx)) continue;
      const Eigen::Vector2d centre = grid_.CenterOf(idx);
      const Eigen::Vector3d p_V = X_VW * Eigen::Vector3d(centre.x(), centre.y(), X_WV.translation().z());
      if (std::fabs(p_V.x()) > hl || std::fabs(p_V.y()) > hw) continue;
      LearnerCell& cell = grid_.at(idx);
      List(grid_.StorageIndex(idx), cell);
      cell.experience = CellExperience::kDriven;
      cell.experience_probability = driven_p;
      library_.AddExperience(cell.model_id, options_.drive_over_model_points * (1.0 - strain),
                             options_.drive_over_model_points * strain);
    }

  if (state.bumper.pressed) {
    const Eigen::Vector3d bumper_W = X_WV * Eigen::Vector3d(hl + options_.bumper_ahead_m, 0.0, 0.0);
    if (const auto idx = grid_.Find(bumper_W.head<2>())) {
      const LearnerCell& cell = grid_.at(*idx);
      // The model is told once per press, not once per frame the bumper stays in.
      if (!bumper_was_pressed_) {
        failed_probes_ += HeldToBeObstacle(cell) ? 1 : 0;
        library_.AddExperience(cell.model_id, 0.0, options_.bumper_model_points);
      }
      MarkBumped(*idx);
    }
  }
  bumper_was_pressed_ = state.bumper.pressed;

  // Stalls and stuck pushes: like a press at each reported point; each model
  // is told once per report, as for a press.
  std::vector<int> told;
  bool probe_failed = false;
  for (const Eigen::Vector2d& hit_W : state.felt_hits_W_m) {
    const auto idx = grid_.Find(hit_W);
    if (!idx) continue;
    probe_failed = probe_failed || HeldToBeObstacle(grid_.at(*idx));
    const int model = library_.Resolve(MarkBumped(*idx).model_id);
    if (model < 0 || std::find(told.begin(), told.end(), model) != told.end()) continue;
    told.push_back(model);
    library_.AddExperience(model, 0.0, options_.bumper_model_points);
  }
  failed_probes_ += probe_failed ? 1 : 0;
}

LearnerCell& TraversabilityLearner::MarkBumped(const CellIndex& idx) {
  LearnerCell& cell = grid_.at(idx);
  List(grid_.StorageIndex(idx), cell);
  cell.experience = CellExperience::kBumped;
  cell.experience_probability = static_cast<float>(options_.bumper_obstacle_probability);
  return cell;
}

void TraversabilityLearner::ForgetMap() {
  grid_ = ScrollingGrid<LearnerCell>(options_.grid_cells, options_.cell_size_m);
  active_slots_.clear();
}

bool TraversabilityLearner::HeldToBeObstacle(const LearnerCell& cell) const {
  const auto value = ValueOf(cell);
  return value && value->obstacle_probability >= 0.5f;
}

std::optional<TraversabilityLearner::CellValue> TraversabilityLearner::ValueOf(const LearnerCell& cell) const {
  if (cell.experience == CellExperience::kBumped)
    return CellValue{cell.experience_probability, EvidenceSource::kBumper, true};
  if (cell.experience == CellExperience::kDriven)
    return CellValue{cell.experience_probability, EvidenceSource::kDrivenOver, cell.experience_probability >= 0.5f};
  const uint32_t n = cell.ground_total + cell.obstacle_total;
  const double own_p = n > 0 ? static_cast<double>(cell.obstacle_total) / n : 0.0;
  const bool own_obstacle = n > 0 && !library_.IsTraversable(own_p);
  // The cell's own points say OBSTACLE, and mostly because of the ground's
  // shape: an IR ray over the cell says nothing of it (CellEvidence::relief).
  const bool relief = own_obstacle && 2 * static_cast<uint64_t>(cell.relief_total) > cell.obstacle_total;
  if (cell.model_id >= 0) {
    if (const Model* m = library_.Find(cell.model_id)) {
      const double model_p = m->ObstacleProbability();
      // Appearance against geometry (docs/learner.md): a cell that looks like
      // ground the labels taught (a GROUND-labelled model) but whose own
      // points say OBSTACLE (a steep face or a drop's lip of the same grass)
      // is not sent as traversable; it keeps its own geometry's value. A model
      // labelled OBSTACLE that experience made traversable (tall grass) still
      // wins: there the cell's labels are the model's, and driving overruled them.
      if (own_obstacle && library_.IsTraversable(model_p) &&
          library_.IsTraversable(m->appearance.LabelObstacleProbability()))
        return CellValue{static_cast<float>(own_p), EvidenceSource::kStereoGeometry, false, false, relief};
      return CellValue{static_cast<float>(model_p), EvidenceSource::kLearnedNear, m->ExperienceSaysObstacle(),
                       own_obstacle, relief};
    }
  }
  if (n == 0) return std::nullopt;
  return CellValue{static_cast<float>(own_p), EvidenceSource::kStereoGeometry, false, false, relief};
}

void TraversabilityLearner::EmitChangedCells(std::vector<CellEvidence>* out) {
  std::sort(active_slots_.begin(), active_slots_.end());
  active_slots_.erase(std::unique(active_slots_.begin(), active_slots_.end()), active_slots_.end());
  std::size_t kept = 0;
  for (const uint32_t slot : active_slots_) {
    LearnerCell& cell = grid_.slot(slot);
    if (!cell.has_data()) continue;  // cleared by scrolling: drop it
    active_slots_[kept++] = slot;
    const auto value = ValueOf(cell);
    if (!value) continue;
    const bool changed = cell.sent_probability < 0.0f || cell.sent_source != value->source ||
                         cell.sent_felt != value->felt ||
                         std::fabs(value->obstacle_probability - cell.sent_probability) > options_.change_epsilon;
    if (!changed) continue;
    cell.sent_probability = value->obstacle_probability;
    cell.sent_source = value->source;
    cell.sent_felt = value->felt;
    // `measured` and `relief` ride on the sends the value makes (a change of
    // them alone is not sent): a send is an observation, so sending more
    // would change the world model's sums whether or not anything uses the flag.
    out->push_back({grid_.CenterOf(grid_.IndexOfSlot(slot)), value->obstacle_probability, value->source, value->felt,
                    value->measured, value->relief});
  }
  active_slots_.resize(kept);
}

}  // namespace lagr::perception
