#include "perception/scrolling_grid.h"

#include <gtest/gtest.h>

namespace lagr::perception {
namespace {

struct Counter {
  int value = 0;
};

class ScrollingGridTest : public ::testing::Test {
 protected:
  ScrollingGrid<Counter> grid_{201, 0.2};
  void Mark(const Eigen::Vector2d& p, int v) { grid_.at(*grid_.Find(p)).value = v; }
  int ValueAt(const Eigen::Vector2d& p) { return grid_.at(*grid_.Find(p)).value; }
};

TEST_F(ScrollingGridTest, CoversFortyMetresCentredOnTheVehicle) {
  EXPECT_TRUE(grid_.Find({20.09, -20.09}).has_value());
  EXPECT_FALSE(grid_.Find({20.11, 0.0}).has_value());
  EXPECT_EQ(grid_.IndexOf({0.29, -0.31}), (CellIndex{1, -2}));
}

TEST_F(ScrollingGridTest, ScrollingForgetsCellsThatLeaveAndNewCellsStartEmpty) {
  Mark({-19.0, 0.0}, 7);  // will scroll off when the vehicle moves 2 m east
  Mark({5.0, 3.0}, 9);    // stays on the map
  const std::size_t cleared = grid_.ScrollTo({2.0, 0.0});
  EXPECT_EQ(cleared, 10u * 201u);
  EXPECT_FALSE(grid_.Find({-19.0, 0.0}).has_value());
  EXPECT_EQ(ValueAt({5.0, 3.0}), 9);
  // The slot that held x = -19 now holds x = 21.2, and it starts empty.
  EXPECT_EQ(ValueAt({21.2 - 0.2 * 0, 0.0}), 0);
  // Coming back does not bring the forgotten cell back.
  grid_.ScrollTo({0.0, 0.0});
  EXPECT_EQ(ValueAt({-19.0, 0.0}), 0);
  EXPECT_EQ(ValueAt({5.0, 3.0}), 9);
}

TEST_F(ScrollingGridTest, NorthSouthScrollingClearsRows) {
  Mark({0.0, 19.9}, 4);
  grid_.ScrollTo({0.0, -1.0});
  EXPECT_FALSE(grid_.Find({0.0, 19.9}).has_value());
  grid_.ScrollTo({0.0, 0.0});
  EXPECT_EQ(ValueAt({0.0, 19.9}), 0);
}

TEST_F(ScrollingGridTest, AJumpFartherThanTheMapClearsEverything) {
  Mark({1.0, 1.0}, 3);
  EXPECT_EQ(grid_.ScrollTo({100.0, 0.0}), grid_.size());
  grid_.ScrollTo({0.0, 0.0});
  EXPECT_EQ(ValueAt({1.0, 1.0}), 0);
}

TEST_F(ScrollingGridTest, SlotsMapBackToTheirCells) {
  grid_.ScrollTo({-33.3, 12.7});
  const CellIndex c = grid_.IndexOf({-30.0, 20.0});
  ASSERT_TRUE(grid_.Contains(c));
  EXPECT_EQ(grid_.IndexOfSlot(grid_.StorageIndex(c)), c);
}

}  // namespace
}  // namespace lagr::perception
