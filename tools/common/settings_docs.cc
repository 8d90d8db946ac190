#include "tools/common/settings_docs.h"

#include <fmt/format.h>

#include "tools/common/config_error.h"

namespace lagr {
namespace {

constexpr const char* kOpen = "<!-- settings: ";
constexpr const char* kOpenEnd = " -->";
constexpr const char* kClose = "<!-- end settings -->";

std::string Cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

// A block's place in a text: [open_begin, body_begin) is the opening marker
// line, [body_begin, close_begin) the body, the closing marker follows.
struct Block {
  std::string id;
  size_t body_begin = 0;
  size_t close_begin = 0;
};

int LineOf(const std::string& text, size_t pos) {
  int line = 1;
  for (size_t i = 0; i < pos && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

std::vector<Block> FindBlocks(const std::string& text, const std::string& file) {
  std::vector<Block> blocks;
  for (size_t at = text.find(kOpen); at != std::string::npos; at = text.find(kOpen, at)) {
    const size_t id_begin = at + std::string(kOpen).size();
    const size_t id_end = text.find(kOpenEnd, id_begin);
    const size_t line_end = text.find('\n', id_begin);
    if (id_end == std::string::npos || line_end == std::string::npos || id_end > line_end) {
      throw ConfigError(fmt::format("{}:{}: a settings marker must be one line '<!-- settings: ID -->'", file,
                                    LineOf(text, at)));
    }
    Block b;
    b.id = text.substr(id_begin, id_end - id_begin);
    b.body_begin = line_end + 1;
    b.close_begin = text.find(kClose, b.body_begin);
    const size_t next_open = text.find(kOpen, b.body_begin);
    if (b.close_begin == std::string::npos || (next_open != std::string::npos && next_open < b.close_begin)) {
      throw ConfigError(fmt::format("{}:{}: settings block '{}' has no '{}'", file, LineOf(text, at), b.id, kClose));
    }
    for (const Block& other : blocks) {
      if (other.id == b.id) {
        throw ConfigError(fmt::format("{}:{}: settings block '{}' appears twice", file, LineOf(text, at), b.id));
      }
    }
    blocks.push_back(b);
    at = b.close_begin;
  }
  return blocks;
}

}  // namespace

std::string MarkdownTable(const SettingsTable& table) {
  std::string out = "| key | unit | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const SettingRow& r : table.rows) {
    out += fmt::format("| `{}` | {} | {} | {} | {} |\n", r.key, r.unit.empty() ? "—" : Cell(r.unit),
                       Cell(r.default_text), Cell(r.range_text), Cell(r.doc));
  }
  return out;
}

std::string PlainListing(const SettingsTable& table) {
  std::string out;
  for (const SettingRow& r : table.rows) {
    const std::string key = table.path.empty() ? r.key : table.path + "." + r.key;
    out += fmt::format("{}: {}  # {}{}: {}\n", key, r.default_text, r.unit.empty() ? "" : r.unit + ", ", r.range_text,
                       r.doc);
  }
  return out;
}

std::string GeneratedBlock(const std::string& id, const std::string& body) {
  return std::string(kOpen) + id + kOpenEnd + "\n" + body + kClose + "\n";
}

std::map<std::string, std::string> ParseGeneratedBlocks(const std::string& text, const std::string& file) {
  std::map<std::string, std::string> out;
  for (const Block& b : FindBlocks(text, file)) out[b.id] = text.substr(b.body_begin, b.close_begin - b.body_begin);
  return out;
}

std::string ReplaceGeneratedBlocks(const std::string& text, const std::map<std::string, std::string>& bodies,
                                   const std::string& file) {
  std::string out;
  size_t copied = 0;
  for (const Block& b : FindBlocks(text, file)) {
    const auto it = bodies.find(b.id);
    if (it == bodies.end()) {
      throw ConfigError(
          fmt::format("{}:{}: settings block '{}' names no settings table", file, LineOf(text, b.body_begin) - 1, b.id));
    }
    out += text.substr(copied, b.body_begin - copied);
    out += it->second;
    copied = b.close_begin;
  }
  out += text.substr(copied);
  return out;
}

}  // namespace lagr
