// The settings tables (tools/common/settings.h) as Markdown and as a plain
// listing, and the generated blocks of docs/*.md that hold them:
//
//   <!-- settings: planner.follower -->
//   | key | unit | default | range | meaning |
//   ...
//   <!-- end settings -->
//
// `lagr settings --markdown` prints every table in such a block;
// `lagr settings --update-docs` rewrites the blocks of the docs, and a test
// checks that the docs hold exactly what the declarations say.
#pragma once

#include <map>
#include <string>

#include "tools/common/settings.h"

namespace lagr {

std::string MarkdownTable(const SettingsTable& table);
// One line per setting: "path.key: default  # unit, range: meaning".
std::string PlainListing(const SettingsTable& table);

// `body` inside the block markers for `id`.
std::string GeneratedBlock(const std::string& id, const std::string& body);
// The blocks of a text, id -> body; an unterminated or repeated block throws
// ConfigError naming `file` and the line.
std::map<std::string, std::string> ParseGeneratedBlocks(const std::string& text, const std::string& file);
// `text` with the body of each block replaced by bodies.at(id); a block with
// no body in `bodies` throws ConfigError naming `file` and the line.
std::string ReplaceGeneratedBlocks(const std::string& text, const std::map<std::string, std::string>& bodies,
                                   const std::string& file);

}  // namespace lagr
