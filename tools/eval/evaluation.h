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
//
// Beyond the paper, the truly OBSTACLE points within stereo range are also
// tallied by why they are OBSTACLE (the label image's TrueCause: a solid,
// brush, an obstacle material, a steep face, a drop), for the learner (its
// window within stereo) and for stereo detection alone, so that the recall
// of steep faces and drops, which look like the ground around them, can be
// read apart from that of fences and brush.
//
// Within stereo range the robot does not use the window classes: the learner
// sends its cells (§3.1 step 5) and the planner plans on the world model. So
// the same truly OBSTACLE points within stereo range are also tallied by the
// learner's cell value and by the world model's value at the point the pixel
// shows (its true depth, placed with the robot's own pose estimate, where the
// robot would map it with perfect range): OBSTACLE at an obstacle probability
// of 0.5 or more, unknown where the cell holds nothing.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "perception/learner/appearance_histograms.h"
#include "perception/obstacles/obstacle_detector.h"
#include "perception/learner/perception_options.h"
#include "perception/stereo/range_image.h"
#include "perception/learner/window_classifier.h"
#include "sim/render/renderer.h"
#include "tools/course/course_runner.h"
#include "vehicle/onboard/onboard_stack.h"

namespace lagr::tools {

// One table of the paper: points scored, right and wrong, and how wrong.
// Besides the paper's figures it counts the points of each true class and the
// correct ones among them, so that a learner can be told from one that calls
// everything GROUND: per-class recall, balanced accuracy and the trivial
// baselines (the paper's tables give none of these; its truth was mostly ground).
struct ScoreTally {
  int64_t points = 0;
  int64_t correct = 0;
  int64_t unknown = 0;              // no class where the truth has one
  int64_t obstacle_for_ground = 0;  // OBSTACLE where the truth is GROUND
  int64_t ground_for_obstacle = 0;  // GROUND where the truth is OBSTACLE
  int64_t ground_points = 0;        // points whose truth is GROUND
  int64_t obstacle_points = 0;      // points whose truth is OBSTACLE
  int64_t ground_correct = 0;       // GROUND where the truth is GROUND
  int64_t obstacle_correct = 0;     // OBSTACLE where the truth is OBSTACLE

  int64_t incorrect() const { return points - correct; }
  double percent_correct() const { return points > 0 ? 100.0 * correct / points : 0.0; }
  double percent_incorrect() const { return points > 0 ? 100.0 * incorrect() / points : 0.0; }
  // Share of the errors, in percent (0 when there are no errors).
  double PercentOfErrors(int64_t count) const { return incorrect() > 0 ? 100.0 * count / incorrect() : 0.0; }
  // Recall of a class in percent (an unknown counts as missed); nullopt
  // without a point of that class.
  std::optional<double> ground_recall() const;
  std::optional<double> obstacle_recall() const;
  // Mean of the two recalls, in percent; nullopt unless both classes occur
  // (a constant answer scores 50 % whatever the class balance).
  std::optional<double> balanced_accuracy() const;
  // Of the points called OBSTACLE, the share that are, in percent; nullopt
  // when none was.
  std::optional<double> obstacle_precision() const;
  // Percent correct of the trivial baselines: always GROUND, and always the
  // class most of the points have (ties: GROUND).
  double always_ground_percent() const { return points > 0 ? 100.0 * ground_points / points : 0.0; }
  double majority_percent() const;
  const char* majority_class() const { return obstacle_points > ground_points ? "OBSTACLE" : "GROUND"; }

  // Tallies one point: `predicted` against `truth` (kGround or kObstacle).
  void Add(sim::TrueClass truth, perception::WindowClass predicted);
  ScoreTally& operator+=(const ScoreTally& other);
};

// The truly OBSTACLE points within stereo range, one tally per TrueCause
// (indexed by its value; kGround stays empty unless a label image without
// causes is scored, whose points are left out).
using CauseTallies = std::array<ScoreTally, sim::kTrueCauseCount>;

struct EvaluationScores {
  ScoreTally all;
  ScoreTally within_stereo;
  ScoreTally beyond_stereo;
  ScoreTally stereo_obstacle_detection;  // the range labels alone, within near range
  CauseTallies within_stereo_by_cause;   // the learner's obstacle points within stereo, by cause
  CauseTallies stereo_detection_by_cause;  // stereo detection's obstacle points, by cause
  // The learner's obstacle points within stereo, by cause, as the robot holds
  // them: the learner's cell value (step 5) and the world model's, at the point.
  CauseTallies cells_by_cause;
  CauseTallies world_model_by_cause;
  int64_t frames = 0;                    // views scored
};

struct EvaluationOptions {
  int points_per_frame = 3;  // per stereo pair's left image; the paper's 3
  bool all_pixels = false;   // score every scorable pixel instead
  uint64_t seed = 1;

  void Validate() const;  // throws ConfigError naming the option
};

// What the robot holds at the points of a view, for the tallies by cause:
// the view's true depth (along the optical axis) and camera, with the
// learner's grid and the world model.
struct RobotMapsAtView {
  const ImageF32* true_depth_m = nullptr;
  PinholeIntrinsics intrinsics;
  const perception::TraversabilityLearner* learner = nullptr;
  const planner::WorldModel* world_model = nullptr;
};

class Evaluator {
 public:
  explicit Evaluator(const EvaluationOptions& options);

  // Scores one view: the true labels of a left image, the learner's window
  // classes for it, and (both or neither may be null) its stereo range and
  // obstacle labels. Throws std::invalid_argument on mismatched sizes.
  // With `maps` (and a range, for its camera pose), the truly OBSTACLE points
  // within stereo range are also scored by the cells and the world model.
  void ScoreView(const sim::LabelImage& truth, const perception::WindowClassification& classes,
                 const perception::RangeImage* range, const perception::ObstacleLabels* stereo_labels,
                 const RobotMapsAtView* maps = nullptr);

  const EvaluationScores& scores() const { return scores_; }

 private:
  void ScorePixel(const sim::LabelImage& truth, std::size_t i, int u, int v,
                  const perception::WindowClassification& classes, const perception::RangeImage* range,
                  const perception::ObstacleLabels* stereo_labels, const RobotMapsAtView* maps);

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
// ground_for_obstacle} in percent of the errors; per class {ground, obstacle}
// points, correct and recall; balanced_accuracy, obstacle_precision and
// baselines {always_ground, majority, majority_class} (null where undefined).
// ScoresToJson adds `within_stereo_share` (percent of the points) and
// `paper`: the paper's figures and the learner / stereo ratios.
// ScoresToJson also adds `obstacle_by_cause`: for each cause but ground
// ("solid", "vegetation", "material", "slope", "drop") {"within_stereo":
// {...}, "stereo_obstacle_detection": {...}}, each {points, correct,
// recall (or null), unknown, ground_for_obstacle} (CauseToJson), and the same
// for "learner_cells" and "world_model" (the robot's cells and map there).
nlohmann::json TallyToJson(const ScoreTally& tally);
nlohmann::json CauseToJson(const ScoreTally& tally);
nlohmann::json ScoresToJson(const EvaluationScores& scores);

// The paper's cumulative figures (§5, Tables 5 and 6) that `lagr eval` sets
// its own beside.
struct PaperFigures {
  static constexpr int64_t kLearnerPoints = 5701;  // Table 5
  static constexpr int64_t kLearnerCorrect = 4905;
  static constexpr int64_t kStereoPoints = 1663;   // Table 6
  static constexpr int64_t kStereoCorrect = 1512;
  static double learner_percent() { return 100.0 * kLearnerCorrect / kLearnerPoints; }  // 86.0
  static double stereo_percent() { return 100.0 * kStereoCorrect / kStereoPoints; }     // 90.9
  // "learning performs 95% optimally": the learner's share of stereo's score.
  static double learner_to_stereo() { return learner_percent() / stereo_percent(); }   // 0.946
  // "only about 30% of ground truth points could be classified" by stereo.
  static double stereo_share_percent() { return 100.0 * kStereoPoints / kLearnerPoints; }  // 29.2
};

// Learner percent correct over stereo detection's (both on their own points,
// as the paper's Table 5 over Table 6); nullopt without stereo points.
std::optional<double> LearnerToStereoRatio(const ScoreTally& learner, const ScoreTally& stereo);

// The paper's table layout (Tables 1-5, 6) for one tally, as Markdown, with
// the per-class table after it.
std::string TallyTableMarkdown(const std::string& title, const ScoreTally& tally);
// One row per tally: points, obstacle share, percent correct, per-class
// recall, balanced accuracy and the baselines, with the paper's figures (its
// Tables 5 and 6) and the learner / stereo ratio.
std::string SummaryTableMarkdown(const EvaluationScores& scores);
// Obstacle recall within stereo range by cause, one row per cause with
// points, for the learner and stereo detection alone.
std::string CauseTableMarkdown(const EvaluationScores& scores);
// The one-line summary `lagr eval` prints per setting.
std::string SummaryLine(const EvaluationScores& scores);

}  // namespace lagr::tools

// `lagr eval`: one run of a course in learn mode from an empty start, every
// camera tick scored. Feature settings of the paper's Table 7 map onto the
// Dist weights, with the vehicle file's texture: no-texture zeroes both
// textures' weights and contrast, no-color rg and gb, only-color intensity, the
// textures and contrast. Beyond the paper, all-multiscale and
// no-color-multiscale are all and no-color with `texture: lbp_riu2_multiscale`
// (the multi-scale texture the paper's §6 asks for).
namespace lagr::tools {

enum class FeatureSetting { kAll, kNoTexture, kNoColor, kOnlyColor, kAllMultiscale, kNoColorMultiscale };
// Every setting, in the order `--features ablation` scores them.
inline constexpr FeatureSetting kFeatureSettings[] = {FeatureSetting::kAll,        FeatureSetting::kNoTexture,
                                                      FeatureSetting::kNoColor,    FeatureSetting::kOnlyColor,
                                                      FeatureSetting::kAllMultiscale,
                                                      FeatureSetting::kNoColorMultiscale};
const char* ToString(FeatureSetting setting);
std::vector<std::string> FeatureSettingNames();  // ToString of kFeatureSettings
FeatureSetting ParseFeatureSetting(const std::string& name);  // throws ConfigError
void ApplyFeatureSetting(FeatureSetting setting, perception::PerceptionOptions* perception);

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

// The course an evaluation drives: run 1 only, in learn mode from an empty
// start, no report.
CourseRunOptions EvaluationCourseRun(const std::string& world, const std::string& out_dir,
                                     std::optional<uint64_t> course_seed, const std::string& vehicle_yaml,
                                     bool progress);
// `scores` with run 1's outcome from `out`.
CourseEvaluation RunOneOf(const CourseRunOutput& out, const EvaluationScores& scores);

// Scores what `stack` made of the camera tick it just processed (its
// learner's window classes and stereo labels, its cells and world model)
// against the tick's left-eye truth, one view per stereo pair. Throws
// std::logic_error when the counts of views differ.
void ScoreCameraTick(const onboard::OnboardStack& stack, const CameraTick& tick,
                     const std::vector<sim::RenderedView>& left_truth, Evaluator& evaluator);

// The paper's Table 7 figures (percent correct, Test 7 and Test 9) of a
// setting; `all` is Tables 3 and 4; none for the settings beyond the paper.
struct PaperTable7 {
  double test7 = 0.0;
  double test9 = 0.0;
};
std::optional<PaperTable7> PaperTable7Of(FeatureSetting setting);

// The feature ablation as Markdown, one row per setting (`label` names it,
// e.g. with its threshold): points, percent correct overall, within and
// beyond stereo, balanced accuracy and obstacle recall overall and beyond
// stereo, the error split, and the paper's figures for the setting.
std::string Table7Header();
std::string Table7Row(const std::string& label, FeatureSetting setting, const EvaluationScores& scores);

}  // namespace lagr::tools
