#include "vehicle/onboard/learning_components.h"

#include <array>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "tools/common/config_error.h"

namespace lagr::onboard {
namespace {

constexpr LearningComponents Without(bool LearningComponents::*component) {
  LearningComponents c = LearningComponents::All();
  c.*component = false;
  return c;
}

// The one table of modes. `oracle` keeps memory on: the true map it is given
// before run 1 must stay for the runs after.
constexpr std::array<OnboardPreset, 9> kOnboardPresets = {{
    {"geometry", LearningComponents::None(), false,
     "the baseline: stereo obstacle detection only, every stereo obstacle lethal, no memory between runs"},
    {"memory", {.memory = true}, false, "geometry plus the world model and driven paths kept across runs"},
    {"learn", LearningComponents::All(), false, "the full system: every learning component"},
    {"learn-no-memory", Without(&LearningComponents::memory), false,
     "learn, but the world model (and the learner's grid) forgotten between runs: only the models carry over"},
    {"learn-no-appearance", Without(&LearningComponents::appearance), false,
     "learn, but near-range evidence from stereo votes, not the learner's cells and models"},
    {"learn-no-far", Without(&LearningComponents::far), false, "learn, but no classification beyond stereo range"},
    {"learn-no-probing", Without(&LearningComponents::probing), false,
     "learn, but every sensed obstacle lethal (probe cost 0)"},
    {"learn-no-experience", Without(&LearningComponents::experience), false,
     "learn, but driving, bumper, stalls and stuck pushes teach the learner nothing"},
    {"oracle", {.memory = true}, true, "plans on the true map, no perception: the best time for this planner"},
}};

}  // namespace

const std::vector<std::string>& ComponentNames() {
  static const std::vector<std::string> names = {"memory", "appearance", "far", "probing", "experience"};
  return names;
}

std::string LearningComponents::ToString() const {
  const std::array<bool, 5> on = Switches();
  std::string s;
  for (std::size_t k = 0; k < ComponentNames().size(); ++k) {
    if (on[k]) s += (s.empty() ? "" : ",") + ComponentNames()[k];
  }
  return s.empty() ? "none" : s;
}

LearningComponents LearningComponents::Parse(const std::string& list) {
  LearningComponents c;
  if (list == "none") return c;
  bool* on[] = {&c.memory, &c.appearance, &c.far, &c.probing, &c.experience};
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = list.find(',', begin);
    const std::string name = list.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    std::size_t k = 0;
    while (k < ComponentNames().size() && ComponentNames()[k] != name) ++k;
    if (k == ComponentNames().size())
      throw ConfigError(fmt::format("components '{}': '{}' is not one of {} (or 'none' alone)", list, name,
                                    fmt::join(ComponentNames(), ", ")));
    if (*on[k]) throw ConfigError(fmt::format("components '{}': '{}' is named twice", list, name));
    *on[k] = true;
    if (end == std::string::npos) return c;
    begin = end + 1;
  }
}

OnboardMode OnboardMode::WithComponents(const LearningComponents& components) {
  for (const OnboardPreset& p : kOnboardPresets) {
    if (!p.oracle && p.components == components) return {p.name, components, false};
  }
  return {"custom", components, false};
}

std::span<const OnboardPreset> OnboardPresets() { return kOnboardPresets; }

std::vector<std::string> OnboardPresetNames() {
  std::vector<std::string> names;
  for (const OnboardPreset& p : kOnboardPresets) names.emplace_back(p.name);
  return names;
}

const OnboardPreset* FindOnboardPreset(const std::string& name) {
  for (const OnboardPreset& p : kOnboardPresets) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

OnboardMode ParseOnboardMode(const std::string& name) {
  const OnboardPreset* p = FindOnboardPreset(name);
  if (!p) throw ConfigError(fmt::format("mode '{}' is not one of {}", name, fmt::join(OnboardPresetNames(), ", ")));
  return {p->name, p->components, p->oracle};
}

}  // namespace lagr::onboard
