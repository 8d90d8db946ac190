// The world file of a generated world (docs/worlds.md's keys), written with
// yaml-cpp's emitter under a header comment naming the family, the seed, its
// side of the seed split and the drawn layout. Numbers are rounded to the
// millimetre and printed shortest, so the bytes depend on the world alone.
#pragma once

#include <string>

#include "tools/generate/course_family.h"

namespace lagr::generate {

std::string WorldYaml(const GeneratedWorld& world);

// GenerateWorld(family, seed), written whole to `path` (WriteFileAtomically);
// returns what was written.
GeneratedWorld WriteGeneratedWorld(const std::string& family, uint64_t seed, const std::string& path);

}  // namespace lagr::generate
