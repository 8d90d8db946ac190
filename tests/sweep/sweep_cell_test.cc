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

// A models source cell keeps its memory file; the cells that take its models
// start from it, wait for it (models_source_dir), and have no cell on the
// source world; the placeholders are filled in at launch.
TEST(SweepCellTest, CarriedModelsCellsNameTheirSourceCell) {
  Experiment x;
  x.worlds = {{"quick", "quick"}, {"flat", "flat"}};
  x.modes = {{"learn", {1, 2}}, {"carried", {2}, "learn", ModelsSource{"quick", "learn"}}};
  x.runs = 1;
  const std::vector<SweepCell> cells = ExpandCells(x);
  ASSERT_EQ(cells.size(), 5u);
  EXPECT_EQ(cells[0].dir, "cells/quick/learn/seed-1");
  EXPECT_THAT(cells[0].course_args, ElementsAre("course", "quick", "--mode", "learn", "--seed", "1", "--runs", "1",
                                                "--quiet", "--memory", "{out}/memory.lagrmem"));
  EXPECT_EQ(cells[2].dir, "cells/flat/learn/seed-1");
  EXPECT_THAT(cells[2].course_args, ElementsAre("course", "flat", "--mode", "learn", "--seed", "1", "--runs", "1",
                                                "--quiet"));
  EXPECT_EQ(cells[4].dir, "cells/flat/carried/seed-2");
  EXPECT_EQ(cells[4].models_source_dir, "cells/quick/learn/seed-2");
  EXPECT_THAT(cells[4].course_args,
              ElementsAre("course", "flat", "--mode", "learn", "--seed", "2", "--runs", "1", "--quiet", "--models",
                          "{sweep}/cells/quick/learn/seed-2/memory.lagrmem"));
  const std::vector<SweepCell> back = ParseCellsTsv(CellsTsv(cells), "cells.tsv");
  EXPECT_EQ(back[4].models_source_dir, "cells/quick/learn/seed-2");
  EXPECT_EQ(back[2].models_source_dir, "");
  EXPECT_THAT(LaunchArguments(cells[0], "/tmp/sw/", "/tmp/sw/cells/quick/learn/.seed-1.tmp"),
              ElementsAre("course", "quick", "--mode", "learn", "--seed", "1", "--runs", "1", "--quiet", "--memory",
                          "/tmp/sw/cells/quick/learn/.seed-1.tmp/memory.lagrmem", "--out",
                          "/tmp/sw/cells/quick/learn/.seed-1.tmp"));
  EXPECT_THAT(LaunchArguments(cells[4], "/tmp/sw", "t"),
              ElementsAre("course", "flat", "--mode", "learn", "--seed", "2", "--runs", "1", "--quiet", "--models",
                          "/tmp/sw/cells/quick/learn/seed-2/memory.lagrmem", "--out", "t"));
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
