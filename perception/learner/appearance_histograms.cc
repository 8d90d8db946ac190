#include "perception/learner/appearance_histograms.h"

#include <cmath>

namespace lagr::perception {

void AppearanceHistograms::Merge(const AppearanceHistograms& o) {
  for (int h = 0; h < kNumHistograms; ++h)
    for (int b = 0; b < kNumBins; ++b) bins[h][b] += o.bins[h][b];
  contrast_sum += o.contrast_sum;
  points += o.points;
  ground += o.ground;
  obstacle += o.obstacle;
}

NormalizedAppearance Normalize(const AppearanceHistograms& a) {
  NormalizedAppearance n;
  if (a.points == 0) return n;
  const float inv = 1.0f / static_cast<float>(a.points);
  for (int h = 0; h < kNumHistograms; ++h)
    for (int b = 0; b < kNumBins; ++b) n.h[h][b] = static_cast<float>(a.bins[h][b]) * inv;
  n.contrast = static_cast<float>(a.contrast_sum / a.points);
  return n;
}

double Dist(const NormalizedAppearance& a, const NormalizedAppearance& b, const FeatureWeights& w) {
  const std::array<double, kNumHistograms> weight = {w.rg, w.gb, w.intensity, w.lbp};
  double d = 0.0;
  for (int h = 0; h < kNumHistograms; ++h) {
    float f = 0.0f;
    for (int i = 0; i < kNumBins; ++i) {
      const float diff = a.h[h][i] - b.h[h][i];
      f += diff * diff;
    }
    d += weight[h] * f;
  }
  return d + w.contrast * std::fabs(static_cast<double>(a.contrast) - b.contrast);
}

}  // namespace lagr::perception
