#include "perception/learner/lbp_riu2.h"

#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "perception/learner/appearance_histograms.h"
#include "perception/learner/pixel_features.h"

namespace lagr::perception {
namespace {

// A grey patch: intensity = the value (0.299 + 0.587 + 0.114 = 1).
struct Patch {
  int width = 0, height = 0;
  std::vector<uint8_t> gray;
  uint8_t& at(int u, int v) { return gray[static_cast<std::size_t>(v) * width + u]; }
  const uint8_t* ptr(int u, int v) const { return &gray[static_cast<std::size_t>(v) * width + u]; }
  std::array<uint8_t, kRiu2Radii> CodesAt(int u, int v) const { return Riu2Codes(ptr(u, v), width); }
  uint8_t SignsAt(int u, int v, int radius_index) const { return Riu2Signs(ptr(u, v), width, radius_index); }
  ImageRgb8 Image() const {
    ImageRgb8 img{width, height, std::vector<uint8_t>(gray.size() * 3)};
    for (std::size_t i = 0; i < gray.size(); ++i) img.data[3 * i] = img.data[3 * i + 1] = img.data[3 * i + 2] = gray[i];
    return img;
  }
};

Patch Flat(int w, int h, uint8_t value) { return {w, h, std::vector<uint8_t>(static_cast<std::size_t>(w) * h, value)}; }

Patch Random(int side, uint64_t seed) {
  Patch p = Flat(side, side, 0);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> value(0, 255);
  for (uint8_t& g : p.gray) g = static_cast<uint8_t>(value(rng));
  return p;
}

// Turned a quarter counter-clockwise on screen: (u, v) goes to (v, side - 1 - u).
Patch QuarterTurn(const Patch& p) {
  Patch q = Flat(p.height, p.width, 0);
  for (int v = 0; v < p.height; ++v)
    for (int u = 0; u < p.width; ++u) q.at(v, p.width - 1 - u) = p.gray[static_cast<std::size_t>(v) * p.width + u];
  return q;
}

// Every pixel with features of the patch, summed as a window would be.
AppearanceHistograms WholeImage(const Patch& patch, TextureFeature texture) {
  FeatureImage f;
  f.Compute(patch.Image(), texture);
  AppearanceHistograms a;
  for (const PixelFeature& x : f.features())
    if (x.valid()) a.Add(x);
  return a;
}

TEST(LbpRiu2Test, CodesOfSignPatternsFollowOjalasRiu2) {
  EXPECT_EQ(Riu2CodeOfSigns(0x00), 0) << "a spot: nothing on the circle reaches the centre";
  EXPECT_EQ(Riu2CodeOfSigns(0xFF), kRiu2Samples) << "flat: every sample reaches the centre";
  EXPECT_EQ(Riu2CodeOfSigns(0b00000111), 3);       // U = 2
  EXPECT_EQ(Riu2CodeOfSigns(0b11000111), 5);       // U = 2 across bit 7 -> bit 0
  EXPECT_EQ(Riu2CodeOfSigns(0b10000001), 2);       // the wrap-around run
  EXPECT_EQ(Riu2CodeOfSigns(0b00010001), kRiu2NonUniform);  // U = 4
  EXPECT_EQ(Riu2CodeOfSigns(0b01010101), kRiu2NonUniform);  // U = 8
  // 58 of the 256 patterns are uniform (P (P - 1) + 2), the rest share bin P + 1.
  int uniform = 0;
  std::array<int, kRiu2Bins> per_code{};
  for (int s = 0; s < 256; ++s) {
    const int c = Riu2CodeOfSigns(static_cast<uint8_t>(s));
    ASSERT_LT(c, kRiu2Bins) << "signs " << s;
    ++per_code[c];
    uniform += c != kRiu2NonUniform;
  }
  EXPECT_EQ(uniform, 58);
  EXPECT_EQ(per_code[0], 1);
  EXPECT_EQ(per_code[4], 8) << "a half-circle run of 4 ones starts at any of 8 places";
  EXPECT_EQ(per_code[kRiu2Samples], 1);
}

TEST(LbpRiu2Test, AFlatPatchIsTheAllOnesUniformCodeAtBothRadii) {
  const Patch p = Flat(5, 5, 77);
  EXPECT_EQ(p.SignsAt(2, 2, 0), 0xFF);
  EXPECT_EQ(p.SignsAt(2, 2, 1), 0xFF) << "the fixed-point bilinear weights sum exactly to the centre's";
  const auto c = p.CodesAt(2, 2);
  EXPECT_EQ(c[0], kRiu2Samples);
  EXPECT_EQ(c[1], kRiu2Samples);
}

// A vertical step: columns 0..2 are 0, columns 3..6 are 100.
Patch Edge() {
  Patch p = Flat(7, 7, 0);
  for (int v = 0; v < 7; ++v)
    for (int u = 3; u < 7; ++u) p.at(u, v) = 100;
  return p;
}

TEST(LbpRiu2Test, AnEdgeGivesTheHandComputedCodes) {
  const Patch p = Edge();
  // On the bright side's first column, (3, 3), both radii: samples p = 0 (right),
  // 1 (up-right), 2 (up), 6 (down), 7 (down-right) see 100 >= 100; p = 4 (left)
  // and p = 5 (down-left) see 0; p = 3 (up-left, R = 1) blends the centre's
  // column (weight 19/64) with the dark one (45/64): 29.7 < 100. Signs 0b11000111,
  // one run of 5 ones: code 5.
  EXPECT_EQ(p.SignsAt(3, 3, 0), 0b11000111);
  EXPECT_EQ(p.SignsAt(3, 3, 1), 0b11000111);
  EXPECT_EQ(p.CodesAt(3, 3)[0], 5);
  EXPECT_EQ(p.CodesAt(3, 3)[1], 5);
  // One column further in, (4, 3): R = 1 sees only bright pixels (all ones,
  // code 8); R = 2 still reaches the dark side: its left sample (column 2) is 0
  // and its up-left one blends column 3 (37/64) with column 2 (27/64): 57.8 < 100.
  EXPECT_EQ(p.SignsAt(4, 3, 0), 0xFF);
  EXPECT_EQ(p.CodesAt(4, 3)[0], 8);
  EXPECT_EQ(p.SignsAt(4, 3, 1), 0b11000111);
  EXPECT_EQ(p.CodesAt(4, 3)[1], 5) << "the larger radius sees the edge a pixel farther: the point of two scales";
  // On the dark side every sample is >= 0: all ones.
  EXPECT_EQ(p.CodesAt(2, 3)[0], 8);
  EXPECT_EQ(p.CodesAt(2, 3)[1], 8);
}

TEST(LbpRiu2Test, ANonUniformPatternGoesToBinPPlusOne) {
  // A horizontal bar through a mid-grey centre: its left and right neighbours
  // are 100, everything else 0. R = 1: ones at p = 0 and p = 4 only (the
  // diagonals blend 50 * 361 + 100 * 855 = 103550 < 50 * 4096), U = 4: bin 9.
  // R = 2 lies outside the bar: nothing reaches 50, code 0 (a spot).
  Patch p = Flat(5, 5, 0);
  p.at(2, 2) = 50;
  p.at(1, 2) = p.at(3, 2) = 100;
  EXPECT_EQ(p.SignsAt(2, 2, 0), 0b00010001);
  EXPECT_EQ(p.CodesAt(2, 2)[0], kRiu2NonUniform);
  EXPECT_EQ(p.CodesAt(2, 2)[1], 0);
}

TEST(LbpRiu2Test, AQuarterTurnLeavesEveryCodeAndTheHistogramsUnchanged) {
  const Patch p = Random(15, 42);
  const Patch q = QuarterTurn(p);
  // Codes pixel by pixel: (u, v) of p is (v, 14 - u) of q.
  int checked = 0;
  for (int v = 2; v < 13; ++v)
    for (int u = 2; u < 13; ++u) {
      ASSERT_EQ(p.CodesAt(u, v), q.CodesAt(v, 14 - u)) << "at (" << u << ", " << v << ")";
      ++checked;
    }
  EXPECT_EQ(checked, 121);
  // The whole images' histograms, through FeatureImage and AppearanceHistograms.
  const AppearanceHistograms hp = WholeImage(p, TextureFeature::kLbpRiu2Multiscale);
  const AppearanceHistograms hq = WholeImage(q, TextureFeature::kLbpRiu2Multiscale);
  EXPECT_EQ(hp.points, 121u);
  EXPECT_EQ(hp.riu2, hq.riu2);
  for (int r = 0; r < kRiu2Radii; ++r) {
    std::string seen;
    for (int b = 0; b < kRiu2Bins; ++b) seen += std::to_string(hp.riu2[r][b]) + " ";
    std::printf("riu2 R=%d histogram of the random patch: %s\n", kRiu2Radius_px[r], seen.c_str());
  }
  // The paper's 3x3 LBP (its bin is the bottom row's pattern) is not invariant:
  // the same turn moves its histogram.
  const AppearanceHistograms lp = WholeImage(p, TextureFeature::kLbp);
  const AppearanceHistograms lq = WholeImage(q, TextureFeature::kLbp);
  EXPECT_NE(lp.bins[kLbp], lq.bins[kLbp]);
}

TEST(LbpRiu2Test, FeatureImageAddsRiu2CodesOnlyWithThatTextureAndDropsTheTwoPixelBorder) {
  const Patch p = Random(9, 7);
  FeatureImage lbp, riu2;
  lbp.Compute(p.Image(), TextureFeature::kLbp);
  riu2.Compute(p.Image(), TextureFeature::kLbpRiu2Multiscale);
  int valid_lbp = 0, valid_riu2 = 0;
  for (int v = 0; v < 9; ++v)
    for (int u = 0; u < 9; ++u) {
      const PixelFeature& a = lbp.at(u, v);
      const PixelFeature& b = riu2.at(u, v);
      EXPECT_FALSE(a.has_riu2()) << "the paper's texture carries no riu2 codes";
      valid_lbp += a.valid();
      valid_riu2 += b.valid();
      const bool inner = u >= 2 && v >= 2 && u < 7 && v < 7;
      EXPECT_EQ(b.valid(), inner) << "(" << u << ", " << v << ")";
      if (!inner) continue;
      ASSERT_TRUE(b.has_riu2());
      EXPECT_EQ(b.riu2, p.CodesAt(u, v));
      EXPECT_EQ(b.bin, a.bin) << "colour, intensity and the paper's LBP are the same in both";
      EXPECT_EQ(b.contrast, a.contrast);
    }
  EXPECT_EQ(valid_lbp, 49);   // 7 x 7 inside the one-pixel border
  EXPECT_EQ(valid_riu2, 25);  // 5 x 5 inside the two-pixel border
}

TEST(LbpRiu2Test, EachRadiusHistogramIsNormalizedToOne) {
  const Patch p = Random(20, 3);
  const AppearanceHistograms a = WholeImage(p, TextureFeature::kLbpRiu2Multiscale);
  ASSERT_EQ(a.points, 16u * 16u);
  const NormalizedAppearance n = Normalize(a);
  for (int r = 0; r < kRiu2Radii; ++r) {
    EXPECT_EQ(std::accumulate(a.riu2[r].begin(), a.riu2[r].end(), 0u), a.points) << "radius " << r;
    const float sum = std::accumulate(n.riu2[r].begin(), n.riu2[r].end(), 0.0f);
    EXPECT_NEAR(sum, 1.0f, 1e-5f) << "radius " << r;
    for (int b = 0; b < kRiu2Bins; ++b)
      EXPECT_NEAR(n.riu2[r][b], static_cast<float>(a.riu2[r][b]) / a.points, 1e-7f) << r << ", " << b;
  }
  // With the paper's texture the riu2 histograms stay empty.
  const AppearanceHistograms b = WholeImage(p, TextureFeature::kLbp);
  EXPECT_EQ(b.points, 18u * 18u);
  for (const auto& h : b.riu2) EXPECT_EQ(std::accumulate(h.begin(), h.end(), 0u), 0u);
}

}  // namespace
}  // namespace lagr::perception
