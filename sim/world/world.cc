#include "sim/world/world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lagr::sim {

Eigen::Vector3d Lighting::sun_dir_W() const {
  const double az = sun_azimuth_rad, el = sun_elevation_rad;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
}

const Lighting& Course::LightingOfRun(int run) const {
  if (run_lighting.empty()) return lighting;
  const std::size_t k = static_cast<std::size_t>(std::max(run, 1) - 1);
  return run_lighting[std::min(k, run_lighting.size() - 1)];
}

const Material& World::material(const std::string& name) const {
  for (const Material& m : materials) {
    if (m.name == name) return m;
  }
  throw std::out_of_range("world '" + this->name + "' has no material '" + name + "'");
}

}  // namespace lagr::sim
