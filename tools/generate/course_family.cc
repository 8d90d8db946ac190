#include "tools/generate/course_family.h"

#include <fmt/format.h>

#include "tools/common/config_error.h"
#include "tools/common/hash.h"
#include "tools/generate/barrier_family.h"
#include "tools/generate/course_frame.h"
#include "tools/generate/cul_de_sac_family.h"
#include "tools/generate/generator_random.h"
#include "tools/generate/grass_family.h"
#include "tools/generate/lane_family.h"
#include "tools/generate/mixed_family.h"

namespace lagr::generate {
namespace {

// The stream that turns a layout into its world frame (salted apart from the families' own).
constexpr uint64_t kFrameSalt = 0x6672616d65;  // "frame"

}  // namespace

const std::vector<std::unique_ptr<CourseFamily>>& CourseFamilies() {
  static const std::vector<std::unique_ptr<CourseFamily>> kFamilies = [] {
    std::vector<std::unique_ptr<CourseFamily>> f;
    f.push_back(std::make_unique<BarrierFamily>());
    f.push_back(std::make_unique<CulDeSacFamily>());
    f.push_back(std::make_unique<LaneFamily>());
    f.push_back(std::make_unique<GrassFamily>());
    f.push_back(std::make_unique<MixedFamily>());
    return f;
  }();
  return kFamilies;
}

std::vector<std::string> CourseFamilyNames() {
  std::vector<std::string> names;
  for (const auto& f : CourseFamilies()) names.push_back(f->name());
  return names;
}

const CourseFamily* FindCourseFamily(const std::string& name) {
  for (const auto& f : CourseFamilies()) {
    if (f->name() == name) return f.get();
  }
  return nullptr;
}

GeneratedWorld GenerateWorld(const std::string& family, uint64_t seed) {
  const CourseFamily* f = FindCourseFamily(family);
  if (!f) {
    throw ConfigError(fmt::format("no course family '{}'; the families are: {}", family,
                                  fmt::join(CourseFamilyNames(), ", ")));
  }
  if (seed > kMaxGeneratorSeed) throw ConfigError(fmt::format("seed {} is past {}", seed, kMaxGeneratorSeed));
  GeneratedWorld world = f->Layout(seed);
  world.family = family;
  world.seed = seed;
  world.spec.name = fmt::format("{}-{}", family, seed);
  Fnv1a64 name_hash;  // each family its own frames: seed 1 of two families need not run the same way
  name_hash.Add(family.data(), family.size());
  GeneratorRandom random(seed, kFrameSalt ^ name_hash.value());
  CourseFrame frame;
  frame.quarter_turns = random.Int(0, 3);
  frame.mirror = random.Chance(0.5);
  frame.Apply(world);
  world.layout += fmt::format("; course heading {:g} deg, easy side on the {}", frame.ApplyHeadingDeg(0.0),
                              frame.mirror ? "left" : "right");
  return world;
}

}  // namespace lagr::generate
