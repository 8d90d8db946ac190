// Shared by the renderer and render-scene tests: minimal hand-built worlds.
#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "sim/world/world.h"

namespace lagr::sim::testing {

// Appends a material to `w` and returns its id.
uint16_t AddMaterial(World& w, const std::string& name, const std::string& texture, const Eigen::Vector3d& rgb,
                     TrueClass true_class);

// A flat 40 m x 40 m terrain at 0.2 m, centred on the origin, of a new "dirt"
// material (ground); returns the dirt material's id.
uint16_t FlatDirtTerrain(World& w);

}  // namespace lagr::sim::testing
