#include "planner/world_model/memory_file.h"

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/common/atomic_file.h"
#include "tools/common/config_error.h"

namespace lagr::planner {
namespace {

using ::testing::HasSubstr;

class MemoryFileTest : public ::testing::Test {
 protected:
  MemoryFileTest() {
    memory_.world_model.emplace(WorldModelOptions{}, GridGeometry::Covering({-5, -5}, {15, 10}, 2.0, 0.2));
    memory_.world_model->AddObservation({1.0, 2.0}, 0.3f, EvidenceSource::kStereoGeometry);
    memory_.world_model->MarkHit({4.0, 4.0}, EvidenceSource::kBumper);
    memory_.world_model->SetEstimate({3.0, 1.0}, 0.8f, EvidenceSource::kLearnedNear);  // the estimate layer too
    memory_.world_model->MarkDrivenOver({0.0, 0.0}, 0.3, 1.2, 0.7);
    TraversabilityEvidence relief;  // the relief mark (WorldModel::kReliefFlag) too
    relief.cell_estimates = true;
    relief.cells = {{{6.0, 3.0}, 1.0f, EvidenceSource::kStereoGeometry}};
    relief.cells[0].relief = true;
    memory_.world_model->AddEvidence(relief);
    memory_.driven_paths = {Path{{{0, 0}, {1.5, 0.25}, {3.0, 1.0 / 3.0}}}, Path{{{0, 0}, {2, 2}}}};
    memory_.sections["learner/models"] = std::string("\x00\x01\xffmodels", 9);
    file_ = (std::filesystem::temp_directory_path() / "lagr_planner_memory_test.mem").string();
  }
  ~MemoryFileTest() override { std::filesystem::remove(file_); }
  std::string ErrorLoading(const std::string& bytes) {
    WriteFileAtomically(file_, std::string_view(bytes));
    try {
      LoadMemoryFile(file_, WorldModelOptions{});
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  CourseMemory memory_;
  std::string file_;
};

TEST_F(MemoryFileTest, RoundTripsExactly) {
  SaveMemoryFile(file_, memory_);
  const CourseMemory back = LoadMemoryFile(file_, WorldModelOptions{});
  ASSERT_TRUE(back.world_model.has_value());
  EXPECT_TRUE(back.world_model->SameContents(*memory_.world_model));
  EXPECT_EQ(back.world_model->revision(), memory_.world_model->revision());
  EXPECT_EQ(back.driven_paths, memory_.driven_paths);
  EXPECT_EQ(back.sections, memory_.sections);
  EXPECT_EQ(EncodeMemory(back), EncodeMemory(memory_)) << "re-encoding must give the same bytes";
  const auto c = back.world_model->geometry().CellOf({6.0, 3.0});
  EXPECT_TRUE(back.world_model->ObstacleIsRelief(c->ix, c->iy));
}

TEST_F(MemoryFileTest, TruncatedFileIsAClearError) {
  const std::string bytes = EncodeMemory(memory_);
  EXPECT_THAT(ErrorLoading(bytes.substr(0, bytes.size() - 10)),
              HasSubstr(file_ + ": truncated memory file: header says"));
  EXPECT_THAT(ErrorLoading(bytes.substr(0, 12)), HasSubstr("truncated memory file: 12 bytes"));
}

TEST_F(MemoryFileTest, WrongVersionIsAClearError) {
  std::string bytes = EncodeMemory(memory_);
  bytes[8] = 7;  // the u32 version after the 8-byte magic
  EXPECT_THAT(ErrorLoading(bytes), HasSubstr("memory file format version 7, this lagr reads version " + std::to_string(kMemoryFileVersion)));
}

TEST_F(MemoryFileTest, CorruptionAndForeignFilesAreClearErrors) {
  std::string bytes = EncodeMemory(memory_);
  bytes[bytes.size() / 2] ^= 0x40;
  EXPECT_THAT(ErrorLoading(bytes), HasSubstr("corrupt memory file: checksum"));
  EXPECT_THAT(ErrorLoading(std::string(64, 'x')), HasSubstr("not a lagr memory file"));
  EXPECT_THAT(ErrorLoading(""), HasSubstr("truncated"));
}


}  // namespace
}  // namespace lagr::planner
