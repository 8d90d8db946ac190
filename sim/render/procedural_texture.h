// Procedural textures: small seeded generators for every surface the world can
// name (dirt, road, mown_grass, field_grass, tall_grass, brush, leaf_litter,
// bark, canopy, fence, rock, wall, bale).
//
// Each generator returns a seamlessly tiling RGB image whose mean colour is the
// material's colour and whose fine structure is characteristic of the surface
// (grain, streaks, clumps, blobs, mesh, bricks), so that materials the learner
// must tell apart differ in the statistics it uses (Shneier et al. §3.1: colour
// ratios R/G and G/B, intensity, and local binary patterns). The noise is a
// periodic value noise, so the result depends only on (kind, colour, seed, size).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vehicle/interface/sensor_msgs.h"
#include "tools/common/seed_stream.h"

namespace lagr::sim {

// The names `Material::texture` may take.
const std::vector<std::string>& TextureKinds();
bool IsTextureKind(const std::string& kind);

// A size_px x size_px tiling texture of `kind` around `base_rgb` (0..1).
// Throws std::invalid_argument for an unknown kind or a size that is not a
// power of two in [16, 2048].
ImageRgb8 GenerateTexture(const std::string& kind, const Eigen::Vector3d& base_rgb, uint64_t seed,
                          int size_px = 256);

// A per-instance colour multiplier with mean 1 and spread `jitter` (0..1),
// varying brightness and slightly hue, so one material is a distribution.
Eigen::Vector3f JitterMultiplier(double jitter, std::mt19937_64& rng);


}  // namespace lagr::sim

namespace lagr::sim {

// A smooth tiling RGB field (mean 0.5 a channel, wavelength size_px / 4) that
// the renderer samples at a coarse world scale to vary ground colour slowly.
ImageRgb8 GenerateJitterField(uint64_t seed, int size_px = 64);

}  // namespace lagr::sim
