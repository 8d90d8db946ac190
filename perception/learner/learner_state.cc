// Serialization of the learner's whole state (TraversabilityLearner::SaveState
// and LoadState): the model library, the occupancy grid's non-empty cells and
// the clocks, so that a course runner can keep what was learned between runs
// in its memory file and a restored learner continues bit-identically.
//
// Format (little-endian, values bit-exact via lagr::ByteWriter):
//   8 bytes  magic "LAGRLRN\0"
//   u32      version (kLearnerStateVersion)
//   u64      payload size in bytes
//   payload  texture (u8: 0 lbp, 1 lbp_riu2_multiscale; from version 4), grid
//            side, cell size, centre, clocks, ModelLibrary::Save, cells
//   u64      FNV-1a 64 checksum of the payload
// Version 3 (before the texture choice) reads as texture lbp: its bytes are
// version 4's without the texture byte. Version 5 adds each cell's
// relief_total (u32, after obstacle_total); versions 3 and 4 read it as 0
// (their cells' points are counted as not relief until seen again). A short blob, a wrong magic or
// version, a bad checksum, a texture other than the options', or (for
// LoadState) a grid that does not match the options is a ConfigError naming
// what is wrong.
// LoadModels reads the same blob and keeps only the library and the failed
// probes: the cells and the grid centre are world positions of the course the
// state was saved on, and the clocks its simulation times.
#include <array>
#include <cstring>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "perception/learner/traversability_learner.h"
#include "tools/common/byte_codec.h"
#include "tools/common/config_error.h"
#include "tools/common/hash.h"

namespace lagr::perception {
namespace {

constexpr std::array<uint8_t, 8> kMagic = {'L', 'A', 'G', 'R', 'L', 'R', 'N', 0};
constexpr uint32_t kLearnerStateVersion = 5;  // 2: cells keep sent_felt; 3: failed probes; 4: texture; 5: relief_total
constexpr uint32_t kOldestReadableVersion = 3;
constexpr std::size_t kHeaderBytes = 8 + 4 + 8;

void PutCell(ByteWriter& w, const LearnerCell& c, TextureFeature texture) {
  PutAppearance(w, c.acc, texture);
  w.Put(c.ground_total);
  w.Put(c.obstacle_total);
  w.Put(c.relief_total);
  w.Put<int32_t>(c.model_id);
  w.Put(c.experience);
  w.Put(c.experience_probability);
  w.Put(c.sent_probability);
  w.Put(c.sent_source);
  w.Put<uint8_t>(c.sent_felt ? 1 : 0);
}

LearnerCell GetCell(ByteReader& r, TextureFeature texture, uint32_t version) {
  LearnerCell c;
  c.acc = GetAppearance(r, texture);
  c.ground_total = r.Get<uint32_t>();
  c.obstacle_total = r.Get<uint32_t>();
  if (version >= 5) {
    c.relief_total = r.Get<uint32_t>();
    if (c.relief_total > c.obstacle_total) throw ConfigError("a cell has more relief points than obstacle points");
  }
  c.model_id = r.Get<int32_t>();
  c.experience = r.Get<CellExperience>();
  if (static_cast<uint8_t>(c.experience) > 2) throw ConfigError("a cell has an unknown experience kind");
  c.experience_probability = r.Get<float>();
  c.sent_probability = r.Get<float>();
  c.sent_source = r.Get<EvidenceSource>();
  if (static_cast<uint8_t>(c.sent_source) > 6) throw ConfigError("a cell has an unknown evidence source");
  c.sent_felt = r.Get<uint8_t>() != 0;
  return c;
}

}  // namespace

// GCC 12 misreports vector::insert into a fresh ByteWriter as an overflow
// (-Wstringop-overflow false positive, GCC bug 106199); the code is correct.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-overflow"
std::vector<uint8_t> TraversabilityLearner::SaveState() const {
  ByteWriter p;
  p.Put<uint8_t>(options_.texture == TextureFeature::kLbp ? 0 : 1);
  p.Put<int32_t>(grid_.cells_per_side());
  p.Put(grid_.cell_size_m());
  p.Put<int32_t>(grid_.center().ix);
  p.Put<int32_t>(grid_.center().iy);
  p.Put<uint8_t>(have_swept_ ? 1 : 0);
  p.Put(last_sweep_t_s_);
  p.Put<uint8_t>(bumper_was_pressed_ ? 1 : 0);
  p.Put(failed_probes_);
  library_.Save(p);
  uint32_t count = 0;
  for (std::size_t s = 0; s < grid_.size(); ++s) count += grid_.slot(s).has_data() || !grid_.slot(s).acc.empty();
  p.Put(count);
  for (std::size_t s = 0; s < grid_.size(); ++s) {
    const LearnerCell& c = grid_.slot(s);
    if (!c.has_data() && c.acc.empty()) continue;
    p.Put<uint32_t>(static_cast<uint32_t>(s));
    PutCell(p, c, options_.texture);
  }

  ByteWriter out;
  for (uint8_t b : kMagic) out.Put(b);
  out.Put(kLearnerStateVersion);
  out.PutBytes(p.bytes());  // the u64 payload size, then the payload
  out.Put(Fnv1a64::Of(p.bytes()));
  std::vector<uint8_t> bytes = out.TakeBytes();
  return bytes;
}
#pragma GCC diagnostic pop

// A saved state, decoded and checked, not yet committed. The grid is kept
// as its dimensions and its stored cells, never allocated at the size the
// file states: a file's numbers are not trusted with memory.
struct TraversabilityLearner::DecodedState {
  int cells_per_side = 0;
  double cell_size_m = 0.0;
  CellIndex centre;
  std::vector<std::pair<uint32_t, LearnerCell>> cells;  // (slot, cell), slots < cells_per_side^2
  ModelLibrary library;
  bool have_swept = false;
  double last_sweep_t_s = 0.0;
  bool bumper_was_pressed = false;
  uint32_t failed_probes = 0;
};

TraversabilityLearner::DecodedState TraversabilityLearner::DecodeState(std::span<const uint8_t> bytes) const {
  const auto fail = [](const std::string& what) { throw ConfigError("learner state: " + what); };
  if (bytes.size() < kHeaderBytes)
    fail(fmt::format("truncated: {} bytes, shorter than the {}-byte header", bytes.size(), kHeaderBytes));
  if (std::memcmp(bytes.data(), kMagic.data(), kMagic.size()) != 0) fail("not a learner state (bad magic)");
  ByteReader header(bytes.subspan(8));
  const uint32_t version = header.Get<uint32_t>();
  if (version < kOldestReadableVersion || version > kLearnerStateVersion)
    fail(fmt::format("version {} is not supported (this build reads versions {} to {})", version,
                     kOldestReadableVersion, kLearnerStateVersion));
  const uint64_t payload_size = header.Get<uint64_t>();
  if (payload_size > bytes.size() - kHeaderBytes || bytes.size() - kHeaderBytes - payload_size < 8)
    fail(fmt::format("truncated: {} bytes, the header announces {}", bytes.size(), kHeaderBytes + payload_size + 8));
  if (bytes.size() != kHeaderBytes + payload_size + 8)
    fail(fmt::format("{} trailing bytes after the checksum", bytes.size() - kHeaderBytes - payload_size - 8));
  const auto payload = bytes.subspan(kHeaderBytes, payload_size);
  uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + kHeaderBytes + payload_size, 8);
  if (stored != Fnv1a64::Of(payload)) fail("checksum mismatch (corrupt data)");

  try {
    ByteReader r(payload);
    TextureFeature texture = TextureFeature::kLbp;
    if (version >= 4) {
      const uint8_t t = r.Get<uint8_t>();
      if (t > 1) fail(fmt::format("unknown texture {}", t));
      texture = t == 0 ? TextureFeature::kLbp : TextureFeature::kLbpRiu2Multiscale;
    }
    if (texture != options_.texture)
      fail(fmt::format("learned with texture {}; the options say {}", TextureName(texture),
                       TextureName(options_.texture)));
    const int n = r.Get<int32_t>();
    const double size = r.Get<double>();
    if (n < 1 || n % 2 == 0 || !(size > 0.0))
      fail(fmt::format("a {} x {} grid of {} m cells is not a grid", n, n, size));
    const uint64_t slots = static_cast<uint64_t>(n) * static_cast<uint64_t>(n);
    CellIndex centre;
    centre.ix = r.Get<int32_t>();
    centre.iy = r.Get<int32_t>();
    const bool have_swept = r.Get<uint8_t>() != 0;
    const double last_sweep = r.Get<double>();
    const bool bumper = r.Get<uint8_t>() != 0;
    const uint32_t failed_probes = r.Get<uint32_t>();
    ModelLibrary library(options_);
    library.Load(r);
    const uint32_t count = r.Get<uint32_t>();
    if (count > slots) fail(fmt::format("{} cells in a grid of {}", count, slots));
    // Each stored cell takes bytes of the payload, so the list grows only as
    // far as the payload is real; a false count runs out of bytes first.
    std::vector<std::pair<uint32_t, LearnerCell>> cells;
    for (uint32_t k = 0; k < count; ++k) {
      const uint32_t s = r.Get<uint32_t>();
      if (s >= slots) fail(fmt::format("cell slot {} outside the grid", s));
      LearnerCell cell = GetCell(r, texture, version);
      if (cell.model_id >= library.next_id())
        fail(fmt::format("a cell links to model {}, which never existed", cell.model_id));
      cells.emplace_back(s, std::move(cell));
    }
    if (!r.at_end()) fail(fmt::format("{} unread bytes in the payload", r.remaining()));
    return DecodedState{n, size, centre, std::move(cells), std::move(library), have_swept, last_sweep, bumper,
                        failed_probes};
  } catch (const std::out_of_range&) {
    fail("truncated payload");
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    if (what.rfind("learner state: ", 0) == 0) throw;
    fail(what);
  }
  throw std::logic_error("unreachable");
}

void TraversabilityLearner::LoadState(std::span<const uint8_t> bytes) {
  DecodedState state = DecodeState(bytes);
  if (state.cells_per_side != options_.grid_cells || state.cell_size_m != options_.cell_size_m)
    throw ConfigError(fmt::format("learner state: saved with a {0} x {0} grid of {1} m cells; the options say "
                                  "{2} x {2} of {3} m",
                                  state.cells_per_side, state.cell_size_m, options_.grid_cells,
                                  options_.cell_size_m));
  ScrollingGrid<LearnerCell> grid(options_.grid_cells, options_.cell_size_m);
  grid.SetCenterForRestore(state.centre);
  for (auto& [s, cell] : state.cells) grid.slot(s) = std::move(cell);
  grid_ = std::move(grid);
  library_.swap(state.library);
  active_slots_.clear();
  for (std::size_t s = 0; s < grid_.size(); ++s) {
    LearnerCell& c = grid_.slot(s);
    c.listed = c.has_data();
    if (c.listed) active_slots_.push_back(static_cast<uint32_t>(s));
  }
  have_swept_ = state.have_swept;
  last_sweep_t_s_ = state.last_sweep_t_s;
  bumper_was_pressed_ = state.bumper_was_pressed;
  failed_probes_ = state.failed_probes;
}

void TraversabilityLearner::LoadModels(std::span<const uint8_t> bytes) {
  DecodedState state = DecodeState(bytes);
  library_.swap(state.library);
  failed_probes_ = state.failed_probes;
  ForgetMap();
}

}  // namespace lagr::perception
