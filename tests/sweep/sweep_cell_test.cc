// The cell list: order, folders, `lagr course` arguments, and cells.tsv both ways.
#include "tools/sweep/sweep_cell.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/common/config_error.h"

namespace lagr::tools {
namespace {

using ::testing::ElementsAre;

Experiment Small() {
  Experiment x;
  x.worlds = {{"quick", "quick"}, {"mine", "/data/my world.yaml"}};
  x.modes = {{"learn", {1, 2}}, {"geometry", {7}}};
  x.runs = 2;
  x.course_flags = {"--stereo", "ideal"};
  return x;
}

TEST(SweepCellTest, ExpandsWorldMajorWithTheCourseArguments) {
  const std::vector<SweepCell> cells = ExpandCells(Small());
  ASSERT_EQ(cells.size(), 6u);
  EXPECT_EQ(cells[0].dir, "cells/quick/learn/seed-1");
  EXPECT_EQ(cells[2].dir, "cells/quick/geometry/seed-7");
  EXPECT_EQ(cells[5].dir, "cells/mine/geometry/seed-7");
  EXPECT_EQ(cells[5].index, 5);
  EXPECT_THAT(cells[3].course_args, ElementsAre("course", "/data/my world.yaml", "--mode", "learn", "--seed", "1",
                                                "--runs", "2", "--quiet", "--stereo", "ideal"));
}

TEST(SweepCellTest, TsvRoundTrips) {
  const std::vector<SweepCell> cells = ExpandCells(Small());
  const std::vector<SweepCell> back = ParseCellsTsv(CellsTsv(cells), "cells.tsv");
  ASSERT_EQ(back.size(), cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    EXPECT_EQ(back[i].dir, cells[i].dir);
    EXPECT_EQ(back[i].course_args, cells[i].course_args);
    EXPECT_EQ(back[i].seed, cells[i].seed);
    EXPECT_EQ(back[i].mode, cells[i].mode);
  }
}

TEST(SweepCellTest, MalformedTsvNamesTheLine) {
  try {
    ParseCellsTsv("# header\n0\tquick\tlearn\t1\tcells/quick/learn/seed-1\tcourse\tquick\n2\tx\n", "c.tsv");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "c.tsv:3: expected index, world, mode, seed, dir and the lagr arguments, tab-separated");
  }
  EXPECT_THROW(ParseCellsTsv("1\tquick\tlearn\t1\td\tcourse\tquick\n", "c.tsv"), ConfigError);  // out of order
}

}  // namespace
}  // namespace lagr::tools
