#include "perception/learner/model_library.h"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "tools/common/byte_codec.h"
#include "tools/common/config_error.h"

namespace lagr::perception {

double Model::ObstacleProbability() const {
  const double obstacle = appearance.obstacle + experience_obstacle;
  const double total = appearance.ground + experience_ground + obstacle;
  return total > 0 ? obstacle / total : 0.5;
}

int ModelLibrary::prime_count() const {
  return static_cast<int>(std::count_if(models_.begin(), models_.end(), [](const Model& m) { return !m.shadow; }));
}

int ModelLibrary::Resolve(int id) const {
  if (id < 0 || id >= static_cast<int>(forward_.size())) return -1;
  // Chains are short (one hop per merge of a merged model); bounded anyway.
  for (std::size_t hops = 0; hops <= forward_.size(); ++hops) {
    const int next = forward_[id];
    if (next == id) return id;
    id = next;
  }
  return -1;
}

const Model* ModelLibrary::Find(int id) const {
  id = Resolve(id);
  if (id < 0 || slot_[id] < 0) return nullptr;
  return &models_[slot_[id]];
}

Model* ModelLibrary::Mutable(int id) { return const_cast<Model*>(Find(id)); }

double ModelLibrary::ObstacleProbability(int id) const {
  const Model* m = Find(id);
  return m ? m->ObstacleProbability() : 0.5;
}

int ModelLibrary::Create(const AppearanceHistograms& a, bool shadow, int prime_id) {
  Model m;
  m.id = static_cast<int>(forward_.size());
  m.appearance = a;  // first-model (and every new model's) copy of the cell
  m.normalized = Normalize(a);
  m.associated_points = a.points;
  m.shadow = shadow;
  m.prime_id = prime_id;
  forward_.push_back(m.id);
  slot_.push_back(static_cast<int>(models_.size()));
  models_.push_back(m);
  return m.id;
}

void ModelLibrary::Absorb(Model& m, const AppearanceHistograms& cell) {
  m.associated_points += cell.points;
  if (m.appearance.points >= static_cast<uint32_t>(options_.model_freeze_points)) return;  // frozen
  m.appearance.Merge(cell);
  m.normalized = Normalize(m.appearance);
}

void ModelLibrary::ReindexSlots() {
  std::fill(slot_.begin(), slot_.end(), -1);
  for (std::size_t i = 0; i < models_.size(); ++i) slot_[models_[i].id] = static_cast<int>(i);
}

void ModelLibrary::Erase(int id) {
  models_.erase(models_.begin() + slot_[id]);
  ReindexSlots();
}

ModelLibrary::MatchResult ModelLibrary::AddCandidate(const AppearanceHistograms& cell, bool traversable) {
  if (prime_count() == 0) return {Outcome::kFirstModel, Create(cell, false, -1), 0.0};

  const NormalizedAppearance c = Normalize(cell);
  const double inf = std::numeric_limits<double>::infinity();
  int best_same = -1, best_opposite = -1;
  double d_same = inf, d_opposite = inf;
  for (const Model& m : models_) {
    if (m.shadow) continue;  // shadows take no part in matching
    const double d = Dist(c, m.normalized, weights_);
    if (!(d < options_.merge_threshold)) continue;
    if (IsTraversable(m.ObstacleProbability()) == traversable) {
      if (d < d_same) d_same = d, best_same = m.id;
    } else if (d < d_opposite) {
      d_opposite = d, best_opposite = m.id;
    }
  }

  if (best_same >= 0) {  // same-type-only merging
    Model& m = *Mutable(best_same);
    const bool frozen = m.appearance.points >= static_cast<uint32_t>(options_.model_freeze_points);
    Absorb(m, cell);
    return {frozen ? Outcome::kLinkedFrozen : Outcome::kMerged, m.id, d_same};
  }

  if (best_opposite >= 0) {  // the appearance matches, the traversability does not: shadow
    const int prime = best_opposite;
    int shadow = Mutable(prime)->shadow_id;
    Outcome outcome = Outcome::kMergedShadow;
    if (shadow >= 0) {
      Absorb(*Mutable(shadow), cell);
    } else {
      shadow = Create(cell, true, prime);
      Mutable(prime)->shadow_id = shadow;
      outcome = Outcome::kNewShadow;
    }
    Model& s = *Mutable(shadow);
    if (s.associated_points > Mutable(prime)->associated_points) {
      // Promotion: the shadow replaces its prime everywhere the prime applied.
      s.shadow = false;
      s.prime_id = -1;
      forward_[prime] = shadow;
      Erase(prime);
      outcome = Outcome::kPromotedShadow;
    }
    return {outcome, shadow, d_opposite};
  }

  const int id = Create(cell, false, -1);
  EnforceLimit();
  return {Outcome::kNewModel, Resolve(id), 0.0};
}

std::optional<ModelLibrary::BestMatch> ModelLibrary::FindBestMatch(const NormalizedAppearance& a,
                                                                   double threshold) const {
  std::optional<BestMatch> best;
  for (const Model& m : models_) {
    if (m.shadow) continue;
    const double d = Dist(a, m.normalized, weights_);
    if (d < threshold && (!best || d < best->dist)) best = BestMatch{m.id, d};
  }
  return best;
}

void ModelLibrary::MergeModels(int keep, int gone) {
  {
    Model& k = *Mutable(keep);
    const Model& g = *Mutable(gone);
    k.appearance.Merge(g.appearance);
    k.normalized = Normalize(k.appearance);
    k.associated_points += g.associated_points;
    k.experience_ground += g.experience_ground;
    k.experience_obstacle += g.experience_obstacle;
  }
  const int gone_shadow = Mutable(gone)->shadow_id;
  if (gone_shadow >= 0) {
    const int keep_shadow = Mutable(keep)->shadow_id;
    if (keep_shadow < 0) {
      Mutable(keep)->shadow_id = gone_shadow;
      Mutable(gone_shadow)->prime_id = keep;
    } else {
      Model& ks = *Mutable(keep_shadow);
      const Model& gs = *Mutable(gone_shadow);
      ks.appearance.Merge(gs.appearance);
      ks.normalized = Normalize(ks.appearance);
      ks.associated_points += gs.associated_points;
      ks.experience_ground += gs.experience_ground;
      ks.experience_obstacle += gs.experience_obstacle;
      forward_[gone_shadow] = keep_shadow;
      Erase(gone_shadow);
    }
  }
  forward_[gone] = keep;
  Erase(gone);
}

void ModelLibrary::EnforceLimit() {
  while (prime_count() > options_.model_limit) {
    // The most similar pair, same type preferred (by pigeonhole one exists
    // with three or more models).
    double best_same = std::numeric_limits<double>::infinity(), best_any = best_same;
    int sa = -1, sb = -1, aa = -1, ab = -1;
    for (std::size_t i = 0; i < models_.size(); ++i) {
      if (models_[i].shadow) continue;
      for (std::size_t j = i + 1; j < models_.size(); ++j) {
        if (models_[j].shadow) continue;
        const double d = Dist(models_[i].normalized, models_[j].normalized, weights_);
        const bool same = IsTraversable(models_[i].ObstacleProbability()) ==
                          IsTraversable(models_[j].ObstacleProbability());
        if (same && d < best_same) best_same = d, sa = models_[i].id, sb = models_[j].id;
        if (d < best_any) best_any = d, aa = models_[i].id, ab = models_[j].id;
      }
    }
    if (sa < 0) sa = aa, sb = ab;
    MergeModels(std::min(sa, sb), std::max(sa, sb));  // the older model survives
  }
}

int ModelLibrary::Sweep() {
  int merges = 0;
  for (;;) {
    double best = options_.merge_threshold;
    int a = -1, b = -1;
    for (std::size_t i = 0; i < models_.size(); ++i) {
      if (models_[i].shadow) continue;
      for (std::size_t j = i + 1; j < models_.size(); ++j) {
        if (models_[j].shadow) continue;
        if (IsTraversable(models_[i].ObstacleProbability()) != IsTraversable(models_[j].ObstacleProbability()))
          continue;
        const double d = Dist(models_[i].normalized, models_[j].normalized, weights_);
        if (d < best) best = d, a = models_[i].id, b = models_[j].id;
      }
    }
    if (a < 0) return merges;
    MergeModels(std::min(a, b), std::max(a, b));
    ++merges;
  }
}

int ModelLibrary::CountPassableObstacleModels() const {
  return static_cast<int>(std::count_if(models_.begin(), models_.end(), [this](const Model& m) {
    return m.appearance.obstacle > m.appearance.ground && !m.ExperienceSaysObstacle() && m.experience_ground > 0.0 &&
           IsTraversable(m.ObstacleProbability());
  }));
}

void ModelLibrary::AddExperience(int id, double ground_points, double obstacle_points) {
  Model* m = Mutable(id);
  if (!m) return;
  m->experience_ground += ground_points;
  m->experience_obstacle += obstacle_points;
}

void ModelLibrary::Save(ByteWriter& w) const {
  w.Put<uint32_t>(static_cast<uint32_t>(forward_.size()));
  for (int f : forward_) w.Put<int32_t>(f);
  w.Put<uint32_t>(static_cast<uint32_t>(models_.size()));
  for (const Model& m : models_) {
    w.Put<int32_t>(m.id);
    PutAppearance(w, m.appearance, options_.texture);
    w.Put(m.associated_points);
    w.Put(m.experience_ground);
    w.Put(m.experience_obstacle);
    w.Put<uint8_t>(m.shadow ? 1 : 0);
    w.Put<int32_t>(m.prime_id);
    w.Put<int32_t>(m.shadow_id);
  }
}

void ModelLibrary::Load(ByteReader& r) {
  const uint32_t ids = r.Get<uint32_t>();
  if (ids > r.remaining() / 4) throw std::out_of_range("truncated data");
  std::vector<int> forward(ids);
  for (int& f : forward) {
    f = r.Get<int32_t>();
    if (f < 0 || f >= static_cast<int>(ids)) throw ConfigError(fmt::format("model id forwarding to {} of {} ids", f, ids));
  }
  const uint32_t count = r.Get<uint32_t>();
  if (count > ids) throw ConfigError(fmt::format("{} models but only {} ids", count, ids));
  std::vector<Model> models(count);
  for (Model& m : models) {
    m.id = r.Get<int32_t>();
    if (m.id < 0 || m.id >= static_cast<int>(ids) || forward[m.id] != m.id)
      throw ConfigError(fmt::format("model id {} is not a live id", m.id));
    m.appearance = GetAppearance(r, options_.texture);
    m.normalized = Normalize(m.appearance);
    m.associated_points = r.Get<uint64_t>();
    m.experience_ground = r.Get<double>();
    m.experience_obstacle = r.Get<double>();
    m.shadow = r.Get<uint8_t>() != 0;
    m.prime_id = r.Get<int32_t>();
    m.shadow_id = r.Get<int32_t>();
  }
  std::vector<int> slot(forward.size(), -1);
  for (std::size_t i = 0; i < models.size(); ++i) {
    if (slot[models[i].id] >= 0) throw ConfigError(fmt::format("model id {} appears twice", models[i].id));
    slot[models[i].id] = static_cast<int>(i);
  }
  for (const Model& m : models) {
    if (m.shadow && (m.prime_id < 0 || m.prime_id >= static_cast<int>(ids) || slot[m.prime_id] < 0))
      throw ConfigError(fmt::format("shadow model {} has no prime", m.id));
    if (!m.shadow && m.shadow_id >= 0 && (m.shadow_id >= static_cast<int>(ids) || slot[m.shadow_id] < 0))
      throw ConfigError(fmt::format("model {} names a missing shadow {}", m.id, m.shadow_id));
  }
  forward_ = std::move(forward);
  models_ = std::move(models);
  slot_ = std::move(slot);
}

void ModelLibrary::swap(ModelLibrary& other) noexcept {
  models_.swap(other.models_);
  forward_.swap(other.forward_);
  slot_.swap(other.slot_);
}

}  // namespace lagr::perception
