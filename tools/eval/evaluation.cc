#include "tools/eval/evaluation.h"

#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "sim/render/render_scene.h"
#include "tools/course/course_runner.h"
#include "tools/common/config_error.h"

namespace lagr::tools {

using perception::PointLabel;
using perception::RangeState;
using perception::WindowClass;

void ScoreTally::Add(sim::TrueClass truth, WindowClass predicted) {
  ++points;
  if (predicted == WindowClass::kUnknown) {
    ++unknown;
  } else if (truth == sim::TrueClass::kGround) {
    if (predicted == WindowClass::kGround) ++correct; else ++obstacle_for_ground;
  } else {
    if (predicted == WindowClass::kObstacle) ++correct; else ++ground_for_obstacle;
  }
}

ScoreTally& ScoreTally::operator+=(const ScoreTally& o) {
  points += o.points;
  correct += o.correct;
  unknown += o.unknown;
  obstacle_for_ground += o.obstacle_for_ground;
  ground_for_obstacle += o.ground_for_obstacle;
  return *this;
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
                          const perception::RangeImage* range, const perception::ObstacleLabels* stereo_labels) {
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
  ++scores_.frames;
  scorable_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (IsScorable(truth, i)) scorable_.push_back(static_cast<uint32_t>(i));
  }
  const auto score = [&](uint32_t i) {
    ScorePixel(truth, i, static_cast<int>(i % truth.width), static_cast<int>(i / truth.width), classes, range,
               stereo_labels);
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

void Evaluator::ScorePixel(const sim::LabelImage& truth, std::size_t i, int u, int v,
                           const perception::WindowClassification& classes, const perception::RangeImage* range,
                           const perception::ObstacleLabels* stereo_labels) {
  const sim::TrueClass t = truth.true_class[i];
  const perception::WindowResult* window = classes.WindowAtPixel(u, v);
  const WindowClass predicted = window ? window->cls : WindowClass::kUnknown;
  // A pixel outside the window tiling has no near-range verdict either: beyond.
  const bool beyond = window ? window->beyond_stereo : true;
  scores_.all.Add(t, predicted);
  (beyond ? scores_.beyond_stereo : scores_.within_stereo).Add(t, predicted);
  // As in the paper's Table 6: only points the detector labelled (near range).
  if (range && stereo_labels && range->state[i] == RangeState::kNear &&
      stereo_labels->label[i] != PointLabel::kNone) {
    scores_.stereo_obstacle_detection.Add(t, ToWindowClass(stereo_labels->label[i]));
  }
}

nlohmann::json TallyToJson(const ScoreTally& t) {
  return {{"points", t.points},
          {"correct", t.correct},
          {"incorrect", t.incorrect()},
          {"percent_correct", t.percent_correct()},
          {"errors",
           {{"unknown", t.PercentOfErrors(t.unknown)},
            {"obstacle_for_ground", t.PercentOfErrors(t.obstacle_for_ground)},
            {"ground_for_obstacle", t.PercentOfErrors(t.ground_for_obstacle)}}}};
}

nlohmann::json ScoresToJson(const EvaluationScores& s) {
  return {{"all", TallyToJson(s.all)},
          {"within_stereo", TallyToJson(s.within_stereo)},
          {"beyond_stereo", TallyToJson(s.beyond_stereo)},
          {"stereo_obstacle_detection", TallyToJson(s.stereo_obstacle_detection)},
          {"frames", s.frames}};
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
  return md;
}

const char* ToString(FeatureSetting setting) {
  switch (setting) {
    case FeatureSetting::kAll: return "all";
    case FeatureSetting::kNoTexture: return "no-texture";
    case FeatureSetting::kNoColor: return "no-color";
    case FeatureSetting::kOnlyColor: return "only-color";
  }
  return "?";
}

FeatureSetting ParseFeatureSetting(const std::string& name) {
  for (FeatureSetting s : {FeatureSetting::kAll, FeatureSetting::kNoTexture, FeatureSetting::kNoColor,
                           FeatureSetting::kOnlyColor}) {
    if (name == ToString(s)) return s;
  }
  throw ConfigError(fmt::format("--features: '{}' is not one of all, no-texture, no-color, only-color", name));
}

void ApplyFeatureSetting(FeatureSetting setting, perception::FeatureWeights* w) {
  switch (setting) {
    case FeatureSetting::kAll: break;
    case FeatureSetting::kNoTexture: w->lbp = 0.0, w->contrast = 0.0; break;
    case FeatureSetting::kNoColor: w->rg = 0.0, w->gb = 0.0; break;
    case FeatureSetting::kOnlyColor: w->intensity = 0.0, w->lbp = 0.0, w->contrast = 0.0; break;
  }
}

CourseEvaluation EvaluateCourse(const CourseEvaluationOptions& options) {
  options.scoring.Validate();
  Evaluator evaluator(options.scoring);
  CourseRunOptions run;
  run.world = options.world;
  run.runs = 1;
  run.out_dir = options.out_dir;
  run.seed = options.course_seed;
  run.vehicle_yaml = options.vehicle_yaml;
  run.mode = onboard::LearnMode();  // the learner from an empty start: no memory file
  run.progress = options.progress;
  run.write_report = false;
  run.operator_views_per_run = 0;
  const FeatureSetting features = options.features;
  run.adjust_perception = [features](perception::PerceptionOptions& p) { ApplyFeatureSetting(features, &p.weights); };
  CameraTickHook hook([&evaluator](const CameraTickView& obs) {
    const auto& learner = obs.stack->learner();
    const auto& classes = learner.last_classifications();
    const auto& labels = learner.last_labels();
    const auto& ranges = obs.stack->last_ranges();
    const std::size_t pairs = obs.left_truth->size();
    if (classes.size() != pairs || labels.size() != pairs || ranges.size() != pairs) {
      throw std::logic_error(fmt::format("evaluation: {} truth views but {} classifications, {} label images, {} ranges",
                                         pairs, classes.size(), labels.size(), ranges.size()));
    }
    for (std::size_t k = 0; k < pairs; ++k) {
      evaluator.ScoreView((*obs.left_truth)[k].labels, classes[k], &ranges[k], &labels[k]);
    }
  });
  run.observers = {&hook};
  const CourseRunOutput out = RunCourse(run);
  CourseEvaluation result;
  result.scores = evaluator.scores();
  if (!out.results.runs.empty()) {
    result.reached_goal = out.results.runs.front().reached_goal;
    result.time_s = out.results.runs.front().time_s;
    result.wall_s = out.results.runs.front().wall_s;
  }
  return result;
}

}  // namespace lagr::tools
