#include "sim/render/procedural_texture.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace lagr::sim {
namespace {

struct Stats {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double fine_texture = 0;  // mean |intensity difference| to the right neighbour
};

Stats Measure(const ImageRgb8& img) {
  Stats s;
  const int n = img.width * img.height;
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) s.mean[c] += img.data[i * 3 + c] / 255.0;
  }
  s.mean /= n;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x + 1 < img.width; ++x) {
      auto I = [&](int xx) {
        const uint8_t* p = &img.data[(static_cast<size_t>(y) * img.width + xx) * 3];
        return (p[0] + p[1] + p[2]) / (3.0 * 255.0);
      };
      s.fine_texture += std::abs(I(x + 1) - I(x));
    }
  }
  s.fine_texture /= img.height * (img.width - 1);
  return s;
}

TEST(ProceduralTextureTest, SameSeedSameBytesOtherSeedDiffers) {
  const Eigen::Vector3d base(0.4, 0.3, 0.2);
  for (const std::string& kind : TextureKinds()) {
    const ImageRgb8 a = GenerateTexture(kind, base, 7, 64);
    const ImageRgb8 b = GenerateTexture(kind, base, 7, 64);
    const ImageRgb8 c = GenerateTexture(kind, base, 8, 64);
    EXPECT_EQ(a.data, b.data) << kind;
    EXPECT_NE(a.data, c.data) << kind;
  }
}

TEST(ProceduralTextureTest, MeanColourIsTheMaterialColour) {
  const Eigen::Vector3d base(0.45, 0.35, 0.2);
  for (const std::string& kind : TextureKinds()) {
    const Stats s = Measure(GenerateTexture(kind, base, 3, 128));
    EXPECT_NEAR(s.mean.x(), base.x(), 0.05) << kind;
    EXPECT_NEAR(s.mean.y(), base.y(), 0.05) << kind;
    EXPECT_NEAR(s.mean.z(), base.z(), 0.05) << kind;
  }
}

TEST(ProceduralTextureTest, SurfacesDifferInFineTexture) {
  const Eigen::Vector3d base(0.4, 0.4, 0.4);
  const double road = Measure(GenerateTexture("road", base, 1, 128)).fine_texture;
  const double brush = Measure(GenerateTexture("brush", base, 1, 128)).fine_texture;
  const double fence = Measure(GenerateTexture("fence", base, 1, 128)).fine_texture;
  const double mown = Measure(GenerateTexture("mown_grass", base, 1, 128)).fine_texture;
  EXPECT_GT(brush, 1.2 * road) << "brush " << brush << " road " << road;
  EXPECT_GT(fence, 1.2 * road) << "fence " << fence << " road " << road;
  EXPECT_GT(mown, 1.2 * road) << "mown " << mown << " road " << road;
}

TEST(ProceduralTextureTest, TilesSeamlessly) {
  // The step across the wrap seam is like any other step, not a cliff.
  const ImageRgb8 t = GenerateTexture("dirt", Eigen::Vector3d(0.5, 0.4, 0.3), 5, 128);
  double seam = 0, inner = 0;
  for (int y = 0; y < 128; ++y) {
    auto I = [&](int x) { return static_cast<double>(t.data[(y * 128 + x) * 3 + 1]); };
    seam += std::abs(I(127) - I(0));
    inner += std::abs(I(64) - I(63));
  }
  EXPECT_LT(seam, 1.6 * inner + 128) << "seam " << seam << " inner " << inner;
}

TEST(ProceduralTextureTest, BadInputThrows) {
  EXPECT_THROW(GenerateTexture("lava", Eigen::Vector3d(0.5, 0.5, 0.5), 1, 64), std::invalid_argument);
  EXPECT_THROW(GenerateTexture("dirt", Eigen::Vector3d(0.5, 0.5, 0.5), 1, 100), std::invalid_argument);
}

TEST(ProceduralTextureTest, JitterIsADistributionAroundOne) {
  std::mt19937_64 rng(11);
  double sum = 0, sum2 = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double m = JitterMultiplier(0.1, rng).mean();
    sum += m;
    sum2 += m * m;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.0, 0.01);
  EXPECT_NEAR(sd, 0.1, 0.02);
}

}  // namespace
}  // namespace lagr::sim
