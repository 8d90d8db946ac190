#include "sim/world/world.h"

#include <stdexcept>

namespace lagr::sim {

const Material& World::material(const std::string& name) const {
  for (const Material& m : materials) {
    if (m.name == name) return m;
  }
  throw std::out_of_range("world '" + this->name + "' has no material '" + name + "'");
}

}  // namespace lagr::sim
