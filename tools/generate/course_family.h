// CourseFamily: a kind of LAGR course (after Shneier et al. §4-5: a barrier
// with a tempting and an easy side, a cul-de-sac, a lane with a hidden dead
// end, tall grass beside brush, and mixtures) that draws a new world from a
// seed. Same family and seed, same world, byte for byte: each generator draws
// from its own seeded streams (generator_random.h), never from a standard
// library distribution. `lagr generate` and sweeps (tools/sweep/experiment.h)
// use the families registered here.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tools/generate/feature_check.h"
#include "tools/generate/world_spec.h"

namespace lagr::generate {

struct GeneratedWorld {
  std::string family;
  uint64_t seed = 0;
  WorldSpec spec;
  std::vector<FeatureCheck> checks;  // what the family claims of this world
  std::string layout;                // one line: the drawn sizes, for the file's header
};

class CourseFamily {
 public:
  virtual ~CourseFamily() = default;
  virtual std::string name() const = 0;
  virtual std::string summary() const = 0;  // one sentence, for --help and docs
  // The world of `seed`, laid out with the course running east and its easy
  // side to the south; GenerateWorld turns it into the world's frame.
  virtual GeneratedWorld Layout(uint64_t seed) const = 0;
};

// The registered families, in a fixed order: barrier, cul-de-sac, lane, grass, mixed.
const std::vector<std::unique_ptr<CourseFamily>>& CourseFamilies();
std::vector<std::string> CourseFamilyNames();
// nullptr for an unknown name.
const CourseFamily* FindCourseFamily(const std::string& name);

// The largest seed a generated world takes (a world's course.seed is at most 2e9).
inline constexpr uint64_t kMaxGeneratorSeed = 2000000000;

// Family `family`'s world of `seed`, in its world frame (course direction and
// easy side drawn from the seed). Throws ConfigError for an unknown family or
// a seed past kMaxGeneratorSeed.
GeneratedWorld GenerateWorld(const std::string& family, uint64_t seed);

}  // namespace lagr::generate
