// Fuzz target: the world loader (sim::LoadWorldFromString, docs/worlds.md) on
// arbitrary bytes, and for a world it accepts that is small enough to build in
// a moment, the heightfield and the true map built from it, as `lagr check`
// does. Seeds: worlds/, tests/data/worlds/, tests/data/bad_worlds/ and
// tests/fuzz/corpus/world/ (docs/fuzzing.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/truth/ground_truth.h"
#include "sim/world/heightfield.h"
#include "sim/world/world_loader.h"
#include "tests/fuzz/fuzz_contract.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  lagr::fuzz::ExpectOnlyConfigErrors("LoadWorldFromString", [&] {
    const lagr::sim::World world = lagr::sim::LoadWorldFromString(text, "fuzz.yaml");
    const lagr::sim::TerrainSpec& t = world.terrain;
    const Eigen::Vector2d extent_m = t.max_m - t.min_m;
    const double vertices = (extent_m.x() / t.resolution_m + 1) * (extent_m.y() / t.resolution_m + 1);
    // The shipped worlds have up to 250,000 vertices, which take tens of
    // milliseconds to build: only small worlds are built, to keep the fuzzer quick.
    if (vertices > 40000) return;
    const lagr::sim::Heightfield heightfield = lagr::sim::Heightfield::Build(world);
    const lagr::sim::TrueMapOptions options;
    if (extent_m.x() * extent_m.y() / (options.cell_m * options.cell_m) > 250000) return;
    const lagr::sim::TrueMap truth = lagr::sim::TrueMap::Build(world, heightfield, options);
    (void)truth.CountObstacleCells();
  });
  return 0;
}
