// Fuzz target: reading a memory file (planner/world_model/memory_file.h
// DecodeMemory: the section table, the world model, the driven paths) and the
// learner's state in it (TraversabilityLearner::LoadState), as `lagr course
// --memory` and `lagr replay --memory` read them. Both formats end in
// checksums a mutation breaks at once, so each input is tried as it is and
// also re-sealed: the memory file's body size and CRC-32, and the learner
// state's payload size and FNV-1a checksum, recomputed for the mutated bytes,
// so that mutations reach the decoders behind the checks.
// Seeds: tests/fuzz/corpus/memory/: a memory file from a short course on a
// small world, and two smaller ones made from it, without the learner's state
// and with an empty learner's (tests/fuzz/make_seeds.sh: LAGR_FUZZ_WRITE_SEEDS=DIR
// with LAGR_FUZZ_MEMORY=FILE writes the three).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "perception/learner/perception_options.h"
#include "perception/learner/traversability_learner.h"
#include "planner/planner_options.h"
#include "planner/world_model/memory_file.h"
#include "tests/fuzz/fuzz_contract.h"
#include "tools/common/atomic_file.h"
#include "tools/common/data_dir.h"
#include "tools/common/hash.h"

namespace {

constexpr const char* kLearnerSection = "perception/learner_state";  // vehicle/onboard/onboard_stack.cc
constexpr size_t kMemoryHeaderBytes = 28;                          // memory_file.h
constexpr size_t kLearnerHeaderBytes = 20;                         // learner_state.cc

struct Readers {
  lagr::planner::WorldModelOptions world_model =
      lagr::planner::PlannerOptions::LoadFile(lagr::DataPath("planner/planner.yaml")).world_model;
  lagr::perception::TraversabilityLearner learner{
      lagr::perception::LoadPerceptionOptions(lagr::DataPath("vehicle/lagr.yaml")),
      lagr::RobotDescription::LoadFile(lagr::DataPath("vehicle/lagr.yaml"))};
};

Readers& State() {
  static Readers readers;
  return readers;
}

template <typename T>
void Poke(std::string& bytes, size_t at, T value) {
  std::memcpy(bytes.data() + at, &value, sizeof(T));
}

// The memory file with its header's body size and CRC made to fit its body.
std::string SealMemory(std::string bytes) {
  if (bytes.size() < kMemoryHeaderBytes) return bytes;
  const std::string_view body = std::string_view(bytes).substr(kMemoryHeaderBytes);
  const uint32_t crc = lagr::Crc32(body);
  Poke<uint64_t>(bytes, 16, body.size());
  Poke<uint32_t>(bytes, 24, crc);
  return bytes;
}

// The learner state with its payload size and checksum made to fit.
std::string SealLearnerState(std::string bytes) {
  if (bytes.size() < kLearnerHeaderBytes + 8) return bytes;
  const size_t payload = bytes.size() - kLearnerHeaderBytes - 8;
  Poke<uint64_t>(bytes, 12, payload);
  const auto* p = reinterpret_cast<const uint8_t*>(bytes.data() + kLearnerHeaderBytes);
  Poke<uint64_t>(bytes, kLearnerHeaderBytes + payload, lagr::Fnv1a64::Of({p, payload}));
  return bytes;
}

void ReadMemory(const std::string& bytes) {
  const lagr::planner::CourseMemory memory =
      lagr::planner::DecodeMemory(bytes, State().world_model, "fuzz.mem");
  const auto it = memory.sections.find(kLearnerSection);
  if (it == memory.sections.end()) return;
  for (const std::string& state : {it->second, SealLearnerState(it->second)}) {
    lagr::fuzz::ExpectOnlyConfigErrors("TraversabilityLearner::LoadState", [&] {
      State().learner.LoadState({reinterpret_cast<const uint8_t*>(state.data()), state.size()});
    });
  }
}

// The seeds, from a memory file a course wrote.
void WriteSeeds(const std::string& dir, const std::string& course_memory) {
  const std::string bytes = lagr::ReadFileToString(course_memory);
  lagr::planner::CourseMemory memory = lagr::planner::DecodeMemory(bytes, State().world_model, course_memory);
  lagr::WriteFileAtomically(dir + "/course.mem", std::string_view(bytes));
  memory.sections.erase(kLearnerSection);
  lagr::planner::SaveMemoryFile(dir + "/planner_only.mem", memory);
  const std::vector<uint8_t> empty = State().learner.SaveState();
  memory.sections[kLearnerSection] = std::string(empty.begin(), empty.end());
  lagr::planner::SaveMemoryFile(dir + "/empty_learner.mem", memory);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)State();
  if (const char* dir = std::getenv("LAGR_FUZZ_WRITE_SEEDS")) {
    WriteSeeds(dir, std::getenv("LAGR_FUZZ_MEMORY") ? std::getenv("LAGR_FUZZ_MEMORY") : "");
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string raw(reinterpret_cast<const char*>(data), size);
  for (const std::string& bytes : {raw, SealMemory(raw)}) {
    lagr::fuzz::ExpectOnlyConfigErrors("DecodeMemory", [&] { ReadMemory(bytes); });
  }
  return 0;
}
