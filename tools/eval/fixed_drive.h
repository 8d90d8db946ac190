// Fixed-drive evaluation (§5 of Shneier et al., Table 7): the course is driven
// once, by the learner with the vehicle file's settings, and every learner
// setting to compare (a feature setting of Table 7, an accept threshold) is
// scored on the frames of that one drive, so the differences between the
// settings are theirs alone and not those of the routes each would have
// driven. The paper did the same by playing its logs back through the learner.
//
// How: each setting is a shadow onboard stack, built from the course's task
// and configuration with only its perception options changed, fed the
// driving stack's input stream message by message (the same camera images,
// navigation readings and ticks a replay of the drive's log would give it);
// its commands are dropped. After each camera tick every shadow's window
// classes are scored against the same left-eye truth of that tick, with the
// same seeded pixel draw, so all settings score the same points. The drive
// itself is recorded (robot_log.db, `lagr replay` checks it).
//
// Light variants (`--light-variants`, tools/course/light_variant.h): every
// camera tick of the drive is also rendered under each variant's light at the
// same true camera poses (CourseSimulation; the true labels are checked to be
// the same), and each variant has its own shadow stacks, one per learner
// setting, fed the drive's stream with that light's images in place of the
// drive's (the same navigation readings, the same ticks), scored against the
// same truth with the same draw. The drive itself stays under the world's light.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tools/course/light_variant.h"
#include "tools/eval/evaluation.h"

namespace lagr::tools {

// One learner setting to score.
struct LearnerVariant {
  FeatureSetting features = FeatureSetting::kAll;
  std::optional<double> accept_threshold;  // default: the vehicle file's

  std::string Label() const;  // "all", "no-color, accept 0.25"
  // The variant's learner options from the drive's.
  void Apply(perception::PerceptionOptions* perception) const;
};

// Every feature setting times every threshold (none: the vehicle file's).
std::vector<LearnerVariant> VariantGrid(const std::vector<FeatureSetting>& features,
                                        const std::vector<double>& accept_thresholds);

struct FixedDriveOptions {
  std::string world = "field";
  std::string out_dir;        // the drive's results.json and robot_log.db
  std::vector<LearnerVariant> variants;
  std::vector<LightVariant> lights;  // none: the drive's images only
  EvaluationOptions scoring;
  std::optional<uint64_t> course_seed;
  std::string vehicle_yaml;
  bool progress = false;

  void Validate() const;  // throws ConfigError
};

struct FixedDriveEvaluation {
  CourseEvaluation drive;                  // the drive, and its learner's own scores
  std::vector<EvaluationScores> variants;  // per FixedDriveOptions::variants
  // Per FixedDriveOptions::lights, per FixedDriveOptions::variants.
  std::vector<std::vector<EvaluationScores>> light_variants;
  sim::Lighting drive_lighting;            // the drive's (run 1's) light
  std::string log_path;
};

FixedDriveEvaluation EvaluateFixedDrive(const FixedDriveOptions& options);

// eval.json of a fixed drive: the drive's scores and per variant its label,
// features, threshold and scores; and the Table 7 layout as Markdown. With
// light variants every entry of `variants` also has `light` ("drive": the
// drive's own images; else the light variant's name), `lights` gives each
// variant's lighting, and the Markdown has one Table 7 block per light.
nlohmann::json FixedDriveToJson(const FixedDriveOptions& options, const FixedDriveEvaluation& e);
std::string FixedDriveMarkdown(const FixedDriveOptions& options, const FixedDriveEvaluation& e);

}  // namespace lagr::tools
