// docs/worlds.md is the reference for world files: every ```yaml block in it
// must load as a world, its table of built-in materials must match the code,
// and every world shipped in worlds/ must have a section.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/world/heightfield.h"
#include "sim/world/world_loader.h"
#include "tools/common/config_error.h"

namespace lagr::sim {
namespace {

struct DocBlock {
  int line = 0;  // 1-based line of the opening fence
  std::string text;
};

std::string ReadDoc() {
  std::ifstream in(std::string(LAGR_SOURCE_DIR) + "/docs/worlds.md");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<DocBlock> YamlBlocks() {
  std::istringstream in(ReadDoc());
  std::vector<DocBlock> blocks;
  std::string line;
  int n = 0;
  bool inside = false;
  while (std::getline(in, line)) {
    ++n;
    if (!inside && line == "```yaml") {
      inside = true;
      blocks.push_back({n, ""});
    } else if (inside && line == "```") {
      inside = false;
    } else if (inside) {
      blocks.back().text += line + "\n";
    }
  }
  return blocks;
}

TEST(WorldsDocTest, HasExamples) { EXPECT_GE(YamlBlocks().size(), 5u); }

class WorldsDocExampleTest : public ::testing::TestWithParam<DocBlock> {};

TEST_P(WorldsDocExampleTest, LoadsAndBuildsAHeightfield) {
  const DocBlock& b = GetParam();
  const std::string file = fmt::format("docs/worlds.md (block at line {})", b.line);
  try {
    const World w = LoadWorldFromString(b.text, file);
    const Heightfield hf = Heightfield::Build(w);
    EXPECT_GT(hf.nx(), 1);
    EXPECT_FALSE(w.name.empty());
  } catch (const ConfigError& e) {
    ADD_FAILURE() << e.what() << "\n" << b.text;
  }
}

INSTANTIATE_TEST_SUITE_P(Doc, WorldsDocExampleTest, ::testing::ValuesIn(YamlBlocks()),
                         [](const auto& info) { return fmt::format("line{}", info.param.line); });

TEST(WorldsDocTest, BuiltinMaterialTableMatchesTheCode) {
  const std::string doc = ReadDoc();
  for (const Material& m : BuiltinMaterials()) {
    const std::string row = fmt::format("| {} | `{}` | {} | [{:.2f}, {:.2f}, {:.2f}] | {:.2f} | {} | {:.2f} | {:.3f} |", m.id,
                                        m.name, m.texture, m.color_rgb.x(), m.color_rgb.y(), m.color_rgb.z(),
                                        m.color_jitter, m.true_class == TrueClass::kObstacle ? "obstacle" : "ground",
                                        m.friction, m.rolling_resistance);
    EXPECT_NE(doc.find(row), std::string::npos) << "docs/worlds.md lacks the row\n" << row;
  }
}

TEST(WorldsDocTest, EveryShippedWorldHasASection) {
  const std::string doc = ReadDoc();
  for (const auto& e : std::filesystem::directory_iterator(std::string(LAGR_SOURCE_DIR) + "/worlds")) {
    if (e.path().extension() != ".yaml") continue;
    const std::string heading = "### `" + e.path().filename().string() + "`";
    EXPECT_NE(doc.find(heading), std::string::npos) << "docs/worlds.md needs a section " << heading;
  }
}

}  // namespace
}  // namespace lagr::sim
