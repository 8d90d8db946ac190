#include "perception/obstacles/drop_lip_marker.h"

#include <algorithm>
#include <cmath>

namespace lagr::perception {
namespace {
constexpr int kBeyond = 3;        // ranged pixels past the lip that must all be lower by more than d
constexpr int kApproach = 3;      // ranged pixels before it that must be GROUND within d of it
constexpr int kSupportHalf = 4;   // a lip needs lips in kSupportNeeded of the 2 * kSupportHalf + 1 columns around it
constexpr int kSupportNeeded = 6;
constexpr float kSupportRadiusM = 0.3f;  // ... within this (horizontally) of it
constexpr float kFarDropPerM = 0.06f;     // the drop beyond must exceed d by this per metre of its distance
}  // namespace

int DropLipMarker::Mark(const RangeImage& range, std::vector<PointLabel>* label) {
  const Eigen::Vector3f eye_V = range.X_VC.translation().cast<float>();
  auto reach = [&](const Eigen::Vector3f& p) { return (p - eye_V).head<2>().norm(); };  // horizontal, from the camera
  auto near_ground = [&](std::size_t i) {
    return range.state[i] == RangeState::kNear && (*label)[i] == PointLabel::kGround;
  };
  // Every column's ranged pixels, bottom-up, and its candidate lips.
  ranged_.clear();
  column_start_.assign(1, 0);
  candidates_.clear();
  candidate_start_.assign(1, 0);
  for (int u = 0; u < range.width; ++u) {
    const std::size_t first = ranged_.size();
    for (int v = range.height - 1; v >= 0; --v) {
      const std::size_t i = range.index(u, v);
      if (range.state[i] != RangeState::kNone) ranged_.push_back(i);
    }
    const std::size_t count = ranged_.size() - first;
    for (std::size_t k = kApproach; k + kBeyond < count; ++k) {
      const std::size_t a = ranged_[first + k];
      if (!near_ground(a)) continue;
      const Eigen::Vector3f& pa = range.points_V[a];
      bool lip = reach(range.points_V[ranged_[first + k + 1]]) > reach(pa);
      // Lower than the lip, and below the ground plane the vehicle stands on.
      // The allowance grows with distance: a degree or two of error in the
      // estimated attitude, and stereo's range noise, put far level ground
      // lower by a few centimetres per metre.
      for (int j = 1; lip && j <= kBeyond; ++j) {
        const Eigen::Vector3f& pb = range.points_V[ranged_[first + k + j]];
        lip = pb.z() < std::min(pa.z(), 0.0f) - d_m_ - kFarDropPerM * reach(pb);
      }
      for (int j = 1; lip && j <= kApproach; ++j) {
        const std::size_t b = ranged_[first + k - j];
        lip = near_ground(b) && std::fabs(range.points_V[b].z() - pa.z()) <= d_m_;
      }
      if (lip) candidates_.push_back({k, pa});
    }
    column_start_.push_back(ranged_.size());
    candidate_start_.push_back(candidates_.size());
  }
  // A lip stands when the columns around it see one near it too (a drop's
  // edge runs across the image; stereo's mismatched blobs are small).
  int lips = 0;
  for (int u = 0; u < range.width; ++u) {
    for (std::size_t c = candidate_start_[u]; c < candidate_start_[u + 1]; ++c) {
      const Candidate& lip = candidates_[c];
      int support = 0;
      for (int w = std::max(0, u - kSupportHalf); w <= std::min(range.width - 1, u + kSupportHalf); ++w) {
        for (std::size_t o = candidate_start_[w]; o < candidate_start_[w + 1]; ++o)
          if ((candidates_[o].p_V - lip.p_V).head<2>().norm() <= kSupportRadiusM) {
            ++support;
            break;
          }
      }
      if (support < kSupportNeeded) continue;
      ++lips;
      // The lip and its approach within the margin become OBSTACLE.
      for (std::size_t j = lip.k + 1; j-- > 0;) {
        const std::size_t i = ranged_[column_start_[u] + j];
        if (range.state[i] != RangeState::kNear || (range.points_V[i] - lip.p_V).head<2>().norm() > margin_m_) break;
        if ((*label)[i] == PointLabel::kGround) (*label)[i] = PointLabel::kObstacle;
      }
    }
  }
  return lips;
}

}  // namespace lagr::perception
