#include "tools/eval/fixed_drive.h"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <variant>

#include <fmt/format.h>

#include "tools/common/config_error.h"
#include "tools/course/course_results.h"
#include "tools/course/course_runner.h"

namespace lagr::tools {

std::string LearnerVariant::Label() const {
  return accept_threshold ? fmt::format("{}, accept {}", ToString(features), *accept_threshold)
                          : std::string(ToString(features));
}

void LearnerVariant::Apply(perception::PerceptionOptions* p) const {
  ApplyFeatureSetting(features, p);
  if (accept_threshold) p->accept_threshold = *accept_threshold;
}

std::vector<LearnerVariant> VariantGrid(const std::vector<FeatureSetting>& features,
                                        const std::vector<double>& accept_thresholds) {
  std::vector<LearnerVariant> out;
  for (FeatureSetting f : features) {
    if (accept_thresholds.empty()) {
      out.push_back({f, std::nullopt});
    } else {
      for (double t : accept_thresholds) out.push_back({f, t});
    }
  }
  return out;
}

void FixedDriveOptions::Validate() const {
  scoring.Validate();
  if (variants.empty()) throw ConfigError("fixed drive: no learner setting to score");
  for (const LearnerVariant& v : variants) {
    if (v.accept_threshold && !(std::isfinite(*v.accept_threshold) && *v.accept_threshold > 0.0)) {
      throw ConfigError(fmt::format("--thresholds: {} is not a positive accept threshold", *v.accept_threshold));
    }
  }
  for (std::size_t l = 0; l < lights.size(); ++l) {
    for (std::size_t m = 0; m < l; ++m) {
      if (lights[m].name == lights[l].name) {
        throw ConfigError(fmt::format("--light-variants: '{}' given twice", lights[l].name));
      }
    }
  }
}

namespace {

// The shadow stacks, one set per light (set 0: the drive's own images; set
// 1 + l: light variant l), one stack per learner setting in each: built when
// the course starts, fed every input after the driving stack (a light's sets
// get its rendering of each camera tick instead of the drive's), scored after
// every camera tick beside it.
class ShadowScorer : public CourseObserver {
 public:
  ShadowScorer(const std::vector<LearnerVariant>& variants, std::size_t lights, const EvaluationOptions& scoring)
      : variants_(variants), drive_(scoring), sets_(1 + lights) {
    for (ShadowSet& set : sets_) {
      for (std::size_t k = 0; k < variants.size(); ++k) set.evaluators.emplace_back(scoring);
    }
  }

  bool wants_camera_truth() const override { return true; }

  void OnCourseStart(const CourseStartView& v) override {
    for (ShadowSet& set : sets_) {
      for (const LearnerVariant& variant : variants_) {
        onboard::OnboardConfig config = *v.config;
        variant.Apply(&config.perception);
        try {
          config.perception.Validate();
        } catch (const std::exception& e) {
          throw ConfigError(fmt::format("learner setting '{}': {}", variant.Label(), e.what()));
        }
        set.stacks.push_back(std::make_unique<onboard::OnboardStack>(config, *v.task, *v.mode));
      }
    }
  }

  void OnInput(int /*run*/, const RobotInput& input) override {
    const bool camera = std::holds_alternative<CameraTick>(input);
    for (std::size_t l = 0; l < sets_.size(); ++l) {
      if (l > 0 && camera) continue;  // fed the light's own rendering in OnCameraTick, next
      for (auto& s : sets_[l].stacks) s->Receive(input);
    }
  }

  void OnCameraTick(const CameraTickView& v) override {
    ScoreCameraTick(*v.stack, *v.tick, *v.left_truth, drive_);
    const std::size_t lights = sets_.size() - 1;
    if (lights > 0 && (!v.light_ticks || v.light_ticks->size() != lights)) {
      throw std::logic_error(fmt::format("fixed drive: {} light variants but {} renderings of the tick", lights,
                                         v.light_ticks ? v.light_ticks->size() : 0));
    }
    for (std::size_t l = 0; l < sets_.size(); ++l) {
      ShadowSet& set = sets_[l];
      if (l > 0) {
        const CameraTick& tick = v.light_ticks->at(l - 1);
        if (tick.t_s != v.tick->t_s || tick.frames.size() != v.tick->frames.size()) {
          throw std::logic_error("fixed drive: a light variant's tick is not the drive's");
        }
        const RobotInput input(tick);
        for (auto& s : set.stacks) s->Receive(input);
      }
      for (std::size_t k = 0; k < set.stacks.size(); ++k) {
        ScoreCameraTick(*set.stacks[k], *v.tick, *v.left_truth, set.evaluators[k]);
      }
    }
  }

  const Evaluator& drive() const { return drive_; }
  // Per learner setting, the scores of light set `set` (0: the drive's images).
  std::vector<EvaluationScores> Scores(std::size_t set) const {
    std::vector<EvaluationScores> out;
    for (const Evaluator& e : sets_.at(set).evaluators) out.push_back(e.scores());
    return out;
  }

 private:
  struct ShadowSet {
    std::vector<Evaluator> evaluators;
    std::vector<std::unique_ptr<onboard::OnboardStack>> stacks;
  };
  const std::vector<LearnerVariant> variants_;
  Evaluator drive_;
  std::vector<ShadowSet> sets_;
};

}  // namespace

FixedDriveEvaluation EvaluateFixedDrive(const FixedDriveOptions& options) {
  options.Validate();
  ShadowScorer scorer(options.variants, options.lights.size(), options.scoring);
  CourseRunOptions run = EvaluationCourseRun(options.world, options.out_dir, options.course_seed,
                                             options.vehicle_yaml, options.progress);
  run.record = true;  // the drive, for `lagr replay`
  run.observers = {&scorer};
  run.light_variants = options.lights;
  const CourseRunOutput out = RunCourse(run);
  FixedDriveEvaluation result;
  result.drive = RunOneOf(out, scorer.drive().scores());
  result.variants = scorer.Scores(0);
  for (std::size_t l = 0; l < options.lights.size(); ++l) result.light_variants.push_back(scorer.Scores(1 + l));
  if (!out.results.runs.empty()) result.drive_lighting = out.results.runs.front().lighting;
  result.log_path = out.out_dir + "/robot_log.db";
  return result;
}

nlohmann::json FixedDriveToJson(const FixedDriveOptions& o, const FixedDriveEvaluation& e) {
  const bool with_lights = !o.lights.empty();
  nlohmann::json variants = nlohmann::json::array();
  const auto add = [&](const std::string& light, const std::vector<EvaluationScores>& scores) {
    for (std::size_t k = 0; k < o.variants.size(); ++k) {
      const LearnerVariant& v = o.variants[k];
      nlohmann::json j = ScoresToJson(scores.at(k));
      j["label"] = v.Label();
      j["features"] = ToString(v.features);
      j["accept_threshold"] = v.accept_threshold ? nlohmann::json(*v.accept_threshold) : nlohmann::json(nullptr);
      if (with_lights) j["light"] = light;
      variants.push_back(j);
    }
  };
  add("drive", e.variants);
  for (std::size_t l = 0; l < o.lights.size(); ++l) add(o.lights[l].name, e.light_variants.at(l));
  nlohmann::json out = {{"world", o.world},
          {"fixed_drive", true},
          {"points_per_frame", o.scoring.all_pixels ? nlohmann::json("all") : nlohmann::json(o.scoring.points_per_frame)},
          {"seed", o.scoring.seed},
          {"reached_goal", e.drive.reached_goal},
          {"time_s", e.drive.time_s},
          {"log", e.log_path},
          {"drive", ScoresToJson(e.drive.scores)},
          {"variants", variants}};
  if (with_lights) {
    nlohmann::json lights = nlohmann::json::array();
    lights.push_back({{"name", "drive"}, {"lighting", ToJson(e.drive_lighting)}});
    for (const LightVariant& l : o.lights) {
      lights.push_back({{"name", l.name}, {"lighting", ToJson(l.Apply(e.drive_lighting))}});
    }
    out["lights"] = lights;
  }
  return out;
}

std::string FixedDriveMarkdown(const FixedDriveOptions& o, const FixedDriveEvaluation& e) {
  std::string md = fmt::format("# Fixed-drive ablation (cf. Table 7): {}\n\n", o.world);
  md += fmt::format(
      "One drive in learn mode from an empty start, by the vehicle file's learner ({} views scored; reached goal {}, "
      "{:.1f} s simulated; log {}). Every setting below learned and classified on the frames of that drive, from "
      "an empty start, and was scored on the same points ({}), so their differences are the settings' alone.\n\n",
      e.drive.scores.frames, e.drive.reached_goal ? "yes" : "no", e.drive.time_s, e.log_path,
      o.scoring.all_pixels ? std::string("every scorable pixel")
                           : fmt::format("{} random scorable pixel(s) per left image and frame, seed {}",
                                         o.scoring.points_per_frame, o.scoring.seed));
  if (!o.lights.empty()) {
    md += fmt::format("## Light: drive (the drive's own images: {})\n\n", Describe(e.drive_lighting));
  }
  md += Table7Header();
  md += Table7Row("(the drive's own learner)", FeatureSetting::kAll, e.drive.scores);
  for (std::size_t k = 0; k < o.variants.size(); ++k) {
    md += Table7Row(o.variants[k].Label(), o.variants[k].features, e.variants.at(k));
  }
  md += "\n";
  for (std::size_t l = 0; l < o.lights.size(); ++l) {
    md += fmt::format("## Light: {} ({})\n\n", o.lights[l].name, Describe(o.lights[l].Apply(e.drive_lighting)));
    md += fmt::format("The same drive's camera ticks rendered again under this light at the same true camera poses "
                      "(the drive's light: {}); each setting learned and classified on those images with the drive's "
                      "navigation readings, scored on the same points.\n\n",
                      Describe(e.drive_lighting));
    md += Table7Header();
    for (std::size_t k = 0; k < o.variants.size(); ++k) {
      md += Table7Row(o.variants[k].Label(), o.variants[k].features, e.light_variants.at(l).at(k));
    }
    md += "\n";
  }
  md += SummaryTableMarkdown(e.drive.scores);
  md += CauseTableMarkdown(e.drive.scores);
  return md;
}

}  // namespace lagr::tools
