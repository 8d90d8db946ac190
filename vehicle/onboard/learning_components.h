// The learning components of the onboard stack, each a switch, and the named
// modes (presets) `lagr course --mode NAME` runs. Learn mode differs from the
// geometry baseline in five things; each can be turned off alone (ablations):
//
//   memory      the world model and the driven paths are kept from run to run
//               (the map-memory learning of Shneier et al. §2, "remembering
//               the path the vehicle took in previous runs or the regions seen
//               by the sensors"); off: each run starts with an empty world
//               model, and the learner forgets its occupancy grid (§3.1) but
//               keeps its models.
//   appearance  near-range evidence comes from the learner (§3.1 steps 1-5):
//               each cell's model traversability (kLearnedNear) or its current
//               label-ratio estimate; off: from the geometry baseline's
//               per-frame stereo votes (perception/obstacles/stereo_obstacle_mapper.h).
//   far         the learner's models classify the image beyond stereo range
//               (§3.2, kLearnedFar); off: nothing is said beyond stereo.
//   probing     an obstacle only sensed costs cost_map.probe_cost per metre
//               instead of being lethal (planner/planning/cost_map.h); off:
//               probe_cost 0, every sensed obstacle lethal.
//   experience  what the vehicle feels teaches the learner's cells and
//               models (§3.1 step 4): driving over (and its slip and motor
//               strain), bumper presses, stalls and stuck pushes; off: the
//               learner learns from stereo labels alone. (The navigator marks
//               driven and hit cells in the world model either way.)
//
// The learner runs when appearance or far is on; with neither, the stack's
// perception is the geometry baseline's alone, as in `geometry`.
//
// kOnboardPresets below is the one table of mode names (docs/course.md shows
// it); `lagr sweep` passes these names through to `lagr course --mode`.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

namespace lagr::onboard {

struct LearningComponents {
  bool memory = false;
  bool appearance = false;
  bool far = false;
  bool probing = false;
  bool experience = false;

  static constexpr LearningComponents All() { return {true, true, true, true, true}; }
  static constexpr LearningComponents None() { return {}; }
  // The learner's models are built and used (appearance or far).
  constexpr bool learner_runs() const { return appearance || far; }
  // Each switch, in ComponentNames() order.
  constexpr std::array<bool, 5> Switches() const { return {memory, appearance, far, probing, experience}; }
  bool operator==(const LearningComponents&) const = default;

  // "memory,appearance,far,probing,experience" (those on, in that order), or
  // "none". Parse reads that form, names in any order, and throws ConfigError
  // naming an unknown or repeated name.
  std::string ToString() const;
  static LearningComponents Parse(const std::string& list);
};

// The component names, in the order ToString writes them.
const std::vector<std::string>& ComponentNames();

// What the stack runs: a preset's name and components, or a custom set.
struct OnboardMode {
  std::string name = "learn";
  LearningComponents components = LearningComponents::All();
  // Plans on the true map (given by the caller); no perception at all.
  bool oracle = false;

  bool operator==(const OnboardMode&) const = default;
  // The mode with exactly these components: named after the preset that has
  // them, or "custom".
  static OnboardMode WithComponents(const LearningComponents& components);
};

struct OnboardPreset {
  const char* name;
  LearningComponents components;
  bool oracle;
  const char* what;  // one line for --help and docs
};

// Every preset, in the order --help and docs/course.md list them.
std::span<const OnboardPreset> OnboardPresets();
std::vector<std::string> OnboardPresetNames();
// Throws ConfigError listing the names for an unknown one.
OnboardMode ParseOnboardMode(const std::string& name);
// The preset of that name, or nullptr.
const OnboardPreset* FindOnboardPreset(const std::string& name);

inline OnboardMode LearnMode() { return ParseOnboardMode("learn"); }
inline OnboardMode GeometryMode() { return ParseOnboardMode("geometry"); }
inline OnboardMode OracleMode() { return ParseOnboardMode("oracle"); }
inline const std::string& ToString(const OnboardMode& mode) { return mode.name; }

}  // namespace lagr::onboard
