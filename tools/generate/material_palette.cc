#include "tools/generate/material_palette.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lagr::generate {

const std::vector<PaletteEntry>& BuiltinPalette() {
  static const std::vector<PaletteEntry> kPalette = {
      {"dirt", {0.46, 0.37, 0.26}, 0.06},        {"road", {0.52, 0.50, 0.46}, 0.04},
      {"mown_grass", {0.30, 0.48, 0.17}, 0.06},  {"field_grass", {0.42, 0.47, 0.22}, 0.07},
      {"leaf_litter", {0.44, 0.31, 0.16}, 0.08}, {"tall_grass", {0.62, 0.64, 0.30}, 0.08},
      {"brush", {0.16, 0.30, 0.10}, 0.08},       {"bark", {0.30, 0.22, 0.15}, 0.05},
      {"canopy", {0.13, 0.33, 0.11}, 0.08},      {"fence", {0.95, 0.42, 0.05}, 0.04},
      {"rock", {0.50, 0.49, 0.47}, 0.06},        {"wall", {0.62, 0.58, 0.53}, 0.04},
      {"bale", {0.82, 0.71, 0.40}, 0.05},
  };
  return kPalette;
}

const std::vector<PaletteEntry>& DryPalette() {
  static const std::vector<PaletteEntry> kPalette = {
      {"mown_grass", {0.53, 0.48, 0.34}, 0.05},  {"field_grass", {0.56, 0.50, 0.35}, 0.06},
      {"tall_grass", {0.60, 0.53, 0.36}, 0.06},  {"brush", {0.40, 0.37, 0.26}, 0.07},
      {"canopy", {0.36, 0.36, 0.23}, 0.08},      {"leaf_litter", {0.50, 0.42, 0.30}, 0.08},
  };
  return kPalette;
}

namespace {

const PaletteEntry* Find(const std::vector<PaletteEntry>& palette, const std::string& name) {
  for (const PaletteEntry& e : palette) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

}  // namespace

std::vector<MaterialOverride> DrawMaterials(GeneratorRandom& random, bool dry, const std::vector<std::string>& names) {
  std::vector<MaterialOverride> out;
  for (const std::string& name : names) {
    if (std::any_of(out.begin(), out.end(), [&](const MaterialOverride& m) { return m.name == name; })) continue;
    const PaletteEntry* entry = dry ? Find(DryPalette(), name) : nullptr;
    if (!entry) entry = Find(BuiltinPalette(), name);
    if (!entry) throw std::invalid_argument("no built-in material " + name);
    const double brightness = 1.0 + random.Uniform(-kMaxBrightnessChange, kMaxBrightnessChange);
    MaterialOverride m;
    m.name = name;
    m.color_jitter = entry->color_jitter;
    for (int c = 0; c < 3; ++c) {
      const double v = entry->color[c] * brightness + random.Uniform(-kMaxChannelShift, kMaxChannelShift);
      m.color[c] = std::clamp(std::round(v * 1000.0) / 1000.0, 0.0, 1.0);
    }
    out.push_back(m);
  }
  return out;
}

}  // namespace lagr::generate
