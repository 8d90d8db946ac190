// ModelLibrary: the learned appearance models and their traversability
// (§3.1 steps 3, 4 and 6, and the two refinements that close §3.1).
//
// AddCandidate() takes a cell that has become a model candidate (the caller
// applies the 510-point and 95 % rules) with its traversability type:
//   - no models yet: the cell is copied into the first model;
//   - else Dist(c, m) to every prime model; the best same-type model under
//     merge_threshold absorbs the cell (merging sums counts, so histograms are
//     point-weighted and contrast averaged by the same weights); a model with
//     model_freeze_points or more is frozen and absorbs nothing, though the
//     cell still links to it;
//   - else, if an opposite-type model is under the threshold, the cell goes to
//     that model's shadow (founding it if needed). A shadow takes no part in
//     matching; once more points have been associated with it than with its
//     prime it replaces the prime, and every cell linked to the prime now gets
//     the shadow's traversability;
//   - else the cell founds a new model; past model_limit prime models, the two
//     most similar (same type preferred) are merged.
// Sweep() (step 6) merges, most similar first, every pair of same-type prime
// models whose Dist is under merge_threshold.
// Models are named by stable integer ids. A merged-away or replaced model's id
// forwards to its survivor (Resolve), so cells keep plain ids.
// Traversability is an obstacle probability: (numOBSTACLE + experience_obstacle)
// / (all points + all experience); 0.5 with no evidence.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "perception/learner/appearance_histograms.h"
#include "perception/learner/perception_options.h"

namespace lagr {
class ByteWriter;
class ByteReader;
}  // namespace lagr

namespace lagr::perception {

struct Model {
  int id = -1;
  AppearanceHistograms appearance;  // frozen at model_freeze_points
  NormalizedAppearance normalized;  // cache of Normalize(appearance)
  uint64_t associated_points = 0;   // of every cell matched to it (never frozen)
  double experience_ground = 0.0;   // drive-over evidence, in points (step 4)
  double experience_obstacle = 0.0; // bumper, slip and strain evidence, in points
  bool shadow = false;
  int prime_id = -1;   // for a shadow: its prime
  int shadow_id = -1;  // for a prime: its shadow, if any

  double ObstacleProbability() const;
  // The vehicle's own experience of this model says obstacle: more bumper,
  // stall and strain evidence than drive-over evidence.
  bool ExperienceSaysObstacle() const { return experience_obstacle > experience_ground; }
};

class ModelLibrary {
 public:
  enum class Outcome : uint8_t {
    kFirstModel,     // copied into the first model
    kMerged,         // absorbed by a same-type model
    kLinkedFrozen,   // matched a frozen model: linked, not absorbed
    kNewModel,       // founded a new model (possibly merged away at once by the limit)
    kNewShadow,      // founded a shadow of an opposite-type model
    kMergedShadow,   // absorbed by an existing shadow
    kPromotedShadow, // ... which then replaced its prime
  };
  struct MatchResult {
    Outcome outcome;
    int model_id;  // the model the cell now links to (already Resolve()d)
    double dist;   // Dist to the matched model (0 for a founded one)
  };
  struct BestMatch {
    int model_id;
    double dist;
  };

  explicit ModelLibrary(const PerceptionOptions& options) : options_(options), weights_(MatchWeights(options)) {}

  MatchResult AddCandidate(const AppearanceHistograms& cell, bool traversable);

  // The closest prime model (any type) with Dist under `threshold` (§3.2).
  std::optional<BestMatch> FindBestMatch(const NormalizedAppearance& a, double threshold) const;

  // Step 6. Returns the number of merges.
  int Sweep();

  // Step 4 experience, added to the model `id` resolves to (no-op for -1).
  void AddExperience(int id, double ground_points, double obstacle_points);

  // Follows merge/replacement forwarding; -1 for -1 or an unknown id.
  int Resolve(int id) const;
  const Model* Find(int id) const;  // after Resolve; nullptr if none
  double ObstacleProbability(int id) const;  // of the resolved model; 0.5 if none
  bool IsTraversable(double obstacle_probability) const {
    return obstacle_probability < options_.traversable_below;
  }

  // Probes that paid off: the models whose appearance labels say obstacle
  // (stereo called them obstacles) and whose drive-over evidence has made them
  // traversable, against their labels, without felt obstacle evidence
  // outweighing it. Walks the library.
  int CountPassableObstacleModels() const;

  const std::vector<Model>& models() const { return models_; }  // primes and shadows
  int prime_count() const;
  int next_id() const { return static_cast<int>(forward_.size()); }

  // The riu2 histograms are written only with that texture: Load reads with
  // this library's options.texture (the learner state records it).
  void Save(ByteWriter& w) const;
  // Throws ConfigError on inconsistent data, std::out_of_range when truncated;
  // this library is unchanged then.
  void Load(ByteReader& r);
  // Exchanges the learned state (not the options) with `other`.
  void swap(ModelLibrary& other) noexcept;

 private:
  int Create(const AppearanceHistograms& a, bool shadow, int prime_id);
  Model* Mutable(int id);
  void Absorb(Model& m, const AppearanceHistograms& cell);
  // Merges `gone` into `keep` (both prime); `gone` forwards to `keep`.
  void MergeModels(int keep, int gone);
  void Erase(int id);
  void ReindexSlots();
  void EnforceLimit();

  const PerceptionOptions options_;
  const FeatureWeights weights_;  // MatchWeights(options_)
  std::vector<Model> models_;
  std::vector<int> forward_;  // by id: itself when alive, else the id it went to
  std::vector<int> slot_;     // by id: index in models_, -1 when gone
};

}  // namespace lagr::perception
