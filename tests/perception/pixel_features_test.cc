#include "perception/learner/pixel_features.h"

#include <gtest/gtest.h>

namespace lagr::perception {
namespace {

TEST(PixelFeaturesTest, PaperFigure3NeighbourhoodGivesLbp90AndContrast13_25) {
  const LbpResult r = ComputeLbp({12, 25, 13, 33, 15, 17, 10, 18, 5});
  EXPECT_EQ(r.lbp, 90) << "binary " << r.lbp;
  EXPECT_NEAR(r.contrast, 13.25, 1e-12);
}

TEST(PixelFeaturesTest, UniformNeighbourhoodHasNoTextureAndNoContrast) {
  const LbpResult r = ComputeLbp({7, 7, 7, 7, 7, 7, 7, 7, 7});
  EXPECT_EQ(r.lbp, 0);
  EXPECT_NEAR(r.contrast, 0.0, 1e-12);
}

TEST(PixelFeaturesTest, AllNeighboursAboveSetEveryBitAndUseTheCentreForTheEmptySide) {
  const LbpResult r = ComputeLbp({20, 20, 20, 20, 10, 20, 20, 20, 20});
  EXPECT_EQ(r.lbp, 255);
  EXPECT_NEAR(r.contrast, 10.0, 1e-12);  // mean above 20 minus the centre 10
}

TEST(PixelFeaturesTest, RatioMappingIsTheDocumentedLogScale) {
  EXPECT_EQ(RatioToByte(100, 100), 128);
  EXPECT_EQ(RatioToByte(201, 100), 192);  // (202 / 101) = 2 exactly
  EXPECT_EQ(RatioToByte(100, 201), 64);
  EXPECT_EQ(RatioToByte(255, 0), 255);    // clamped
  EXPECT_EQ(RatioToByte(0, 255), 0);
  EXPECT_EQ(ByteToBin(RatioToByte(100, 100)), 4);
}

TEST(PixelFeaturesTest, IntensityIsTheWeightedSum) {
  EXPECT_EQ(Intensity(255, 255, 255), 255);
  EXPECT_EQ(Intensity(100, 0, 0), 29);   // 29.9 floored
  EXPECT_EQ(Intensity(0, 100, 0), 58);   // 58.7
  EXPECT_EQ(Intensity(0, 0, 100), 11);   // 11.4
}

TEST(PixelFeaturesTest, FeatureImageBinsEveryInteriorPixelAndSkipsTheBorder) {
  ImageRgb8 img{5, 4, std::vector<uint8_t>(5 * 4 * 3)};
  for (int i = 0; i < 20; ++i) {
    img.data[3 * i] = 200;      // R
    img.data[3 * i + 1] = 100;  // G
    img.data[3 * i + 2] = 50;   // B
  }
  FeatureImage f;
  f.Compute(img);
  EXPECT_FALSE(f.at(0, 0).valid());
  EXPECT_FALSE(f.at(4, 2).valid());
  const PixelFeature& p = f.at(2, 2);
  ASSERT_TRUE(p.valid());
  EXPECT_EQ(p.bin[kRg], ByteToBin(RatioToByte(200, 100)));
  EXPECT_EQ(p.bin[kGb], ByteToBin(RatioToByte(100, 50)));
  EXPECT_EQ(p.bin[kIntensity], ByteToBin(Intensity(200, 100, 50)));
  EXPECT_EQ(p.bin[kLbp], 0);
  EXPECT_FLOAT_EQ(p.contrast, 0.0f);
}

TEST(PixelFeaturesTest, ContrastIsScaledToZeroOne) {
  ImageRgb8 img{3, 3, std::vector<uint8_t>(27)};
  const uint8_t g[9] = {12, 25, 13, 33, 15, 17, 10, 18, 5};
  for (int i = 0; i < 9; ++i) img.data[3 * i] = img.data[3 * i + 1] = img.data[3 * i + 2] = g[i];
  FeatureImage f;
  f.Compute(img);
  EXPECT_NEAR(f.at(1, 1).contrast, 13.25 / 255.0, 1e-6);
  EXPECT_EQ(f.at(1, 1).bin[kLbp], 90 >> 5);
}

}  // namespace
}  // namespace lagr::perception
