// `lagr generate FAMILY --seed N --out FILE.yaml`: writes the world that
// course family FAMILY draws from seed N (tools/generate/course_family.h;
// docs/worlds.md, "Generated worlds"): the same family and seed give the same
// bytes. An unknown family or a seed out of range is a ConfigError (status 2).
#include <fmt/format.h>

#include "tools/generate/course_family.h"
#include "tools/generate/seed_split.h"
#include "tools/generate/world_yaml.h"
#include "tools/lagr/command_registry.h"

namespace lagr::tools {
namespace {

CommandRun SetUpGenerate(CLI::App& app) {
  struct Args {
    std::string family;
    uint64_t seed = 1;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  app.add_option("family", args->family,
                 fmt::format("Course family: {}", fmt::join(generate::CourseFamilyNames(), ", ")))
      ->required();
  app.add_option("--seed", args->seed,
                 fmt::format("Generator seed, 0..{} ({}..{} tuning, {}..{} held out)", generate::kMaxGeneratorSeed,
                             generate::SeedSplit::kTuningFirst, generate::SeedSplit::kTuningLast,
                             generate::SeedSplit::kHeldOutFirst, generate::SeedSplit::kHeldOutLast))
      ->required();
  app.add_option("--out", args->out, "World file to write (whole, atomically)")->required();
  return [args]() {
    const generate::GeneratedWorld w = generate::WriteGeneratedWorld(args->family, args->seed, args->out);
    fmt::print("wrote {}: {} ({} seed)\n  layout (start to goal is east, before the course heading): {}\n", args->out, w.spec.name, generate::SeedSplitName(w.seed), w.layout);
    return 0;
  };
}

const bool kRegistered =
    RegisterCommand({"generate", "Write a LAGR-style course world drawn from a family and a seed", &SetUpGenerate});

}  // namespace
}  // namespace lagr::tools
