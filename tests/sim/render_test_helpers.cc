#include "tests/sim/render_test_helpers.h"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <utility>

namespace lagr::sim::testing {

uint16_t AddMaterial(World& w, const std::string& name, const std::string& texture, const Eigen::Vector3d& rgb,
                     TrueClass true_class) {
  Material m;
  m.name = name;
  m.texture = texture;
  m.color_rgb = rgb;
  m.true_class = true_class;
  m.id = static_cast<uint16_t>(w.materials.size());
  w.materials.push_back(m);
  return m.id;
}

void AddBox(World& w, const std::string& name, uint16_t material_id, const Eigen::Vector2d& position_m,
            const Eigen::Vector3d& size_m) {
  SolidObstacle s;
  s.name = name;
  s.kind = SolidKind::kBox;
  s.position_m = position_m;
  s.size_m = size_m;
  s.material = w.materials.at(material_id).name;
  s.material_id = material_id;
  w.solids.push_back(s);
}

uint16_t FlatDirtTerrain(World& w) {
  const uint16_t dirt = AddMaterial(w, "dirt", "dirt", {0.45, 0.36, 0.26}, TrueClass::kGround);
  w.terrain.min_m = {-20, -20};
  w.terrain.max_m = {20, 20};
  w.terrain.resolution_m = 0.2;
  w.terrain.base_material = "dirt";
  w.terrain.base_material_id = dirt;
  return dirt;
}

PinholeIntrinsics Intrinsics(int width, int height, double hfov_deg) {
  PinholeIntrinsics K;
  K.width = width;
  K.height = height;
  K.fx_px = K.fy_px = 0.5 * width / std::tan(0.5 * hfov_deg * std::numbers::pi / 180);
  K.cx_px = 0.5 * (width - 1);
  K.cy_px = 0.5 * (height - 1);
  return K;
}

RenderedWorld::RenderedWorld(World w, const RendererOptions& options)
    : world(std::move(w)), heightfield(Heightfield::Build(world)) {
  unsetenv("DISPLAY");
  renderer = std::make_unique<Renderer>(world, heightfield, options);
}

}  // namespace lagr::sim::testing
