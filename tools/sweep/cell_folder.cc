#include "tools/sweep/cell_folder.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "tools/common/atomic_file.h"

namespace lagr::tools {
namespace {

namespace fs = std::filesystem;

fs::path CellPath(const std::string& sweep_dir, const SweepCell& cell) { return fs::path(sweep_dir) / cell.dir; }

std::string CellJson(const SweepCell& cell) {
  const nlohmann::json j = {{"world", cell.world}, {"mode", cell.mode}, {"seed", cell.seed}, {"args", cell.course_args}};
  return j.dump(2) + "\n";
}

std::string HostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "host";
  return name;
}

std::string TemporaryPrefix(const SweepCell& cell) { return fmt::format(".{}.tmp.", fs::path(cell.dir).filename().string()); }

}  // namespace

const char* ToString(CellState state) {
  switch (state) {
    case CellState::kMissing: return "missing";
    case CellState::kComplete: return "complete";
    case CellState::kFailed: return "failed";
    case CellState::kStale: return "stale";
  }
  return "?";
}

CellState ReadCellState(const std::string& sweep_dir, const SweepCell& cell) {
  const fs::path dir = CellPath(sweep_dir, cell);
  std::error_code ec;
  if (fs::is_regular_file(dir / CellResultFile(cell), ec)) {
    if (!fs::is_regular_file(dir / "cell.json", ec)) return CellState::kStale;
    try {
      const nlohmann::json j = nlohmann::json::parse(ReadFileToString((dir / "cell.json").string()));
      return j.at("args").get<std::vector<std::string>>() == cell.course_args ? CellState::kComplete : CellState::kStale;
    } catch (const std::exception&) {
      return CellState::kStale;
    }
  }
  if (fs::is_regular_file(dir / "failed.json", ec)) return CellState::kFailed;
  return CellState::kMissing;
}

std::string MakeTemporaryCellFolder(const std::string& sweep_dir, const SweepCell& cell) {
  static std::atomic<int> counter{0};
  const fs::path parent = CellPath(sweep_dir, cell).parent_path();
  fs::create_directories(parent);
  const fs::path tmp = parent / fmt::format("{}{}.{}.{}", TemporaryPrefix(cell), HostName(), getpid(), counter++);
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  WriteFileAtomically((tmp / "cell.json").string(), std::string_view(CellJson(cell)));
  return tmp.string();
}

void PublishCellFolder(const std::string& sweep_dir, const SweepCell& cell, const std::string& temporary) {
  const fs::path dir = CellPath(sweep_dir, cell);
  std::error_code ec;
  fs::path old;
  if (fs::exists(dir, ec)) {  // a failed attempt's folder: move it aside, then replace it
    old = dir.parent_path() / fmt::format("{}old.{}.{}", TemporaryPrefix(cell), HostName(), getpid());
    fs::remove_all(old);
    fs::rename(dir, old);
  }
  fs::rename(temporary, dir);
  if (!old.empty()) fs::remove_all(old);
}

void RecordCellFailure(const std::string& sweep_dir, const SweepCell& cell, const CellFailure& f,
                       const std::string& temporary) {
  const nlohmann::json j = {{"world", cell.world},
                            {"mode", cell.mode},
                            {"seed", cell.seed},
                            {"args", cell.course_args},
                            {"reason", f.reason},
                            {"exit_status", f.exit_status >= 0 ? nlohmann::json(f.exit_status) : nlohmann::json(nullptr)},
                            {"signal", f.signal},
                            {"timed_out", f.timed_out},
                            {"wall_s", f.wall_s},
                            {"stderr_tail", f.stderr_tail},
                            {"stdout_tail", f.stdout_tail}};
  const fs::path dir = CellPath(sweep_dir, cell);
  std::error_code ec;
  fs::remove(dir / CellResultFile(cell), ec);  // cannot be there (a complete cell is not rerun); keep the rule simple
  WriteFileAtomically((dir / "failed.json").string(), std::string_view(j.dump(2) + "\n"));
  if (!temporary.empty()) fs::remove_all(temporary, ec);
}

void RemoveAbandonedTemporaries(const std::string& sweep_dir, const SweepCell& cell) {
  const fs::path parent = CellPath(sweep_dir, cell).parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) return;
  const std::string prefix = TemporaryPrefix(cell);
  std::vector<fs::path> abandoned;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    if (entry.path().filename().string().rfind(prefix, 0) == 0) abandoned.push_back(entry.path());
  }
  for (const fs::path& p : abandoned) fs::remove_all(p, ec);
}

std::string LastLinesOf(const std::string& text, int count) {
  std::vector<std::string> lines;
  std::size_t end = text.size();
  while (static_cast<int>(lines.size()) < count && end > 0) {
    const std::size_t nl = text.rfind('\n', end - 1);
    const std::size_t start = nl == std::string::npos ? 0 : nl + 1;
    if (end > start) lines.insert(lines.begin(), text.substr(start, end - start));
    if (nl == std::string::npos) break;
    end = nl;
  }
  std::string out;
  for (const std::string& l : lines) {
    if (!out.empty()) out += " | ";
    out += l;
  }
  return out;
}

std::string TailOfFile(const std::string& path, int max_lines) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff keep = std::min<std::streamoff>(size, 8192);
  in.seekg(size - keep);
  std::string text(static_cast<std::size_t>(keep), '\0');
  in.read(text.data(), keep);
  std::vector<std::string> lines;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  if (keep < size && !lines.empty()) lines.erase(lines.begin());  // a partial first line
  std::string out;
  const std::size_t first = lines.size() > static_cast<std::size_t>(max_lines) ? lines.size() - max_lines : 0;
  for (std::size_t i = first; i < lines.size(); ++i) out += lines[i] + "\n";
  return out;
}

}  // namespace lagr::tools
