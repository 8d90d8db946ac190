#include "sim/render/procedural_texture.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

namespace lagr::sim {
namespace {

// Periodic value noise on a lattice of `period` cells per texture side, so the
// texture tiles. Hashing (not a table) keeps it a pure function of the seed.
class TileNoise {
 public:
  TileNoise(uint64_t seed, int size_px) : seed_(seed), size_(size_px) {}

  // Noise in [0, 1) at texel (x, y) with `cells` lattice cells across the tile.
  double At(double x, double y, int cells, uint64_t octave_salt) const {
    const double fx = x * cells / size_;
    const double fy = y * cells / size_;
    const int ix = static_cast<int>(std::floor(fx));
    const int iy = static_cast<int>(std::floor(fy));
    const double tx = Smooth(fx - ix);
    const double ty = Smooth(fy - iy);
    auto lattice = [&](int i, int j) {
      const uint64_t a = static_cast<uint64_t>(((i % cells) + cells) % cells);
      const uint64_t b = static_cast<uint64_t>(((j % cells) + cells) % cells);
      return Unit(MixSeed(seed_ ^ octave_salt, a * 73856093u ^ b * 19349663u ^ static_cast<uint64_t>(cells) << 40));
    };
    const double v00 = lattice(ix, iy), v10 = lattice(ix + 1, iy);
    const double v01 = lattice(ix, iy + 1), v11 = lattice(ix + 1, iy + 1);
    return (v00 * (1 - tx) + v10 * tx) * (1 - ty) + (v01 * (1 - tx) + v11 * tx) * ty;
  }

  // Fractal sum, normalised to [0, 1): `cells` at the first octave, doubling.
  double Fbm(double x, double y, int cells, int octaves, double persistence = 0.5) const {
    double sum = 0, norm = 0, amp = 1;
    for (int o = 0; o < octaves && cells <= size_; ++o, cells *= 2, amp *= persistence) {
      sum += amp * At(x, y, cells, static_cast<uint64_t>(o + 1) * 0x9E3779B97F4A7C15ull);
      norm += amp;
    }
    return sum / norm;
  }

  // Per-texel white noise in [0, 1).
  double White(int x, int y, uint64_t salt) const {
    return Unit(MixSeed(seed_ ^ salt, static_cast<uint64_t>(y) * 65536u + static_cast<uint64_t>(x)));
  }

 private:
  static double Smooth(double t) { return t * t * (3 - 2 * t); }
  static double Unit(uint64_t h) { return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0); }
  uint64_t seed_;
  int size_;
};

uint8_t ToByte(double v) { return static_cast<uint8_t>(std::clamp(std::lround(v * 255.0), 0L, 255L)); }

// Colour of one texel as a multiplier on the base colour (mean about 1) plus
// an additive tint, per kind.
struct Texel {
  double gain = 1.0;
  Eigen::Vector3d tint = Eigen::Vector3d::Zero();
};

using Generator = Texel (*)(const TileNoise&, int x, int y, int n);

Texel Dirt(const TileNoise& t, int x, int y, int) {
  Texel o;
  o.gain = 0.75 + 0.5 * t.Fbm(x, y, 4, 6) + 0.25 * (t.White(x, y, 1) - 0.5);
  const double pebble = t.At(x, y, 64, 7);
  if (pebble > 0.85) o.gain *= 1.0 + 2.0 * (pebble - 0.85);
  return o;
}

Texel Road(const TileNoise& t, int x, int y, int) {
  Texel o;
  o.gain = 0.9 + 0.12 * t.Fbm(x, y, 8, 4) + 0.15 * (t.White(x, y, 2) - 0.5);
  return o;
}

// Grass: streaks stretched along the texture's v axis (blades), with a
// yellow-green hue field.
Texel Grass(const TileNoise& t, int x, int y, int n, double streak, double amplitude, double yellow) {
  Texel o;
  const double blade = t.At(x * 1.0, y / streak, n / 2, 3);
  o.gain = 1.0 + amplitude * (blade - 0.5) * 2.0 + 0.15 * (t.White(x, y, 4) - 0.5);
  const double hue = t.Fbm(x, y, 4, 3) - 0.5;
  o.tint = yellow * hue * Eigen::Vector3d(0.15, 0.08, -0.05);
  return o;
}
Texel MownGrass(const TileNoise& t, int x, int y, int n) { return Grass(t, x, y, n, 2.0, 0.25, 0.5); }
Texel FieldGrass(const TileNoise& t, int x, int y, int n) { return Grass(t, x, y, n, 4.0, 0.35, 1.0); }
Texel TallGrass(const TileNoise& t, int x, int y, int n) { return Grass(t, x, y, n, 10.0, 0.45, 1.2); }

Texel Brush(const TileNoise& t, int x, int y, int) {
  Texel o;
  const double clump = t.Fbm(x, y, 8, 4);
  const double leaf = t.At(x, y, 48, 5);
  o.gain = (clump < 0.42 ? 0.35 : 0.85 + 0.6 * (leaf - 0.5)) + 0.2 * (t.White(x, y, 6) - 0.5);
  o.tint = (t.At(x, y, 12, 9) - 0.5) * Eigen::Vector3d(0.08, 0.02, -0.02);
  return o;
}

Texel LeafLitter(const TileNoise& t, int x, int y, int) {
  Texel o;
  // Overlapping leaves: cell noise picks a leaf colour per blob.
  const double blob = t.At(x, y, 32, 11);
  const double pick = t.At(x, y, 32, 12);
  o.gain = 0.7 + 0.6 * blob + 0.15 * (t.White(x, y, 13) - 0.5);
  o.tint = (pick - 0.5) * Eigen::Vector3d(0.25, 0.05, -0.08);
  return o;
}

Texel Bark(const TileNoise& t, int x, int y, int n) {
  Texel o;
  const double ridge = t.Fbm(x * 1.0, y / 8.0, n / 8, 3);
  o.gain = (ridge < 0.4 ? 0.45 : 1.1) + 0.2 * (t.White(x, y, 14) - 0.5);
  return o;
}

Texel Canopy(const TileNoise& t, int x, int y, int) {
  Texel o;
  const double leaf = t.Fbm(x, y, 16, 3);
  o.gain = (leaf < 0.45 ? 0.4 : 0.9 + 0.6 * (leaf - 0.45)) + 0.2 * (t.White(x, y, 15) - 0.5);
  o.tint = (t.At(x, y, 8, 16) - 0.5) * Eigen::Vector3d(0.06, 0.04, -0.02);
  return o;
}

// Orange plastic safety fence: a diamond mesh of bright strands with openings
// (kept opaque: the fence is a solid in physics and in truth). Through a real
// fence's openings the field behind shows, dark and mottled, and the strands
// sag and weather unevenly. A perfect lattice over uniform holes is periodic
// (one 6 cm diamond looks like the next) and, once the mesh is finer than a
// pixel, a flat colour: stereo cannot match it (measured on
// tests/data/worlds/e2e_barrier_grass.yaml: 3-4x the range error of grass at
// the same distance, 16-34 % of fence pixels off by more than 0.5 m).
Texel Fence(const TileNoise& t, int x, int y, int n) {
  Texel o;
  const double cell = n / 16.0;
  // Sag: the strands wander by up to a fifth of a diamond.
  const double sag = 0.4 * cell * (t.Fbm(x, y, 4, 2) - 0.5);
  const double u = std::fmod(x + y + 2.0 * n + sag, cell) / cell;
  const double v = std::fmod(x - y + 2.0 * n + sag, cell) / cell;
  const bool strand = u < 0.3 || v < 0.3;
  if (strand) {
    o.gain = 1.25 + 0.5 * (t.Fbm(x, y, 8, 3, 0.6) - 0.5) + 0.1 * (t.White(x, y, 17) - 0.5);
  } else {
    // The field behind, seen through the opening: dark, mottled, greener.
    const double behind = t.Fbm(x, y, 8, 3, 0.6);
    o.gain = 0.15 + 0.8 * behind;
    o.tint = (behind - 0.3) * Eigen::Vector3d(-0.2, 0.3, 1.0);
  }
  return o;
}

Texel Rock(const TileNoise& t, int x, int y, int) {
  Texel o;
  // Grainy, with dark pits: rock has more fine texture than road of the same grey.
  o.gain = 0.7 + 0.6 * t.Fbm(x, y, 4, 7, 0.6) + 0.45 * (t.White(x, y, 18) - 0.5);
  if (t.At(x, y, 64, 23) < 0.2) o.gain *= 0.6;
  return o;
}

Texel Wall(const TileNoise& t, int x, int y, int n) {
  Texel o;
  const int brick_h = n / 8, brick_w = n / 4;
  const int row = y / brick_h;
  const int xs = x + (row % 2) * brick_w / 2;
  const bool mortar = (y % brick_h) < 2 || (xs % brick_w) < 2;
  o.gain = mortar ? 1.35 : 0.9 + 0.2 * t.At(xs / brick_w, row, 64, 19) + 0.1 * (t.White(x, y, 20) - 0.5);
  return o;
}

Texel Bale(const TileNoise& t, int x, int y, int n) {
  Texel o;
  const double straw = t.At(x / 12.0, y * 1.0, n / 2, 21);
  o.gain = 0.8 + 0.45 * straw + 0.15 * (t.White(x, y, 22) - 0.5);
  o.tint = (straw - 0.5) * Eigen::Vector3d(0.08, 0.06, -0.02);
  return o;
}

struct Kind {
  const char* name;
  Generator generate;
};

constexpr Kind kKinds[] = {{"dirt", Dirt},          {"road", Road},
                           {"mown_grass", MownGrass}, {"field_grass", FieldGrass},
                           {"tall_grass", TallGrass}, {"brush", Brush},
                           {"leaf_litter", LeafLitter}, {"bark", Bark},
                           {"canopy", Canopy},      {"fence", Fence},
                           {"rock", Rock},          {"wall", Wall},
                           {"bale", Bale}};

}  // namespace

const std::vector<std::string>& TextureKinds() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const Kind& k : kKinds) v.emplace_back(k.name);
    return v;
  }();
  return names;
}

bool IsTextureKind(const std::string& kind) {
  const auto& k = TextureKinds();
  return std::find(k.begin(), k.end(), kind) != k.end();
}

ImageRgb8 GenerateTexture(const std::string& kind, const Eigen::Vector3d& base_rgb, uint64_t seed, int size_px) {
  if (size_px < 16 || size_px > 2048 || (size_px & (size_px - 1)) != 0) {
    throw std::invalid_argument("texture size " + std::to_string(size_px) + " is not a power of two in [16, 2048]");
  }
  Generator gen = nullptr;
  uint64_t kind_index = 0;
  for (const Kind& k : kKinds) {
    if (kind == k.name) break;
    ++kind_index;
  }
  if (kind_index == std::size(kKinds)) throw std::invalid_argument("unknown texture kind '" + kind + "'");
  gen = kKinds[kind_index].generate;
  const TileNoise noise(MixSeed(seed, 1000 + kind_index), size_px);
  std::vector<Texel> texels(static_cast<size_t>(size_px) * size_px);
  double mean_gain = 0;
  for (int y = 0; y < size_px; ++y) {
    for (int x = 0; x < size_px; ++x) {
      Texel t = gen(noise, x, y, size_px);
      mean_gain += t.gain;
      texels[static_cast<size_t>(y) * size_px + x] = t;
    }
  }
  // Normalise so the texture's mean colour is the material's colour.
  mean_gain /= static_cast<double>(texels.size());
  ImageRgb8 img;
  img.width = img.height = size_px;
  img.data.resize(texels.size() * 3);
  for (size_t i = 0; i < texels.size(); ++i) {
    const Eigen::Vector3d c = base_rgb * (texels[i].gain / mean_gain) + texels[i].tint.cwiseProduct(base_rgb);
    for (int ch = 0; ch < 3; ++ch) img.data[i * 3 + ch] = ToByte(c[ch]);
  }
  return img;
}

Eigen::Vector3f JitterMultiplier(double jitter, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const double brightness = 1.0 + jitter * n(rng);
  Eigen::Vector3f m;
  for (int c = 0; c < 3; ++c) m[c] = static_cast<float>(std::max(0.1, brightness + 0.4 * jitter * n(rng)));
  return m;
}

}  // namespace lagr::sim

namespace lagr::sim {

ImageRgb8 GenerateJitterField(uint64_t seed, int size_px) {
  ImageRgb8 img;
  img.width = img.height = size_px;
  img.data.resize(static_cast<size_t>(size_px) * size_px * 3);
  for (int c = 0; c < 3; ++c) {
    const TileNoise noise(MixSeed(seed, 77 + c), size_px);
    for (int y = 0; y < size_px; ++y) {
      for (int x = 0; x < size_px; ++x) {
        img.data[(static_cast<size_t>(y) * size_px + x) * 3 + c] = ToByte(noise.Fbm(x, y, 4, 2));
      }
    }
  }
  return img;
}

}  // namespace lagr::sim
