#include "tools/eval/fixed_drive.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "tools/common/config_error.h"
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
}

namespace {

// The shadow stacks: built when the course starts, fed every input after the
// driving stack, scored after every camera tick beside it.
class ShadowScorer : public CourseObserver {
 public:
  ShadowScorer(const std::vector<LearnerVariant>& variants, const EvaluationOptions& scoring)
      : variants_(variants), drive_(scoring) {
    for (std::size_t k = 0; k < variants.size(); ++k) evaluators_.emplace_back(scoring);
  }

  bool wants_camera_truth() const override { return true; }

  void OnCourseStart(const CourseStartView& v) override {
    for (const LearnerVariant& variant : variants_) {
      onboard::OnboardConfig config = *v.config;
      variant.Apply(&config.perception);
      try {
        config.perception.Validate();
      } catch (const std::exception& e) {
        throw ConfigError(fmt::format("learner setting '{}': {}", variant.Label(), e.what()));
      }
      shadows_.push_back(std::make_unique<onboard::OnboardStack>(config, *v.task, *v.mode));
    }
  }

  void OnInput(int /*run*/, const RobotInput& input) override {
    for (auto& s : shadows_) s->Receive(input);
  }

  void OnCameraTick(const CameraTickView& v) override {
    ScoreCameraTick(*v.stack, *v.left_truth, drive_);
    for (std::size_t k = 0; k < shadows_.size(); ++k) ScoreCameraTick(*shadows_[k], *v.left_truth, evaluators_[k]);
  }

  const Evaluator& drive() const { return drive_; }
  const std::vector<Evaluator>& evaluators() const { return evaluators_; }

 private:
  const std::vector<LearnerVariant> variants_;
  Evaluator drive_;
  std::vector<Evaluator> evaluators_;
  std::vector<std::unique_ptr<onboard::OnboardStack>> shadows_;
};

}  // namespace

FixedDriveEvaluation EvaluateFixedDrive(const FixedDriveOptions& options) {
  options.Validate();
  ShadowScorer scorer(options.variants, options.scoring);
  CourseRunOptions run = EvaluationCourseRun(options.world, options.out_dir, options.course_seed,
                                             options.vehicle_yaml, options.progress);
  run.record = true;  // the drive, for `lagr replay`
  run.observers = {&scorer};
  const CourseRunOutput out = RunCourse(run);
  FixedDriveEvaluation result;
  result.drive = RunOneOf(out, scorer.drive().scores());
  for (const Evaluator& e : scorer.evaluators()) result.variants.push_back(e.scores());
  result.log_path = out.out_dir + "/robot_log.db";
  return result;
}

nlohmann::json FixedDriveToJson(const FixedDriveOptions& o, const FixedDriveEvaluation& e) {
  nlohmann::json variants = nlohmann::json::array();
  for (std::size_t k = 0; k < o.variants.size(); ++k) {
    const LearnerVariant& v = o.variants[k];
    nlohmann::json j = ScoresToJson(e.variants.at(k));
    j["label"] = v.Label();
    j["features"] = ToString(v.features);
    j["accept_threshold"] = v.accept_threshold ? nlohmann::json(*v.accept_threshold) : nlohmann::json(nullptr);
    variants.push_back(j);
  }
  return {{"world", o.world},
          {"fixed_drive", true},
          {"points_per_frame", o.scoring.all_pixels ? nlohmann::json("all") : nlohmann::json(o.scoring.points_per_frame)},
          {"seed", o.scoring.seed},
          {"reached_goal", e.drive.reached_goal},
          {"time_s", e.drive.time_s},
          {"log", e.log_path},
          {"drive", ScoresToJson(e.drive.scores)},
          {"variants", variants}};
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
  md += Table7Header();
  md += Table7Row("(the drive's own learner)", FeatureSetting::kAll, e.drive.scores);
  for (std::size_t k = 0; k < o.variants.size(); ++k) {
    md += Table7Row(o.variants[k].Label(), o.variants[k].features, e.variants.at(k));
  }
  md += "\n";
  md += SummaryTableMarkdown(e.drive.scores);
  return md;
}

}  // namespace lagr::tools
