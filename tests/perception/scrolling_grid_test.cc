#include "perception/learner/scrolling_grid.h"

#include <cmath>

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

TEST_F(ScrollingGridTest, CoversFortyMetresAroundTheVehicleCell) {
  // Centre cell 0 covers [0, 0.2); 100 cells either side.
  EXPECT_TRUE(grid_.Find({20.19, -20.0}).has_value());
  EXPECT_FALSE(grid_.Find({20.21, 0.0}).has_value());
  EXPECT_FALSE(grid_.Find({0.0, -20.01}).has_value());
  EXPECT_EQ(grid_.IndexOf({0.29, -0.31}), (CellIndex{1, -2}));
  EXPECT_EQ(grid_.IndexOf({0.0, -0.0001}), (CellIndex{0, -1}));
}

// The world model's grid has its origin on a multiple of its resolution
// (GridGeometry::Covering) and finds a cell by floor((x - origin) / res). At
// the same size every learner cell's centre must land in its own world-model
// cell, never on a boundary, or rounding sends two learner cells to one
// world-model cell and leaves its neighbour unobserved.
TEST_F(ScrollingGridTest, CellCentresFallInsideWorldModelCellsOneToOne) {
  const double res = 0.2, origin = -1234 * res;
  int mismatches = 0, first_bad = 0;
  for (int ix = -3000; ix <= 3000; ++ix) {
    const double x = grid_.CenterOf({ix, 0}).x();
    const int wm = static_cast<int>(std::floor((x - origin) / res));
    if (wm != ix + 1234 && mismatches++ == 0) first_bad = ix;
    if (grid_.IndexOf({x, 0.0}).ix != ix && mismatches++ == 0) first_bad = ix;
  }
  EXPECT_EQ(mismatches, 0) << "first at learner cell " << first_bad;
}

TEST_F(ScrollingGridTest, ScrollingForgetsCellsThatLeaveAndNewCellsStartEmpty) {
  Mark({-19.0, 0.0}, 7);  // will scroll off when the vehicle moves 2 m east
  Mark({5.0, 3.0}, 9);    // stays on the map
  const std::size_t cleared = grid_.ScrollTo({2.0, 0.0});
  EXPECT_EQ(cleared, 10u * 201u);
  EXPECT_FALSE(grid_.Find({-19.0, 0.0}).has_value());
  EXPECT_EQ(ValueAt({5.0, 3.0}), 9);
  // The slot that held x = -19 now holds x = 21.2 to 21.4, and it starts empty.
  EXPECT_EQ(ValueAt({21.3, 0.0}), 0);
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
