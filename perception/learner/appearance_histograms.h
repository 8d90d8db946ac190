// AppearanceHistograms: the summary shared by occupancy-grid cells and models
// (§3.1 step 2: "models have exactly the same structure as cells"): four 8-bin
// histograms (R/G, G/B, intensity, LBP) kept as point counts, with the riu2
// texture two more of 10 bins (one per radius, empty otherwise), the summed
// contrast, and the GROUND / OBSTACLE label counts. Counts make merging exact:
// summing counts is the paper's "summation of histograms, each normalized by
// its number of points", weighted by point counts, and the merged contrast is
// the point-weighted average. Normalization happens at match time
// (NormalizedAppearance), where Dist(c, m) = sum_i w_i f_i with f the sum of
// squared bin differences of each normalized histogram and |contrast_m -
// contrast_c| (§3.1 step 3); the riu2 texture's f is the mean of its two radii's,
// so that it spans 0..2 as the LBP's does and the thresholds keep their scale.
#pragma once

#include <array>
#include <cstdint>

#include "perception/learner/perception_options.h"
#include "perception/learner/pixel_features.h"

namespace lagr {
class ByteWriter;
class ByteReader;
}  // namespace lagr

namespace lagr::perception {

enum class PointLabel : uint8_t { kNone = 0, kGround = 1, kObstacle = 2 };

struct AppearanceHistograms {
  std::array<std::array<uint32_t, kNumBins>, kNumHistograms> bins{};
  std::array<std::array<uint32_t, kRiu2Bins>, kRiu2Radii> riu2{};  // empty unless the texture is riu2
  double contrast_sum = 0.0;  // of the 0..1 contrasts
  uint32_t points = 0;        // points with features (each also counted in one label)
  uint32_t ground = 0;
  uint32_t obstacle = 0;

  void Add(const PixelFeature& f) {
    for (int h = 0; h < kNumHistograms; ++h) ++bins[h][f.bin[h]];
    if (f.has_riu2())
      for (int r = 0; r < kRiu2Radii; ++r) ++riu2[r][f.riu2[r]];
    contrast_sum += f.contrast;
    ++points;
  }
  void AddLabelled(const PixelFeature& f, PointLabel label) {
    Add(f);
    if (label == PointLabel::kGround) ++ground;
    else if (label == PointLabel::kObstacle) ++obstacle;
  }
  // Point-count-weighted merge.
  void Merge(const AppearanceHistograms& o);
  void Clear() { *this = AppearanceHistograms{}; }
  bool empty() const { return points == 0; }

  // numOBSTACLE / (numOBSTACLE + numGROUND) (§3.1 step 4); 0.5 without labels.
  double LabelObstacleProbability() const {
    const double n = static_cast<double>(ground) + obstacle;
    return n > 0 ? obstacle / n : 0.5;
  }
};

struct NormalizedAppearance {
  std::array<std::array<float, kNumBins>, kNumHistograms> h{};
  std::array<std::array<float, kRiu2Bins>, kRiu2Radii> riu2{};
  float contrast = 0.0f;  // mean, 0..1
};

NormalizedAppearance Normalize(const AppearanceHistograms& a);

// Dist(c, m) of §3.1 step 3 with the weights MatchWeights gives; symmetric, 0
// for identical appearance. A zero lbp_riu2 weight skips the riu2 term.
double Dist(const NormalizedAppearance& a, const NormalizedAppearance& b, const FeatureWeights& w);

// Counts, contrast sum, points and labels, bit-exact; the riu2 histograms only
// with that texture (a saved state says which texture it has).
void PutAppearance(ByteWriter& w, const AppearanceHistograms& a, TextureFeature texture);
AppearanceHistograms GetAppearance(ByteReader& r, TextureFeature texture);

}  // namespace lagr::perception
