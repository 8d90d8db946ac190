// Evaluation against true labels (§5 of Shneier et al.): what the paper needed
// people for, the simulator knows per pixel.
//
// Per frame and stereo pair, `points_per_frame` pixels of the left image are
// drawn (seeded std::mt19937_64; the paper labelled 3 random points a frame),
// among the scorable ones only: sky pixels and pixels whose truth is NONE are
// never scored (as in the paper), so a frame gives N points whenever it has N
// scorable pixels. `all_pixels` scores every scorable pixel instead.
//
// Each point compares the learner's class (the §3.2 window class covering the
// pixel, WindowClassification::ClassAtPixel) with the truth and is tallied in
// `all` and in `within_stereo` or `beyond_stereo` (the window's own
// beyond_stereo flag, the same one the learner uses to send kLearnedFar). The
// same points, where the pixel has near stereo range (RangeState::kNear) and
// a GROUND/OBSTACLE label, also score stereo obstacle detection alone (§3.1
// opening, the paper's Table 6, which counts "the subset of points that had
// labels from both the human and the program").
//
// Errors are split as in the paper's tables: Unknown (no class), Obstacle
// instead of Ground, Ground instead of Obstacle, reported as percentages of
// the errors.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "perception/learner/appearance_histograms.h"
#include "perception/obstacles/obstacle_detector.h"
#include "perception/learner/perception_options.h"
#include "perception/stereo/range_image.h"
#include "perception/learner/window_classifier.h"
#include "sim/render/renderer.h"

namespace lagr::tools {

// One table of the paper: points scored, right and wrong, and how wrong.
struct ScoreTally {
  int64_t points = 0;
  int64_t correct = 0;
  int64_t unknown = 0;              // no class where the truth has one
  int64_t obstacle_for_ground = 0;  // OBSTACLE where the truth is GROUND
  int64_t ground_for_obstacle = 0;  // GROUND where the truth is OBSTACLE

  int64_t incorrect() const { return points - correct; }
  double percent_correct() const { return points > 0 ? 100.0 * correct / points : 0.0; }
  double percent_incorrect() const { return points > 0 ? 100.0 * incorrect() / points : 0.0; }
  // Share of the errors, in percent (0 when there are no errors).
  double PercentOfErrors(int64_t count) const { return incorrect() > 0 ? 100.0 * count / incorrect() : 0.0; }

  // Tallies one point: `predicted` against `truth` (kGround or kObstacle).
  void Add(sim::TrueClass truth, perception::WindowClass predicted);
  ScoreTally& operator+=(const ScoreTally& other);
};

struct EvaluationScores {
  ScoreTally all;
  ScoreTally within_stereo;
  ScoreTally beyond_stereo;
  ScoreTally stereo_obstacle_detection;  // the range labels alone, within near range
  int64_t frames = 0;                    // views scored
};

struct EvaluationOptions {
  int points_per_frame = 3;  // per stereo pair's left image; the paper's 3
  bool all_pixels = false;   // score every scorable pixel instead
  uint64_t seed = 1;

  void Validate() const;  // throws ConfigError naming the option
};

class Evaluator {
 public:
  explicit Evaluator(const EvaluationOptions& options);

  // Scores one view: the true labels of a left image, the learner's window
  // classes for it, and (both or neither may be null) its stereo range and
  // obstacle labels. Throws std::invalid_argument on mismatched sizes.
  void ScoreView(const sim::LabelImage& truth, const perception::WindowClassification& classes,
                 const perception::RangeImage* range, const perception::ObstacleLabels* stereo_labels);

  const EvaluationScores& scores() const { return scores_; }

 private:
  void ScorePixel(const sim::LabelImage& truth, std::size_t i, int u, int v,
                  const perception::WindowClassification& classes, const perception::RangeImage* range,
                  const perception::ObstacleLabels* stereo_labels);

  const EvaluationOptions options_;
  std::mt19937_64 rng_;
  EvaluationScores scores_;
  std::vector<uint32_t> scorable_;  // scratch: scorable pixel indices of the current view
};

// Whether the truth at pixel index i is scored (not sky, not NONE).
bool IsScorable(const sim::LabelImage& truth, std::size_t i);

// The stereo label as a class (no label = unknown).
perception::WindowClass ToWindowClass(perception::PointLabel label);

// eval.json: {"all": {...}, "within_stereo": ..., "beyond_stereo": ...,
// "stereo_obstacle_detection": ...}, each with points, correct, incorrect,
// percent_correct and errors {unknown, obstacle_for_ground,
// ground_for_obstacle} in percent of the errors.
nlohmann::json TallyToJson(const ScoreTally& tally);
nlohmann::json ScoresToJson(const EvaluationScores& scores);

// The paper's table layout (Tables 1-5, 6) for one tally, as Markdown.
std::string TallyTableMarkdown(const std::string& title, const ScoreTally& tally);

}  // namespace lagr::tools

// `lagr eval`: one run of a course in learn mode from an empty start, every
// camera tick scored. Feature settings of the paper's Table 7 map onto the
// Dist weights: no-texture zeroes lbp and contrast, no-color rg and gb,
// only-color intensity, lbp and contrast.
namespace lagr::tools {

enum class FeatureSetting { kAll, kNoTexture, kNoColor, kOnlyColor };
const char* ToString(FeatureSetting setting);
FeatureSetting ParseFeatureSetting(const std::string& name);  // throws ConfigError
void ApplyFeatureSetting(FeatureSetting setting, perception::FeatureWeights* weights);

struct CourseEvaluationOptions {
  std::string world = "field";  // a path, or a name in worlds/
  std::string out_dir;          // the course's own results go here too
  FeatureSetting features = FeatureSetting::kAll;
  EvaluationOptions scoring;
  std::optional<uint64_t> course_seed;  // default: the world's course.seed
  std::string vehicle_yaml;             // default: vehicle/lagr.yaml (its perception: keys)
  bool progress = false;
};

struct CourseEvaluation {
  EvaluationScores scores;
  bool reached_goal = false;
  double time_s = 0.0;  // simulated
  double wall_s = 0.0;
};

CourseEvaluation EvaluateCourse(const CourseEvaluationOptions& options);

}  // namespace lagr::tools
