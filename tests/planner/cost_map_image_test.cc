#include "planner/planning/cost_map_image.h"

#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "tests/planner/planner_test_helpers.h"

namespace lagr::planner {
namespace {

TEST(CostMapImageTest, DrawsCostsLethalAndPathsNorthUp) {
  // 4 m x 2 m at 0.2 m: lethal in the north-east corner, cost 6 in the south-west.
  const CostMap m = testing::RawMap(4, 2).Box(3.0, 1.0, 4, 2, testing::kLethal).Box(0, 0, 1.0, 0.6, 6.0f)
                        .Build(testing::NoInflation());
  const Path planned{{{0.1, 1.9}, {2.5, 1.9}}};
  const std::string file = (std::filesystem::temp_directory_path() / "lagr_cost_map_image_test.png").string();
  WriteCostMapPng(file, m, &planned, nullptr, {1, 6.0});
  const cv::Mat img = cv::imread(file, cv::IMREAD_COLOR);
  std::filesystem::remove(file);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 20);
  EXPECT_EQ(img.rows, 10);
  const cv::Vec3b ne = img.at<cv::Vec3b>(0, 19), sw = img.at<cv::Vec3b>(9, 0), mid = img.at<cv::Vec3b>(6, 10);
  EXPECT_EQ(ne, cv::Vec3b(0, 0, 0)) << "lethal is black, north-east is the top right";
  EXPECT_EQ(sw, cv::Vec3b(0, 0, 255)) << "cost 6 is full red (BGR)";
  EXPECT_EQ(mid, cv::Vec3b(0, 200, 0)) << "free is green";
  EXPECT_EQ(img.at<cv::Vec3b>(0, 5), cv::Vec3b(255, 0, 255)) << "the planned path is magenta along the top row";
}

}  // namespace
}  // namespace lagr::planner
