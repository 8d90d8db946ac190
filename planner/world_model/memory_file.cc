#include "planner/world_model/memory_file.h"

#include <array>
#include <cstring>

#include <fmt/format.h>

#include "tools/common/atomic_file.h"
#include "tools/common/byte_codec.h"
#include "tools/common/config_error.h"
#include "tools/common/hash.h"

namespace lagr::planner {
namespace {

constexpr char kMagic[8] = {'L', 'A', 'G', 'R', 'M', 'E', 'M', '\0'};
constexpr size_t kHeaderBytes = 8 + 4 + 4 + 8 + 4;
constexpr const char* kWorldModelSection = "planner/world_model";
constexpr const char* kDrivenPathsSection = "planner/driven_paths";

std::string EncodePaths(const std::vector<Path>& paths) {
  ByteWriter out;
  out.Put<uint64_t>(paths.size());
  for (const Path& p : paths) {
    out.Put<uint64_t>(p.points_W_m.size());
    for (const auto& q : p.points_W_m) {
      out.Put<double>(q.x());
      out.Put<double>(q.y());
    }
  }
  return out.TakeString();
}

std::vector<Path> DecodePaths(std::string_view bytes) {
  ByteReader again(bytes);
  const uint64_t n = again.Get<uint64_t>();
  if (n > again.remaining() / 8) throw std::out_of_range("count");
  std::vector<Path> paths;
  for (uint64_t i = 0; i < n; ++i) {
    const uint64_t m = again.Get<uint64_t>();
    if (m > again.remaining() / 16) throw std::out_of_range("points");
    Path p;
    p.points_W_m.reserve(m);
    for (uint64_t k = 0; k < m; ++k) {
      const double x = again.Get<double>();
      p.points_W_m.emplace_back(x, again.Get<double>());
    }
    paths.push_back(std::move(p));
  }
  if (again.remaining() != 0) throw std::out_of_range("trailing bytes");
  return paths;
}

}  // namespace

std::string EncodeMemory(const CourseMemory& memory) {
  std::vector<std::pair<std::string, std::string>> sections;
  if (memory.world_model) sections.emplace_back(kWorldModelSection, memory.world_model->Serialize());
  sections.emplace_back(kDrivenPathsSection, EncodePaths(memory.driven_paths));
  for (const auto& [name, bytes] : memory.sections) {
    if (name == kWorldModelSection || name == kDrivenPathsSection)
      throw std::invalid_argument("memory section name '" + name + "' is reserved for the planner");
    sections.emplace_back(name, bytes);
  }
  ByteWriter body;
  uint64_t offset = 0;
  for (const auto& [name, bytes] : sections) {
    body.PutString(name);
    body.Put<uint64_t>(offset);
    body.Put<uint64_t>(bytes.size());
    offset += bytes.size();
  }
  for (const auto& s : sections) body.PutRaw(s.second);
  const std::string body_bytes = body.TakeString();
  ByteWriter out;
  out.PutRaw({kMagic, sizeof(kMagic)});
  out.Put<uint32_t>(kMemoryFileVersion);
  out.Put<uint32_t>(static_cast<uint32_t>(sections.size()));
  out.Put<uint64_t>(body_bytes.size());
  out.Put<uint32_t>(Crc32(body_bytes));
  out.PutRaw(body_bytes);
  return out.TakeString();
}

CourseMemory DecodeMemory(std::string_view bytes, const WorldModelOptions& options, const std::string& name) {
  if (bytes.size() < kHeaderBytes)
    throw ConfigError(fmt::format("{}: truncated memory file: {} bytes, the header alone needs {}", name,
                                  bytes.size(), kHeaderBytes));
  if (std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw ConfigError(fmt::format("{}: not a lagr memory file (bad magic)", name));
  ByteReader header(bytes.substr(8));
  const uint32_t version = header.Get<uint32_t>();
  if (version != kMemoryFileVersion)
    throw ConfigError(fmt::format("{}: memory file format version {}, this lagr reads version {}", name, version,
                                  kMemoryFileVersion));
  const uint32_t count = header.Get<uint32_t>();
  const uint64_t body_size = header.Get<uint64_t>();
  const uint32_t crc = header.Get<uint32_t>();
  const std::string_view body = bytes.substr(kHeaderBytes);
  if (body.size() != body_size)
    throw ConfigError(fmt::format("{}: truncated memory file: header says {} body bytes, file has {}", name,
                                  body_size, body.size()));
  if (Crc32(body) != crc)
    throw ConfigError(fmt::format("{}: corrupt memory file: checksum {:08x}, header says {:08x}", name,
                                  Crc32(body), crc));
  CourseMemory memory;
  try {
    ByteReader table(body);
    struct Entry { std::string name; uint64_t offset, size; };
    std::vector<Entry> entries;
    for (uint32_t i = 0; i < count; ++i) {
      Entry e;
      e.name = table.GetString();
      e.offset = table.Get<uint64_t>();
      e.size = table.Get<uint64_t>();
      entries.push_back(std::move(e));
    }
    const std::string_view payload = body.substr(body.size() - table.remaining());
    for (const Entry& e : entries) {
      if (e.offset > payload.size() || e.size > payload.size() - e.offset)
        throw ConfigError(fmt::format("{}: section '{}' lies outside the file", name, e.name));
      const std::string_view data = payload.substr(e.offset, e.size);
      if (e.name == kWorldModelSection) {
        memory.world_model.emplace(WorldModel::Deserialize(options, data, name));
      } else if (e.name == kDrivenPathsSection) {
        try {
          memory.driven_paths = DecodePaths(data);
        } catch (const std::out_of_range&) {
          throw ConfigError(fmt::format("{}: section '{}' is malformed", name, e.name));
        }
      } else {
        memory.sections.emplace(e.name, std::string(data));
      }
    }
  } catch (const std::out_of_range&) {
    throw ConfigError(fmt::format("{}: truncated section table", name));
  }
  return memory;
}

void SaveMemoryFile(const std::string& path, const CourseMemory& memory) {
  WriteFileAtomically(path, std::string_view(EncodeMemory(memory)));
}

CourseMemory LoadMemoryFile(const std::string& path, const WorldModelOptions& options) {
  std::string bytes;
  try {
    bytes = ReadFileToString(path);
  } catch (const std::runtime_error& e) {
    throw ConfigError(fmt::format("{}: cannot read memory file: {}", path, e.what()));
  }
  return DecodeMemory(bytes, options, path);
}

}  // namespace lagr::planner
