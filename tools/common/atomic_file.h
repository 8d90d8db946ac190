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
// Throws std::runtime_error naming the path on failure.
void WriteFileAtomically(const std::string& path, std::string_view bytes);
void WriteFileAtomically(const std::string& path, std::span<const uint8_t> bytes);

// Reads a whole file; throws std::runtime_error naming the path when it cannot.
std::string ReadFileToString(const std::string& path);

}  // namespace lagr
