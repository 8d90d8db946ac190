#include "planner/world_model/world_model.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "tools/common/byte_codec.h"
#include "tools/common/config_error.h"

namespace lagr::planner {
namespace {

// `flags` with `flag` set when `on`, cleared otherwise.
uint8_t WithFlag(uint8_t flags, uint8_t flag, bool on) {
  return on ? static_cast<uint8_t>(flags | flag) : static_cast<uint8_t>(flags & ~flag);
}

}  // namespace

WorldModel::WorldModel(const WorldModelOptions& options, const GridGeometry& geometry)
    : options_(options),
      geometry_(geometry),
      weight_(geometry.cell_count(), 0.0f),
      weighted_p_(geometry.cell_count(), 0.0f),
      estimate_p_(geometry.cell_count(), 0.0f),
      estimate_weight_(geometry.cell_count(), 0.0f),
      far_weight_(geometry.cell_count(), 0.0f),
      far_weighted_p_(geometry.cell_count(), 0.0f),
      flags_(geometry.cell_count(), 0) {
  options_.Validate();
  if (geometry.width <= 0 || geometry.height <= 0 || !(geometry.resolution_m > 0.0))
    throw std::invalid_argument("WorldModel: empty grid geometry");
}

WorldModel WorldModel::ForCourse(const WorldModelOptions& options, const Eigen::Vector2d& start_W_m,
                                 const Eigen::Vector2d& goal_W_m) {
  return WorldModel(options, GridGeometry::Covering(start_W_m.cwiseMin(goal_W_m), start_W_m.cwiseMax(goal_W_m),
                                                    options.margin_m, options.resolution_m));
}

float WorldModel::WeightOf(EvidenceSource source) const {
  switch (source) {
    case EvidenceSource::kStereoGeometry: return static_cast<float>(options_.stereo_weight);
    case EvidenceSource::kLearnedNear: return static_cast<float>(options_.learned_near_weight);
    case EvidenceSource::kLearnedFar: return static_cast<float>(options_.learned_far_weight);
    case EvidenceSource::kDrivenOver: return static_cast<float>(options_.driven_weight);
    case EvidenceSource::kBumper: return static_cast<float>(options_.bumper_weight);
    case EvidenceSource::kStall: return static_cast<float>(options_.stall_weight);
    case EvidenceSource::kInfrared: return static_cast<float>(options_.infrared_weight);
  }
  return 0.0f;
}

bool WorldModel::ObserveFar(int64_t flat, float p, float w) {
  p = std::clamp(p, 0.0f, 1.0f);
  float& W = far_weight_[flat];
  float& S = far_weighted_p_[flat];
  const float cap = static_cast<float>(options_.max_weight);
  if (W + w > cap) {
    const float keep = std::max(0.0f, cap - w) / W;
    W *= keep;
    S *= keep;
  }
  const float before = W > 0.0f ? S / W : -1.0f;
  W += w;
  S += w * p;
  // Far evidence matters only where nothing nearer has spoken.
  if (weight_[flat] > 0.0f || estimate_weight_[flat] > 0.0f || std::abs(S / W - before) < 1e-6f) return false;
  ++revision_;
  return true;
}

bool WorldModel::Observe(int64_t flat, float p, float w) {
  p = std::clamp(p, 0.0f, 1.0f);
  float& W = weight_[flat];
  float& S = weighted_p_[flat];
  const float cap = static_cast<float>(options_.max_weight);
  const float before = W > 0.0f ? S / W : -1.0f;
  if (W + w > cap) {
    // Fade old evidence so the new observation keeps its share.
    const float keep = std::max(0.0f, cap - w) / W;
    W *= keep;
    S *= keep;
  }
  W += w;
  S += w * p;
  const float after = S / W;
  // Saturated cells seeing the same value again are not changes.
  if (before >= 0.0f && std::abs(after - before) < 1e-6f && W >= cap - 1e-3f) return false;
  ++revision_;
  return true;
}

bool WorldModel::AddObservation(const Eigen::Vector2d& p_W_m, float obstacle_probability,
                                EvidenceSource source) {
  const auto c = geometry_.CellOf(p_W_m);
  if (!c) return false;
  const int64_t flat = geometry_.Flat(c->ix, c->iy);
  if (source == EvidenceSource::kDrivenOver) flags_[flat] |= kDrivenFlag;
  if (source == EvidenceSource::kBumper || source == EvidenceSource::kStall) flags_[flat] |= kHitFlag;
  if (source == EvidenceSource::kLearnedFar) return ObserveFar(flat, obstacle_probability, WeightOf(source));
  return Observe(flat, obstacle_probability, WeightOf(source));
}

bool WorldModel::SetEstimate(const Eigen::Vector2d& p_W_m, float obstacle_probability, EvidenceSource source) {
  if (source != EvidenceSource::kStereoGeometry) return AddObservation(p_W_m, obstacle_probability, source);
  const auto c = geometry_.CellOf(p_W_m);
  if (!c) return false;
  const int64_t flat = geometry_.Flat(c->ix, c->iy);
  const float p = std::clamp(obstacle_probability, 0.0f, 1.0f),
              w = static_cast<float>(std::min(options_.max_weight, options_.stereo_weight * options_.estimate_weight_scale));
  if (estimate_weight_[flat] == w && estimate_p_[flat] == p) return false;
  estimate_p_[flat] = p;
  estimate_weight_[flat] = w;
  ++revision_;
  return true;
}

int WorldModel::AddEvidence(const TraversabilityEvidence& evidence,
                            const std::optional<Eigen::Vector2d>& vehicle_W_m) {
  int changed = 0;
  const double max_range2 = options_.stereo_max_range_m * options_.stereo_max_range_m;
  for (const CellEvidence& e : evidence.cells) {
    if (e.source == EvidenceSource::kStereoGeometry && vehicle_W_m &&
        (e.position_W_m - *vehicle_W_m).squaredNorm() > max_range2)
      continue;
    if (!std::isfinite(e.obstacle_probability) || !e.position_W_m.allFinite()) continue;
    bool felt_changed = false;
    const bool near = e.source == EvidenceSource::kLearnedNear || e.source == EvidenceSource::kStereoGeometry;
    if (e.felt || near) {
      if (const auto c = geometry_.CellOf(e.position_W_m)) {
        uint8_t& flags = flags_[geometry_.Flat(c->ix, c->iy)];
        const uint8_t before = flags;
        if (e.felt || e.source == EvidenceSource::kLearnedNear)
          flags = WithFlag(flags, kFeltFlag, e.felt);
        if (near) {
          const bool measured = e.source == EvidenceSource::kStereoGeometry ? e.obstacle_probability >= 0.5f : e.measured;
          flags = WithFlag(WithFlag(flags, kMeasuredFlag, measured), kReliefFlag, e.relief);
        }
        // A change of kMeasuredFlag or kReliefFlag alone arrives with a value
        // change (they ride on the learner's sends), so only kFeltFlag's counts here.
        felt_changed = ((flags ^ before) & kFeltFlag) != 0;
        if (felt_changed) ++revision_;
      }
    }
    const bool value_changed = evidence.cell_estimates
                                   ? SetEstimate(e.position_W_m, e.obstacle_probability, e.source)
                                   : AddObservation(e.position_W_m, e.obstacle_probability, e.source);
    changed += (felt_changed || value_changed) ? 1 : 0;
  }
  return changed;
}

int WorldModel::MarkDrivenOver(const Eigen::Vector2d& center_W_m, double yaw_rad, double length_m,
                               double width_m) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const double hl = 0.5 * length_m, hw = 0.5 * width_m;
  const double ex = std::abs(c) * hl + std::abs(s) * hw, ey = std::abs(s) * hl + std::abs(c) * hw;
  const GridGeometry::CellRange box = geometry_.CellsCovering(center_W_m, ex, ey);
  int touched = 0;
  const float w = WeightOf(EvidenceSource::kDrivenOver);
  for (int iy = box.lo.iy; iy <= box.hi.iy; ++iy) {
    for (int ix = box.lo.ix; ix <= box.hi.ix; ++ix) {
      const Eigen::Vector2d d = geometry_.CenterOf(ix, iy) - center_W_m;
      const double along = c * d.x() + s * d.y(), across = -s * d.x() + c * d.y();
      if (std::abs(along) > hl || std::abs(across) > hw) continue;
      const int64_t flat = geometry_.Flat(ix, iy);
      flags_[flat] |= kDrivenFlag;
      Observe(flat, 0.0f, w);
      // Driving over a hit cell is the one thing that can clear the hit,
      // once the driven evidence has outweighed it.
      if ((flags_[flat] & kHitFlag) && weighted_p_[flat] < options_.hit_clear_probability * weight_[flat])
        flags_[flat] &= static_cast<uint8_t>(~kHitFlag);
      ++touched;
    }
  }
  return touched;
}

bool WorldModel::MarkHit(const Eigen::Vector2d& p_W_m, EvidenceSource source) {
  return AddObservation(p_W_m, 1.0f, source);
}

int WorldModel::MarkFeltAround(const Eigen::Vector2d& p_W_m, double radius_m, double min_obstacle_probability) {
  const GridGeometry::CellRange box = geometry_.CellsCovering(p_W_m, radius_m, radius_m);
  int flagged = 0;
  for (int iy = box.lo.iy; iy <= box.hi.iy; ++iy)
    for (int ix = box.lo.ix; ix <= box.hi.ix; ++ix) {
      const Eigen::Vector2d centre = geometry_.CenterOf(ix, iy);
      if ((centre - p_W_m).squaredNorm() > radius_m * radius_m) continue;
      uint8_t& flags = flags_[geometry_.Flat(ix, iy)];
      if (flags & kHitFlag) continue;
      const auto p = ObstacleProbability(ix, iy);
      if (!p || *p < min_obstacle_probability) continue;
      flags |= kHitFlag;
      ++flagged;
    }
  if (flagged > 0) ++revision_;
  return flagged;
}

int WorldModel::AddInfraredRay(const Eigen::Vector2d& sensor_W_m, double yaw_rad, double range_m,
                               double max_range_m) {
  const Eigen::Vector2d dir(std::cos(yaw_rad), std::sin(yaw_rad));
  const double free_to = std::min(range_m, max_range_m);
  const double step = 0.5 * geometry_.resolution_m;
  const float w = WeightOf(EvidenceSource::kInfrared);
  int changed = 0;
  std::optional<CellIndex> hit_cell;
  const bool hit = range_m < max_range_m;
  if (hit) hit_cell = geometry_.CellOf(sensor_W_m + range_m * dir);
  std::optional<CellIndex> last;
  for (double d = 0.0; d < free_to; d += step) {
    const auto c = geometry_.CellOf(sensor_W_m + d * dir);
    if (!c || (last && *c == *last) || (hit_cell && *c == *hit_cell)) continue;
    last = c;
    const int64_t flat = geometry_.Flat(c->ix, c->iy);
    // The ray passes over a relief obstacle (the foot of a steep face, a
    // drop): its clear says nothing of the ground below it, unless told to
    // clear it all the same (the default; world_model.h).
    if (!options_.infrared_clears_relief && (flags_[flat] & kReliefFlag)) continue;
    changed += Observe(flat, 0.0f, w) ? 1 : 0;
  }
  if (hit_cell) changed += Observe(geometry_.Flat(hit_cell->ix, hit_cell->iy), 1.0f, w) ? 1 : 0;
  return changed;
}

std::optional<float> WorldModel::ObstacleProbability(int ix, int iy) const {
  const int64_t f = geometry_.Flat(ix, iy);
  const float w = weight_[f] + estimate_weight_[f];
  if (w <= 0.0f) {
    if (far_weight_[f] <= 0.0f) return std::nullopt;
    return std::min(far_weighted_p_[f] / far_weight_[f], static_cast<float>(options_.learned_far_max_probability));
  }
  const float p = (weighted_p_[f] + estimate_weight_[f] * estimate_p_[f]) / w;
  return (flags_[f] & kHitFlag) ? std::max(p, static_cast<float>(options_.hit_floor_probability)) : p;
}

float WorldModel::Confidence(int ix, int iy) const {
  return std::min(1.0f, Weight(ix, iy) / static_cast<float>(options_.full_confidence_weight));
}

std::string WorldModel::Serialize() const {
  ByteWriter out;
  out.Put<double>(geometry_.origin_W_m.x());
  out.Put<double>(geometry_.origin_W_m.y());
  out.Put<double>(geometry_.resolution_m);
  out.Put<int32_t>(geometry_.width);
  out.Put<int32_t>(geometry_.height);
  out.Put<uint64_t>(revision_);
  out.PutVector(weight_);
  out.PutVector(weighted_p_);
  out.PutVector(estimate_p_);
  out.PutVector(estimate_weight_);
  out.PutVector(far_weight_);
  out.PutVector(far_weighted_p_);
  out.PutVector(flags_);
  return out.TakeString();
}

WorldModel WorldModel::Deserialize(const WorldModelOptions& options, std::string_view bytes,
                                   const std::string& source_name) {
  try {
    ByteReader in(bytes);
    GridGeometry g;
    g.origin_W_m.x() = in.Get<double>();
    g.origin_W_m.y() = in.Get<double>();
    g.resolution_m = in.Get<double>();
    g.width = in.Get<int32_t>();
    g.height = in.Get<int32_t>();
    if (g.width <= 0 || g.height <= 0 || !(g.resolution_m > 0.0) || g.cell_count() > (int64_t{1} << 30))
      throw ConfigError(fmt::format("{}: world_model: bad grid {} x {} at {} m", source_name, g.width,
                                    g.height, g.resolution_m));
    // Six float arrays and one byte array of a cell each follow: a grid they
    // cannot fill is refused before a grid of its size is allocated.
    if (static_cast<uint64_t>(g.cell_count()) * (6 * sizeof(float) + 1) > in.remaining())
      throw ConfigError(fmt::format("{}: world_model: a {} x {} grid needs more bytes than the section holds ({})",
                                    source_name, g.width, g.height, in.remaining()));
    WorldModel wm(options, g);
    wm.revision_ = in.Get<uint64_t>();
    wm.weight_ = in.GetVector<float>();
    wm.weighted_p_ = in.GetVector<float>();
    wm.estimate_p_ = in.GetVector<float>();
    wm.estimate_weight_ = in.GetVector<float>();
    wm.far_weight_ = in.GetVector<float>();
    wm.far_weighted_p_ = in.GetVector<float>();
    wm.flags_ = in.GetVector<uint8_t>();
    const auto n = static_cast<size_t>(g.cell_count());
    if (wm.weight_.size() != n || wm.weighted_p_.size() != n || wm.estimate_p_.size() != n ||
        wm.estimate_weight_.size() != n || wm.far_weight_.size() != n ||
        wm.far_weighted_p_.size() != n || wm.flags_.size() != n)
      throw ConfigError(fmt::format("{}: world_model: cell arrays do not match the {} x {} grid",
                                    source_name, g.width, g.height));
    if (in.remaining() != 0)
      throw ConfigError(fmt::format("{}: world_model: {} unexpected trailing bytes", source_name, in.remaining()));
    return wm;
  } catch (const std::out_of_range&) {
    throw ConfigError(fmt::format("{}: world_model: truncated section", source_name));
  }
}

bool WorldModel::SameContents(const WorldModel& o) const {
  return geometry_ == o.geometry_ && weight_ == o.weight_ && weighted_p_ == o.weighted_p_ &&
         estimate_p_ == o.estimate_p_ && estimate_weight_ == o.estimate_weight_ &&
         far_weight_ == o.far_weight_ && far_weighted_p_ == o.far_weighted_p_ && flags_ == o.flags_;
}

}  // namespace lagr::planner
