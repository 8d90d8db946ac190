// The memory of one course across runs: the world model, the paths driven,
// and opaque named byte sections that other modules (the learner's models)
// put in. Between runs it stays in memory (CourseMemory); `lagr` saves and
// loads it as a memory file, written whole with WriteFileAtomically.
//
// Format (little-endian), version 1:
//   header (28 bytes): magic "LAGRMEM\0" (8), u32 version, u32 section count,
//                      u64 body size, u32 CRC-32 (IEEE) of the body
//   body: section table, per section: u64 name length, name bytes,
//                      u64 offset (from the start of the payload), u64 size;
//         then the payload (the sections' bytes, back to back).
// Sections "planner/world_model" and "planner/driven_paths" are the planner's;
// every other name is carried through untouched. A wrong magic, a different
// version, a short file or a checksum mismatch is a ConfigError naming the file.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/planning/path.h"
#include "planner/planner_options.h"
#include "planner/world_model/world_model.h"

namespace lagr::planner {

// 2: the world model gained its estimate layer (planner/world_model/world_model.h).
inline constexpr uint32_t kMemoryFileVersion = 2;

struct CourseMemory {
  std::optional<WorldModel> world_model;
  std::vector<Path> driven_paths;                 // one per run, in order
  std::map<std::string, std::string> sections;   // other modules' opaque bytes, by name
};

std::string EncodeMemory(const CourseMemory& memory);
// `source_name` (the file) names every error.
CourseMemory DecodeMemory(std::string_view bytes, const WorldModelOptions& options, const std::string& source_name);

void SaveMemoryFile(const std::string& path, const CourseMemory& memory);
CourseMemory LoadMemoryFile(const std::string& path, const WorldModelOptions& options);

}  // namespace lagr::planner
