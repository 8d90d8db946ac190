#include "perception/learner/appearance_histograms.h"

#include <cmath>

#include "tools/common/byte_codec.h"

namespace lagr::perception {

void AppearanceHistograms::Merge(const AppearanceHistograms& o) {
  for (int h = 0; h < kNumHistograms; ++h)
    for (int b = 0; b < kNumBins; ++b) bins[h][b] += o.bins[h][b];
  for (int r = 0; r < kRiu2Radii; ++r)
    for (int b = 0; b < kRiu2Bins; ++b) riu2[r][b] += o.riu2[r][b];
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
  for (int r = 0; r < kRiu2Radii; ++r)
    for (int b = 0; b < kRiu2Bins; ++b) n.riu2[r][b] = static_cast<float>(a.riu2[r][b]) * inv;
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
  if (w.lbp_riu2 != 0.0) {
    float f = 0.0f;
    for (int r = 0; r < kRiu2Radii; ++r)
      for (int i = 0; i < kRiu2Bins; ++i) {
        const float diff = a.riu2[r][i] - b.riu2[r][i];
        f += diff * diff;
      }
    d += w.lbp_riu2 * (f / kRiu2Radii);
  }
  return d + w.contrast * std::fabs(static_cast<double>(a.contrast) - b.contrast);
}

void PutAppearance(ByteWriter& w, const AppearanceHistograms& a, TextureFeature texture) {
  for (const auto& h : a.bins)
    for (uint32_t b : h) w.Put(b);
  if (texture == TextureFeature::kLbpRiu2Multiscale)
    for (const auto& h : a.riu2)
      for (uint32_t b : h) w.Put(b);
  w.Put(a.contrast_sum);
  w.Put(a.points);
  w.Put(a.ground);
  w.Put(a.obstacle);
}

AppearanceHistograms GetAppearance(ByteReader& r, TextureFeature texture) {
  AppearanceHistograms a;
  for (auto& h : a.bins)
    for (uint32_t& b : h) b = r.Get<uint32_t>();
  if (texture == TextureFeature::kLbpRiu2Multiscale)
    for (auto& h : a.riu2)
      for (uint32_t& b : h) b = r.Get<uint32_t>();
  a.contrast_sum = r.Get<double>();
  a.points = r.Get<uint32_t>();
  a.ground = r.Get<uint32_t>();
  a.obstacle = r.Get<uint32_t>();
  return a;
}

}  // namespace lagr::perception
