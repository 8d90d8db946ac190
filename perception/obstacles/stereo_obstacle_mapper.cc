#include "perception/obstacles/stereo_obstacle_mapper.h"

#include <cmath>
#include <map>
#include <utility>

namespace lagr::perception {
namespace {
constexpr int kMinVotes = 3;
}

StereoObstacleMapper::StereoObstacleMapper(const PerceptionOptions& options, const RobotDescription& robot)
    : options_(options), detector_(options, robot) {}

TraversabilityEvidence StereoObstacleMapper::ProcessFrame(double t_s, std::span<const RangeImage* const> ranges) {
  labels_.resize(ranges.size());
  // (cell y, cell x) -> (ground votes, obstacle votes); std::map keeps the order deterministic.
  std::map<std::pair<int64_t, int64_t>, std::pair<int, int>> votes;
  const double cell = options_.cell_size_m;
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    const RangeImage& range = *ranges[k];
    detector_.Detect(range, &labels_[k]);
    for (std::size_t i = 0; i < range.points_W.size(); ++i) {
      const PointLabel l = labels_[k].label[i];
      if (l == PointLabel::kNone || range.state[i] != RangeState::kNear) continue;
      const Eigen::Vector3f& p = range.points_W[i];
      const auto key = std::make_pair(static_cast<int64_t>(std::floor(p.y() / cell)),
                                      static_cast<int64_t>(std::floor(p.x() / cell)));
      auto& v = votes[key];
      (l == PointLabel::kObstacle ? v.second : v.first)++;
    }
  }
  TraversabilityEvidence out;
  out.t_s = t_s;
  for (const auto& [key, v] : votes) {
    const int total = v.first + v.second;
    if (total < kMinVotes) continue;
    CellEvidence e;
    e.position_W_m = Eigen::Vector2d((key.second + 0.5) * cell, (key.first + 0.5) * cell);
    e.obstacle_probability = static_cast<float>(v.second) / static_cast<float>(total);
    e.source = EvidenceSource::kStereoGeometry;
    out.cells.push_back(e);
  }
  return out;
}

}  // namespace lagr::perception
