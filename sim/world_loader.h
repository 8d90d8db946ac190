// Loading and validating worlds/*.yaml (see docs/worlds.md for every key).
//
// A bad world fails here, before anything is built, with a ConfigError naming
// the file, the line and the key: unknown key, wrong type, value out of range,
// missing asset, polygon outside the terrain or self-intersecting, unknown
// material, start or goal inside an obstacle.
#pragma once

#include <string>

#include "sim/world.h"

namespace lagr::sim {

// Reads and validates a world file. Relative asset paths are resolved against
// the repository's assets/ folder, then against the world file's folder.
World LoadWorld(const std::string& path);

// The same from YAML text (tests, documentation examples); `file` names it in errors.
World LoadWorldFromString(const std::string& yaml_text, const std::string& file);

// Resolves a world argument as the `lagr` program takes it: a path to a file, or
// a bare name such as "barrier" meaning worlds/barrier.yaml in the repository.
std::string ResolveWorldPath(const std::string& name_or_path);

}  // namespace lagr::sim
