// Whole-file writes: output goes to a temporary file beside the target, then is
// renamed over it, so a reader never sees a half-written file even if the
// process dies mid-write.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace lagr {

// Writes `bytes` to `path` atomically; creates missing parent directories.
// Throws IoError naming the path on failure.
void WriteFileAtomically(const std::string& path, std::string_view bytes);
void WriteFileAtomically(const std::string& path, std::span<const uint8_t> bytes);

// Creates an output folder and its missing parents; throws IoError naming it.
void CreateOutputDirectory(const std::string& path);

// Reads a whole input file; throws ConfigError naming the path and the reason
// (no such file, a directory, permission denied, a read error) when it cannot.
std::string ReadFileToString(const std::string& path);

}  // namespace lagr
