// Shared by the renderer and render-scene tests: minimal hand-built worlds.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "sim/render/renderer.h"
#include "sim/world/heightfield.h"
#include "sim/world/world.h"

namespace lagr::sim::testing {

// Appends a material to `w` and returns its id.
uint16_t AddMaterial(World& w, const std::string& name, const std::string& texture, const Eigen::Vector3d& rgb,
                     TrueClass true_class);

// Appends a box solid named `name` of material `material_id`, centred at
// `position_m` on the ground, `size_m` = (x, y, height) metres.
void AddBox(World& w, const std::string& name, uint16_t material_id, const Eigen::Vector2d& position_m,
            const Eigen::Vector3d& size_m);

// A flat 40 m x 40 m terrain at 0.2 m, centred on the origin, of a new "dirt"
// material (ground); returns the dirt material's id.
uint16_t FlatDirtTerrain(World& w);

// A centred pinhole camera of `width` x `height` pixels and this horizontal
// field of view.
PinholeIntrinsics Intrinsics(int width, int height, double hfov_deg = 65);

// A world, its heightfield and a renderer of it (off-screen: DISPLAY is
// unset first), built once for a test suite's fixture.
struct RenderedWorld {
  explicit RenderedWorld(World w, const RendererOptions& options = {});
  World world;
  Heightfield heightfield;
  std::unique_ptr<Renderer> renderer;
};

}  // namespace lagr::sim::testing
