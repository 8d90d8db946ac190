// MaterialPalette: the colours a generated world gives the built-in materials.
// Each stays near its built-in colour (sim/world/world_loader.cc's table, which
// the generator tests compare this one with): a common brightness factor and a
// small shift per channel, so that what the learner must tell apart stays apart.
// The dry variant starts from the dry colours of the paper's Test 9 (worlds/
// lane.yaml), where vegetation and ground differ little in colour.
#pragma once

#include <string>
#include <vector>

#include "tools/generate/generator_random.h"
#include "tools/generate/world_spec.h"

namespace lagr::generate {

struct PaletteEntry {
  std::string name;
  Rgb color{};
  double color_jitter = 0.05;
};

// The built-in materials' names, mean colours and jitters, in id order.
const std::vector<PaletteEntry>& BuiltinPalette();
// The dry variant's colours of the materials it changes (the rest keep theirs).
const std::vector<PaletteEntry>& DryPalette();

// The largest shift of one channel from the palette's colour, and of brightness.
inline constexpr double kMaxChannelShift = 0.025;
inline constexpr double kMaxBrightnessChange = 0.07;

// An override for each material in `names` (built-in names; each once), coloured near
// the dry palette when `dry` (where it has the material), else near the
// built-in palette.
std::vector<MaterialOverride> DrawMaterials(GeneratorRandom& random, bool dry, const std::vector<std::string>& names);

}  // namespace lagr::generate
