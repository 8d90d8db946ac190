#include "tools/eval/evaluation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "sim/render/render_scene.h"
#include "tools/course/course_runner.h"
#include "tools/common/config_error.h"

namespace lagr::tools {

using perception::PointLabel;
using perception::RangeState;
using perception::WindowClass;

void ScoreTally::Add(sim::TrueClass truth, WindowClass predicted) {
  ++points;
  const bool ground = truth == sim::TrueClass::kGround;
  ++(ground ? ground_points : obstacle_points);
  if (predicted == WindowClass::kUnknown) {
    ++unknown;
  } else if (ground) {
    if (predicted == WindowClass::kGround) ++correct, ++ground_correct; else ++obstacle_for_ground;
  } else {
    if (predicted == WindowClass::kObstacle) ++correct, ++obstacle_correct; else ++ground_for_obstacle;
  }
}

ScoreTally& ScoreTally::operator+=(const ScoreTally& o) {
  points += o.points;
  correct += o.correct;
  unknown += o.unknown;
  obstacle_for_ground += o.obstacle_for_ground;
  ground_for_obstacle += o.ground_for_obstacle;
  ground_points += o.ground_points;
  obstacle_points += o.obstacle_points;
  ground_correct += o.ground_correct;
  obstacle_correct += o.obstacle_correct;
  return *this;
}

namespace {
std::optional<double> Percent(int64_t part, int64_t whole) {
  if (whole <= 0) return std::nullopt;
  return 100.0 * static_cast<double>(part) / static_cast<double>(whole);
}
}  // namespace

std::optional<double> ScoreTally::ground_recall() const { return Percent(ground_correct, ground_points); }
std::optional<double> ScoreTally::obstacle_recall() const { return Percent(obstacle_correct, obstacle_points); }

std::optional<double> ScoreTally::balanced_accuracy() const {
  const auto g = ground_recall(), o = obstacle_recall();
  if (!g || !o) return std::nullopt;
  return (*g + *o) / 2.0;
}

std::optional<double> ScoreTally::obstacle_precision() const {
  return Percent(obstacle_correct, obstacle_correct + obstacle_for_ground);
}

double ScoreTally::majority_percent() const {
  return points > 0 ? 100.0 * static_cast<double>(std::max(ground_points, obstacle_points)) / points : 0.0;
}

std::optional<double> LearnerToStereoRatio(const ScoreTally& learner, const ScoreTally& stereo) {
  if (stereo.points <= 0 || stereo.correct <= 0 || learner.points <= 0) return std::nullopt;
  return learner.percent_correct() / stereo.percent_correct();
}

void EvaluationOptions::Validate() const {
  if (!all_pixels && points_per_frame <= 0) {
    throw ConfigError(fmt::format("--points-per-frame ({}) must be positive (or 'all')", points_per_frame));
  }
}

bool IsScorable(const sim::LabelImage& truth, std::size_t i) {
  return truth.material_id[i] != sim::kSkyMaterialId && truth.true_class[i] != sim::TrueClass::kNone;
}

WindowClass ToWindowClass(PointLabel label) {
  switch (label) {
    case PointLabel::kGround: return WindowClass::kGround;
    case PointLabel::kObstacle: return WindowClass::kObstacle;
    case PointLabel::kNone: break;
  }
  return WindowClass::kUnknown;
}

Evaluator::Evaluator(const EvaluationOptions& options) : options_((options.Validate(), options)), rng_(options.seed) {}

void Evaluator::ScoreView(const sim::LabelImage& truth, const perception::WindowClassification& classes,
                          const perception::RangeImage* range, const perception::ObstacleLabels* stereo_labels,
                          const RobotMapsAtView* maps) {
  const std::size_t n = static_cast<std::size_t>(truth.width) * truth.height;
  if (truth.material_id.size() != n || truth.true_class.size() != n) {
    throw std::invalid_argument("evaluation: label image buffers do not match its size");
  }
  if (classes.image_width != truth.width || classes.image_height != truth.height) {
    throw std::invalid_argument(fmt::format("evaluation: classification of a {}x{} image for a {}x{} label image",
                                            classes.image_width, classes.image_height, truth.width, truth.height));
  }
  if (range && (range->width != truth.width || range->height != truth.height)) {
    throw std::invalid_argument("evaluation: range image size differs from the label image");
  }
  if (stereo_labels && (stereo_labels->width != truth.width || stereo_labels->height != truth.height)) {
    throw std::invalid_argument("evaluation: stereo label image size differs from the label image");
  }
  if (maps && (!maps->true_depth_m || maps->true_depth_m->width != truth.width ||
               maps->true_depth_m->height != truth.height || !maps->learner || !maps->world_model || !range)) {
    throw std::invalid_argument("evaluation: the robot's maps need a true depth image of the label image's size, "
                                "a learner, a world model and a range");
  }
  ++scores_.frames;
  scorable_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (IsScorable(truth, i)) scorable_.push_back(static_cast<uint32_t>(i));
  }
  const auto score = [&](uint32_t i) {
    ScorePixel(truth, i, static_cast<int>(i % truth.width), static_cast<int>(i / truth.width), classes, range,
               stereo_labels, maps);
  };
  if (options_.all_pixels) {
    for (uint32_t i : scorable_) score(i);
    return;
  }
  // Partial Fisher-Yates: N distinct scorable pixels. The index is drawn by
  // multiply-shift rather than std::uniform_int_distribution, whose algorithm
  // differs between standard libraries, so a seed means the same points anywhere.
  const std::size_t draws = std::min<std::size_t>(options_.points_per_frame, scorable_.size());
  for (std::size_t k = 0; k < draws; ++k) {
    const uint64_t remaining = scorable_.size() - k;
    const std::size_t j = k + static_cast<std::size_t>((static_cast<unsigned __int128>(rng_()) * remaining) >> 64);
    std::swap(scorable_[k], scorable_[j]);
    score(scorable_[k]);
  }
}

namespace {
// Obstacle probability as a class: OBSTACLE at 0.5 or more; unknown without a value.
WindowClass ClassOf(std::optional<float> obstacle_probability) {
  if (!obstacle_probability) return WindowClass::kUnknown;
  return *obstacle_probability >= 0.5f ? WindowClass::kObstacle : WindowClass::kGround;
}

// The learner's cell value and the world model's at the point pixel (u, v)
// shows: its true depth along the optical axis, placed by the range image's
// camera and pose estimate.
std::pair<WindowClass, WindowClass> RobotClassesAt(const RobotMapsAtView& maps, const perception::RangeImage& range,
                                                   std::size_t i, int u, int v) {
  const float depth_m = maps.true_depth_m->data[i];
  if (!std::isfinite(depth_m)) return {WindowClass::kUnknown, WindowClass::kUnknown};
  const PinholeIntrinsics& K = maps.intrinsics;
  const Eigen::Vector3d p_C((u - K.cx_px) / K.fx_px * depth_m, (v - K.cy_px) / K.fy_px * depth_m, depth_m);
  const Eigen::Vector2d p_W = (range.X_WV * (range.X_VC * p_C)).head<2>();
  std::optional<float> cell;
  const auto& grid = maps.learner->grid();
  if (const auto index = grid.Find(p_W)) {
    if (const auto value = maps.learner->ValueOf(grid.at(*index))) cell = value->obstacle_probability;
  }
  std::optional<float> map;
  if (const auto c = maps.world_model->geometry().CellOf(p_W)) {
    map = maps.world_model->ObstacleProbability(c->ix, c->iy);
  }
  return {ClassOf(cell), ClassOf(map)};
}
}  // namespace

void Evaluator::ScorePixel(const sim::LabelImage& truth, std::size_t i, int u, int v,
                           const perception::WindowClassification& classes, const perception::RangeImage* range,
                           const perception::ObstacleLabels* stereo_labels, const RobotMapsAtView* maps) {
  const sim::TrueClass t = truth.true_class[i];
  const perception::WindowResult* window = classes.WindowAtPixel(u, v);
  const WindowClass predicted = window ? window->cls : WindowClass::kUnknown;
  // A pixel outside the window tiling has no near-range verdict either: beyond.
  const bool beyond = window ? window->beyond_stereo : true;
  scores_.all.Add(t, predicted);
  (beyond ? scores_.beyond_stereo : scores_.within_stereo).Add(t, predicted);
  // Why the truth is OBSTACLE, where the label image says.
  const bool by_cause = t == sim::TrueClass::kObstacle && truth.true_cause.size() == truth.true_class.size();
  const std::size_t cause = by_cause ? static_cast<std::size_t>(truth.true_cause[i]) : 0;
  if (by_cause && !beyond) {
    scores_.within_stereo_by_cause.at(cause).Add(t, predicted);
    if (maps) {
      const auto [cell, map] = RobotClassesAt(*maps, *range, i, u, v);
      scores_.cells_by_cause.at(cause).Add(t, cell);
      scores_.world_model_by_cause.at(cause).Add(t, map);
    }
  }
  // As in the paper's Table 6: only points the detector labelled (near range).
  if (range && stereo_labels && range->state[i] == RangeState::kNear &&
      stereo_labels->label[i] != PointLabel::kNone) {
    const WindowClass stereo = ToWindowClass(stereo_labels->label[i]);
    scores_.stereo_obstacle_detection.Add(t, stereo);
    if (by_cause) scores_.stereo_detection_by_cause.at(cause).Add(t, stereo);
  }
}

namespace {
nlohmann::json OrNull(std::optional<double> v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

// "n/a" where a figure is undefined (no point of the class).
std::string Pct(std::optional<double> v) { return v ? fmt::format("{:.1f}", *v) : std::string("n/a"); }
std::string Ratio(std::optional<double> v) { return v ? fmt::format("{:.3f}", *v) : std::string("n/a"); }
}  // namespace

nlohmann::json TallyToJson(const ScoreTally& t) {
  return {{"points", t.points},
          {"correct", t.correct},
          {"incorrect", t.incorrect()},
          {"percent_correct", t.percent_correct()},
          {"errors",
           {{"unknown", t.PercentOfErrors(t.unknown)},
            {"obstacle_for_ground", t.PercentOfErrors(t.obstacle_for_ground)},
            {"ground_for_obstacle", t.PercentOfErrors(t.ground_for_obstacle)}}},
          {"ground", {{"points", t.ground_points}, {"correct", t.ground_correct}, {"recall", OrNull(t.ground_recall())}}},
          {"obstacle",
           {{"points", t.obstacle_points}, {"correct", t.obstacle_correct}, {"recall", OrNull(t.obstacle_recall())}}},
          {"balanced_accuracy", OrNull(t.balanced_accuracy())},
          {"obstacle_precision", OrNull(t.obstacle_precision())},
          {"baselines",
           {{"always_ground", t.always_ground_percent()},
            {"majority", t.majority_percent()},
            {"majority_class", t.majority_class()}}}};
}

nlohmann::json CauseToJson(const ScoreTally& t) {
  return {{"points", t.obstacle_points},
          {"correct", t.obstacle_correct},
          {"recall", OrNull(t.obstacle_recall())},
          {"unknown", t.unknown},
          {"ground_for_obstacle", t.ground_for_obstacle}};
}

namespace {
// The causes an OBSTACLE point can have, in the order reports list them.
constexpr sim::TrueCause kObstacleCauses[] = {sim::TrueCause::kSlope, sim::TrueCause::kDrop, sim::TrueCause::kSolid,
                                              sim::TrueCause::kVegetation, sim::TrueCause::kMaterial};
const ScoreTally& Of(const CauseTallies& t, sim::TrueCause c) { return t.at(static_cast<std::size_t>(c)); }

nlohmann::json ByCauseJson(const EvaluationScores& s) {
  nlohmann::json j = nlohmann::json::object();
  for (sim::TrueCause c : kObstacleCauses) {
    j[sim::ToString(c)] = {{"within_stereo", CauseToJson(Of(s.within_stereo_by_cause, c))},
                           {"stereo_obstacle_detection", CauseToJson(Of(s.stereo_detection_by_cause, c))},
                           {"learner_cells", CauseToJson(Of(s.cells_by_cause, c))},
                           {"world_model", CauseToJson(Of(s.world_model_by_cause, c))}};
  }
  return j;
}

// "45.0 % of 120", or "n/a % of 0".
std::string RecallOf(const ScoreTally& t) {
  return fmt::format("{} % of {}", Pct(t.obstacle_recall()), t.obstacle_points);
}
}  // namespace

std::string CauseTableMarkdown(const EvaluationScores& s) {
  std::string md = "### Obstacle recall within stereo range, by cause\n\n";
  md += "| Cause | Learner: points | Learner: recall (%) | Learner: unknown | Learner: called GROUND | Stereo: points "
        "| Stereo: recall (%) | Stereo: called GROUND | Cells: recall (%) | Cells: called GROUND "
        "| World model: recall (%) | World model: called GROUND |\n";
  md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (sim::TrueCause c : kObstacleCauses) {
    const ScoreTally& l = Of(s.within_stereo_by_cause, c);
    const ScoreTally& d = Of(s.stereo_detection_by_cause, c);
    const ScoreTally& cells = Of(s.cells_by_cause, c);
    const ScoreTally& map = Of(s.world_model_by_cause, c);
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", sim::ToString(c),
                      l.obstacle_points, Pct(l.obstacle_recall()), l.unknown, l.ground_for_obstacle, d.obstacle_points,
                      Pct(d.obstacle_recall()), d.ground_for_obstacle, Pct(cells.obstacle_recall()),
                      cells.ground_for_obstacle, Pct(map.obstacle_recall()), map.ground_for_obstacle);
  }
  md += "\n`slope`: ground steeper than 25 deg standing up from its surroundings (a face); `drop`: steep ground "
        "leading down below them (a bank of a ditch); `solid`, `vegetation`, `material`: a solid's footprint, "
        "impassable vegetation, an obstacle-class ground material. Learner: its §3.2 window (what the paper scored); "
        "cells and world model: what the robot holds at the point (the learner's cell value, step 5, and the planner's "
        "map), OBSTACLE at 0.5 or more, on the learner's points.\n\n";
  return md;
}

nlohmann::json ScoresToJson(const EvaluationScores& s) {
  return {{"all", TallyToJson(s.all)},
          {"obstacle_by_cause", ByCauseJson(s)},
          {"within_stereo", TallyToJson(s.within_stereo)},
          {"beyond_stereo", TallyToJson(s.beyond_stereo)},
          {"stereo_obstacle_detection", TallyToJson(s.stereo_obstacle_detection)},
          {"frames", s.frames},
          {"within_stereo_share", OrNull(Percent(s.within_stereo.points, s.all.points))},
          {"learner_to_stereo", OrNull(LearnerToStereoRatio(s.all, s.stereo_obstacle_detection))},
          {"beyond_stereo_to_stereo", OrNull(LearnerToStereoRatio(s.beyond_stereo, s.stereo_obstacle_detection))},
          {"paper",
           {{"learner_percent_correct", PaperFigures::learner_percent()},
            {"learner_points", PaperFigures::kLearnerPoints},
            {"stereo_percent_correct", PaperFigures::stereo_percent()},
            {"stereo_points", PaperFigures::kStereoPoints},
            {"learner_to_stereo", PaperFigures::learner_to_stereo()},
            {"stereo_share", PaperFigures::stereo_share_percent()}}}};
}

std::string TallyTableMarkdown(const std::string& title, const ScoreTally& t) {
  std::string md = fmt::format("### {}\n\n", title);
  md += "| Ground-truth points | Number correct | Percent correct | Number incorrect | Percent incorrect |\n";
  md += "|---:|---:|---:|---:|---:|\n";
  md += fmt::format("| {} | {} | {:.1f} | {} | {:.1f} |\n\n", t.points, t.correct, t.percent_correct(),
                    t.incorrect(), t.percent_incorrect());
  md += "| Errors | Unknown | Obstacle instead of Ground | Ground instead of Obstacle |\n";
  md += "|---|---:|---:|---:|\n";
  md += fmt::format("| percent of errors | {:.1f} | {:.1f} | {:.1f} |\n\n", t.PercentOfErrors(t.unknown),
                    t.PercentOfErrors(t.obstacle_for_ground), t.PercentOfErrors(t.ground_for_obstacle));
  md += "| True class | Points | Correct | Recall (%) | Unknown | Called the other class |\n";
  md += "|---|---:|---:|---:|---:|---:|\n";
  md += fmt::format("| GROUND | {} | {} | {} | {} | {} |\n", t.ground_points, t.ground_correct,
                    Pct(t.ground_recall()), t.ground_points - t.ground_correct - t.obstacle_for_ground,
                    t.obstacle_for_ground);
  md += fmt::format("| OBSTACLE | {} | {} | {} | {} | {} |\n\n", t.obstacle_points, t.obstacle_correct,
                    Pct(t.obstacle_recall()), t.obstacle_points - t.obstacle_correct - t.ground_for_obstacle,
                    t.ground_for_obstacle);
  md += fmt::format("Balanced accuracy {} %; obstacle precision {} %; baselines: always GROUND {:.1f} %, always "
                    "the majority class ({}) {:.1f} % (balanced accuracy of either: 50 %).\n\n",
                    Pct(t.balanced_accuracy()), Pct(t.obstacle_precision()), t.always_ground_percent(),
                    t.majority_class(), t.majority_percent());
  return md;
}

std::string SummaryTableMarkdown(const EvaluationScores& s) {
  std::string md = "### Summary, beside the paper\n\n";
  md += "| Points | Number | Obstacle points | Percent correct | Ground recall | Obstacle recall | Balanced accuracy "
        "| Always GROUND | Majority class | Paper (% correct, points) |\n";
  md += "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
  const auto row = [&md](const char* name, const ScoreTally& t, const std::string& paper) {
    md += fmt::format("| {} | {} | {} | {:.1f} | {} | {} | {} | {:.1f} | {:.1f} | {} |\n", name, t.points,
                      t.obstacle_points, t.percent_correct(), Pct(t.ground_recall()), Pct(t.obstacle_recall()),
                      Pct(t.balanced_accuracy()), t.always_ground_percent(), t.majority_percent(), paper);
  };
  row("learner, all", s.all,
      fmt::format("{:.1f} of {} (Table 5)", PaperFigures::learner_percent(), PaperFigures::kLearnerPoints));
  row("learner, within stereo", s.within_stereo, "-");
  row("learner, beyond stereo", s.beyond_stereo, "-");
  row("stereo detection alone", s.stereo_obstacle_detection,
      fmt::format("{:.1f} of {} (Table 6)", PaperFigures::stereo_percent(), PaperFigures::kStereoPoints));
  md += fmt::format(
      "\nLearner / stereo (percent correct over Table 6's): {} here, {:.3f} in the paper (86 % / 91 %: \"learning "
      "performs 95% optimally\"); beyond stereo / stereo: {}. Points within stereo range: {} % here, {:.1f} % in the "
      "paper (Table 6's points of Table 5's).\n\n",
      Ratio(LearnerToStereoRatio(s.all, s.stereo_obstacle_detection)), PaperFigures::learner_to_stereo(),
      Ratio(LearnerToStereoRatio(s.beyond_stereo, s.stereo_obstacle_detection)),
      Pct(Percent(s.within_stereo.points, s.all.points)), PaperFigures::stereo_share_percent());
  return md;
}

std::string SummaryLine(const EvaluationScores& s) {
  const ScoreTally& a = s.all;
  const ScoreTally& b = s.beyond_stereo;
  const auto faces_and_drops = fmt::format(
      "; within stereo, obstacle recall of steep faces {} (stereo {}; cells {} %, world model {} %), of drops {} "
      "(stereo {}; cells {} %, world model {} %)",
      RecallOf(Of(s.within_stereo_by_cause, sim::TrueCause::kSlope)),
      RecallOf(Of(s.stereo_detection_by_cause, sim::TrueCause::kSlope)),
      Pct(Of(s.cells_by_cause, sim::TrueCause::kSlope).obstacle_recall()),
      Pct(Of(s.world_model_by_cause, sim::TrueCause::kSlope).obstacle_recall()),
      RecallOf(Of(s.within_stereo_by_cause, sim::TrueCause::kDrop)),
      RecallOf(Of(s.stereo_detection_by_cause, sim::TrueCause::kDrop)),
      Pct(Of(s.cells_by_cause, sim::TrueCause::kDrop).obstacle_recall()),
      Pct(Of(s.world_model_by_cause, sim::TrueCause::kDrop).obstacle_recall()));
  return fmt::format(
      "{} points ({} obstacle), {:.1f} % correct, balanced {} % (ground recall {} %, obstacle recall {} %); beyond "
      "stereo {} points ({} obstacle): {:.1f} % correct, balanced {} %, obstacle recall {} %; baselines always GROUND "
      "{:.1f} %, majority {:.1f} %; stereo detection {:.1f} % of {}; learner / stereo {} (paper {:.2f})",
      a.points, a.obstacle_points, a.percent_correct(), Pct(a.balanced_accuracy()), Pct(a.ground_recall()),
      Pct(a.obstacle_recall()), b.points, b.obstacle_points, b.percent_correct(), Pct(b.balanced_accuracy()),
      Pct(b.obstacle_recall()), a.always_ground_percent(), a.majority_percent(),
      s.stereo_obstacle_detection.percent_correct(), s.stereo_obstacle_detection.points,
      Ratio(LearnerToStereoRatio(s.all, s.stereo_obstacle_detection)), PaperFigures::learner_to_stereo()) +
         faces_and_drops;
}

const char* ToString(FeatureSetting setting) {
  switch (setting) {
    case FeatureSetting::kAll: return "all";
    case FeatureSetting::kNoTexture: return "no-texture";
    case FeatureSetting::kNoColor: return "no-color";
    case FeatureSetting::kOnlyColor: return "only-color";
    case FeatureSetting::kAllMultiscale: return "all-multiscale";
    case FeatureSetting::kNoColorMultiscale: return "no-color-multiscale";
  }
  return "?";
}

std::vector<std::string> FeatureSettingNames() {
  std::vector<std::string> names;
  for (FeatureSetting s : kFeatureSettings) names.emplace_back(ToString(s));
  return names;
}

FeatureSetting ParseFeatureSetting(const std::string& name) {
  for (FeatureSetting s : kFeatureSettings) {
    if (name == ToString(s)) return s;
  }
  throw ConfigError(fmt::format("--features: '{}' is not one of {}", name, fmt::join(FeatureSettingNames(), ", ")));
}

void ApplyFeatureSetting(FeatureSetting setting, perception::PerceptionOptions* p) {
  perception::FeatureWeights* w = &p->weights;
  switch (setting) {
    case FeatureSetting::kAll: break;
    case FeatureSetting::kNoTexture: w->lbp = 0.0, w->lbp_riu2 = 0.0, w->contrast = 0.0; break;
    case FeatureSetting::kNoColor: w->rg = 0.0, w->gb = 0.0; break;
    case FeatureSetting::kOnlyColor: w->intensity = 0.0, w->lbp = 0.0, w->lbp_riu2 = 0.0, w->contrast = 0.0; break;
    case FeatureSetting::kAllMultiscale: p->texture = perception::TextureFeature::kLbpRiu2Multiscale; break;
    case FeatureSetting::kNoColorMultiscale:
      p->texture = perception::TextureFeature::kLbpRiu2Multiscale;
      w->rg = 0.0, w->gb = 0.0;
      break;
  }
}

std::optional<PaperTable7> PaperTable7Of(FeatureSetting setting) {
  switch (setting) {
    case FeatureSetting::kAll: return PaperTable7{85.8, 80.3};  // Tables 3 and 4
    case FeatureSetting::kNoTexture: return PaperTable7{83.52, 82.35};
    case FeatureSetting::kNoColor: return PaperTable7{53.26, 76.12};
    case FeatureSetting::kOnlyColor: return PaperTable7{86.25, 56.40};
    case FeatureSetting::kAllMultiscale:
    case FeatureSetting::kNoColorMultiscale: return std::nullopt;
  }
  return std::nullopt;
}

std::string Table7Header() {
  return "| Features | Points | Obstacle points | % correct | Within stereo | Beyond stereo | Balanced accuracy | "
         "Obstacle recall | Beyond: balanced accuracy | Beyond: obstacle recall | Errors: unknown / O-for-G / G-for-O "
         "(% of errors) | Paper Test 7 / Test 9 (% correct) |\n"
         "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n";
}

std::string Table7Row(const std::string& label, FeatureSetting setting, const EvaluationScores& s) {
  const ScoreTally& a = s.all;
  const ScoreTally& b = s.beyond_stereo;
  const std::optional<PaperTable7> paper = PaperTable7Of(setting);
  return fmt::format("| {} | {} | {} | {:.1f} | {:.1f} | {:.1f} | {} | {} | {} | {} | {:.1f} / {:.1f} / {:.1f} | "
                     "{} |\n",
                     label, a.points, a.obstacle_points, a.percent_correct(), s.within_stereo.percent_correct(),
                     b.percent_correct(), Pct(a.balanced_accuracy()), Pct(a.obstacle_recall()),
                     Pct(b.balanced_accuracy()), Pct(b.obstacle_recall()), a.PercentOfErrors(a.unknown),
                     a.PercentOfErrors(a.obstacle_for_ground), a.PercentOfErrors(a.ground_for_obstacle),
                     paper ? fmt::format("{:.1f} / {:.1f}", paper->test7, paper->test9) : std::string("—"));
}

void ScoreCameraTick(const onboard::OnboardStack& stack, const CameraTick& tick,
                     const std::vector<sim::RenderedView>& left_truth, Evaluator& evaluator) {
  const auto& learner = stack.learner();
  const auto& classes = learner.last_classifications();
  const auto& labels = learner.last_labels();
  const auto& ranges = stack.last_ranges();
  const std::size_t pairs = left_truth.size();
  if (classes.size() != pairs || labels.size() != pairs || ranges.size() != pairs) {
    throw std::logic_error(fmt::format("evaluation: {} truth views but {} classifications, {} label images, {} ranges",
                                       pairs, classes.size(), labels.size(), ranges.size()));
  }
  if (tick.frames.size() != pairs) {
    throw std::logic_error(fmt::format("evaluation: {} truth views but {} camera frames", pairs, tick.frames.size()));
  }
  for (std::size_t k = 0; k < pairs; ++k) {
    const RobotMapsAtView maps{&left_truth[k].depth_m, tick.frames[k].model.intrinsics, &learner, &stack.world_model()};
    evaluator.ScoreView(left_truth[k].labels, classes[k], &ranges[k], &labels[k], &maps);
  }
}

CourseRunOptions EvaluationCourseRun(const std::string& world, const std::string& out_dir,
                                     std::optional<uint64_t> course_seed, const std::string& vehicle_yaml,
                                     bool progress) {
  CourseRunOptions run;
  run.world = world;
  run.runs = 1;
  run.out_dir = out_dir;
  run.seed = course_seed;
  run.vehicle_yaml = vehicle_yaml;
  run.mode = onboard::LearnMode();  // the learner from an empty start: no memory file
  run.progress = progress;
  run.write_report = false;
  run.operator_views_per_run = 0;
  return run;
}

CourseEvaluation RunOneOf(const CourseRunOutput& out, const EvaluationScores& scores) {
  CourseEvaluation result;
  result.scores = scores;
  if (!out.results.runs.empty()) {
    result.reached_goal = out.results.runs.front().reached_goal;
    result.time_s = out.results.runs.front().time_s;
    result.wall_s = out.results.runs.front().wall_s;
  }
  return result;
}

CourseEvaluation EvaluateCourse(const CourseEvaluationOptions& options) {
  options.scoring.Validate();
  Evaluator evaluator(options.scoring);
  CourseRunOptions run = EvaluationCourseRun(options.world, options.out_dir, options.course_seed,
                                             options.vehicle_yaml, options.progress);
  const FeatureSetting features = options.features;
  run.adjust_perception = [features](perception::PerceptionOptions& p) { ApplyFeatureSetting(features, &p); };
  CameraTickHook hook(
      [&evaluator](const CameraTickView& obs) { ScoreCameraTick(*obs.stack, *obs.tick, *obs.left_truth, evaluator); });
  run.observers = {&hook};
  return RunOneOf(RunCourse(run), evaluator.scores());
}

}  // namespace lagr::tools
