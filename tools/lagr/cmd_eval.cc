// `lagr eval WORLD --out DIR [--points-per-frame N|all] [--features SETTING|ablation]
//             [--seed N] [--vehicle FILE] [--fixed-drive [--thresholds T1,T2,...]
//             [--light-variants LIST]]`
// Evaluation against true labels (§5): the course driven once by the learner
// from an empty start, N random scorable pixels of every left image compared
// with the truth (tools/eval/evaluation.h). Writes DIR/eval.json and DIR/eval.md
// (the paper's Tables 1-6; with --features ablation every setting, each in
// DIR/<setting>/, and Table 7). With --fixed-drive the course is driven once
// and every setting scored on its frames (tools/eval/fixed_drive.h), also
// under other lights with --light-variants (tools/course/light_variant.h).
#include <chrono>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "tools/lagr/command_registry.h"
#include "tools/eval/evaluation.h"
#include "tools/eval/fixed_drive.h"
#include "tools/common/atomic_file.h"
#include "tools/common/config_error.h"

namespace lagr::tools {
namespace {


std::string ScoringNote(const EvaluationOptions& o) {
  return o.all_pixels ? std::string("every scorable pixel of each left image")
                      : fmt::format("{} random scorable pixel(s) of each left image per frame (seed {})",
                                    o.points_per_frame, o.seed);
}

std::string TablesMarkdown(const std::string& world, FeatureSetting features, const EvaluationOptions& scoring,
                           const CourseEvaluation& e) {
  const EvaluationScores& s = e.scores;
  std::string md = fmt::format("# Evaluation against true labels: {} (features: {})\n\n", world, ToString(features));
  md += fmt::format(
      "One run in learn mode from an empty start; {} views scored; {}. Sky and pixels whose truth is NONE are not "
      "scored. Run: reached goal {}, {:.1f} s simulated.\n\n",
      s.frames, ScoringNote(scoring), e.reached_goal ? "yes" : "no", e.time_s);
  md += TallyTableMarkdown("Learned classification, all points (cf. Tables 1-5)", s.all);
  md += TallyTableMarkdown("Learned classification within stereo range", s.within_stereo);
  md += TallyTableMarkdown("Learned classification beyond stereo range", s.beyond_stereo);
  md += TallyTableMarkdown("Stereo obstacle detection alone, within its range (cf. Table 6)",
                           s.stereo_obstacle_detection);
  md += SummaryTableMarkdown(s);
  md += CauseTableMarkdown(s);
  return md;
}

void WriteOne(const std::string& dir, const std::string& world, FeatureSetting features,
              const EvaluationOptions& scoring, const CourseEvaluation& e) {
  nlohmann::json j = ScoresToJson(e.scores);
  j["world"] = world;
  j["features"] = ToString(features);
  j["points_per_frame"] = scoring.all_pixels ? nlohmann::json("all") : nlohmann::json(scoring.points_per_frame);
  j["seed"] = scoring.seed;
  j["reached_goal"] = e.reached_goal;
  j["time_s"] = e.time_s;
  WriteFileAtomically(dir + "/eval.json", j.dump(2) + "\n");
  WriteFileAtomically(dir + "/eval.md", TablesMarkdown(world, features, scoring, e));
}

CommandRun SetUpEval(CLI::App& app) {
  struct Args {
    std::string world;
    std::string out;
    std::string points = "3";
    std::string features = "all";
    uint64_t seed = 1;
    std::string vehicle;
    bool quiet = false;
    bool fixed_drive = false;
    std::vector<double> thresholds;
    std::string light_variants;
  };
  auto args = std::make_shared<Args>();
  app.add_option("world", args->world, "World file or name in worlds/")->required();
  app.add_option("--out", args->out, "Output folder for eval.json and eval.md")->required();
  app.add_option("--points-per-frame", args->points, "Random pixels scored per left image and frame, or 'all' (default 3)");
  const std::vector<std::string> feature_names = FeatureSettingNames();
  std::vector<std::string> feature_choices = feature_names;
  feature_choices.emplace_back("ablation");
  app.add_option("--features", args->features,
                 fmt::format("{}, or ablation (all of them: Table 7)", fmt::join(feature_names, ", ")))
      ->check(CLI::IsMember(feature_choices));
  app.add_option("--seed", args->seed, "Seed of the pixel sampling (default 1)");
  app.add_option("--vehicle", args->vehicle, "Vehicle file (default vehicle/lagr.yaml): the learner's perception: keys");
  app.add_flag("--quiet", args->quiet, "No progress lines");
  auto* fixed = app.add_flag("--fixed-drive", args->fixed_drive,
                             "Drive once (the vehicle file's learner, recorded) and score every --features setting "
                             "(and --thresholds) on that drive's frames: Table 7 without route differences");
  app.add_option("--thresholds", args->thresholds,
                 "With --fixed-drive: accept thresholds to score each setting with, e.g. 0.25,0.35,0.45 "
                 "(default: the vehicle file's)")
      ->delimiter(',')
      ->needs(fixed);
  app.add_option("--light-variants", args->light_variants,
                 "With --fixed-drive: also render every camera tick under these lights and score each setting on "
                 "those images, e.g. world,shadows,overcast (terms: world; shadows, no-shadows, overcast, "
                 "overcast=X, AZ/EL joined by '+'; docs/evaluation.md)")
      ->needs(fixed);
  return [args]() {
    EvaluationOptions scoring;
    scoring.seed = args->seed;
    if (args->points == "all") {
      scoring.all_pixels = true;
    } else {
      try {
        std::size_t used = 0;
        scoring.points_per_frame = std::stoi(args->points, &used);
        if (used != args->points.size()) throw std::invalid_argument(args->points);
      } catch (const std::exception&) {
        throw ConfigError(fmt::format("--points-per-frame: '{}' is not a count or 'all'", args->points));
      }
    }
    scoring.Validate();
    const std::vector<LightVariant> lights =
        args->light_variants.empty() ? std::vector<LightVariant>{} : ParseLightVariants(args->light_variants);
    std::vector<FeatureSetting> settings;
    const bool ablation = args->features == "ablation";
    if (ablation) {
      settings.assign(std::begin(kFeatureSettings), std::end(kFeatureSettings));
    } else {
      settings = {ParseFeatureSetting(args->features)};
    }
    CreateOutputDirectory(args->out);
    if (args->fixed_drive) {
      FixedDriveOptions o;
      o.world = args->world;
      o.out_dir = args->out;
      o.variants = VariantGrid(settings, args->thresholds);
      o.lights = lights;
      o.scoring = scoring;
      o.vehicle_yaml = args->vehicle;
      o.progress = !args->quiet;
      const FixedDriveEvaluation e = EvaluateFixedDrive(o);
      fmt::print("{} drive (reached goal {}, {:.1f} s): {}\n", args->world, e.drive.reached_goal ? "yes" : "no",
                 e.drive.time_s, SummaryLine(e.drive.scores));
      for (std::size_t k = 0; k < o.variants.size(); ++k) {
        fmt::print("{} ({}): {}\n", args->world, o.variants[k].Label(), SummaryLine(e.variants[k]));
      }
      for (std::size_t l = 0; l < o.lights.size(); ++l) {
        for (std::size_t k = 0; k < o.variants.size(); ++k) {
          fmt::print("{} ({}, light {}): {}\n", args->world, o.variants[k].Label(), o.lights[l].name,
                     SummaryLine(e.light_variants[l][k]));
        }
      }
      if (!o.lights.empty()) fmt::print("drive with every light's renders and stacks: wall {:.0f} s\n", e.drive.wall_s);
      WriteFileAtomically(args->out + "/eval.json", FixedDriveToJson(o, e).dump(2) + "\n");
      WriteFileAtomically(args->out + "/eval.md", FixedDriveMarkdown(o, e));
      fmt::print("wrote {0}/eval.json, {0}/eval.md; the drive: {1}\n", args->out, e.log_path);
      return 0;
    }
    std::string table7 = "# Feature ablation (cf. Table 7; each setting its own drive)\n\n" + Table7Header();
    nlohmann::json ablation_json;
    for (FeatureSetting f : settings) {
      CourseEvaluationOptions o;
      o.world = args->world;
      o.out_dir = ablation ? args->out + "/" + ToString(f) : args->out;
      CreateOutputDirectory(o.out_dir);
      o.features = f;
      o.vehicle_yaml = args->vehicle;
      o.scoring = scoring;
      o.progress = !args->quiet;
      const CourseEvaluation e = EvaluateCourse(o);
      WriteOne(o.out_dir, args->world, f, scoring, e);
      const EvaluationScores& s = e.scores;
      fmt::print("{} ({}): {}; wall {:.0f} s\n", args->world, ToString(f), SummaryLine(s), e.wall_s);
      table7 += Table7Row(ToString(f), f, s);
      ablation_json[ToString(f)] = ScoresToJson(s);
    }
    if (ablation) {
      // The top-level eval.json is the all-features run; the ablation beside it.
      WriteFileAtomically(args->out + "/eval.json", ReadFileToString(args->out + "/all/eval.json"));
      std::string md = ReadFileToString(args->out + "/all/eval.md");
      WriteFileAtomically(args->out + "/eval.md", md + "\n" + table7);
      WriteFileAtomically(args->out + "/ablation.json", ablation_json.dump(2) + "\n");
    }
    fmt::print("wrote {0}/eval.json, {0}/eval.md\n", args->out);
    return 0;
  };
}

const bool kRegistered =
    RegisterCommand({"eval", "Score the learner against the true labels along a course (paper §5)", &SetUpEval});

}  // namespace
}  // namespace lagr::tools
