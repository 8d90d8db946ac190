// EvalOptions: the `eval:` map of an experiment of `task: eval`, the `lagr
// eval` options every cell runs with (docs/experiments.md, "Evaluation
// experiments"). Each option is declared once, with its default and its
// meaning; the declaration drives the strict decoder (an unknown key is an
// error listing the declared ones) and the docs' table (EvalOptionsTable;
// tests/sweep/ checks the docs hold it). A cell passes only the options the
// file gives, so `lagr eval`'s own defaults apply otherwise.
#pragma once

#include <string>
#include <vector>

#include "tools/common/yaml_map.h"

namespace lagr::tools {

struct EvalOptionDeclaration {
  std::string key;           // in the file's `eval:` map
  std::string flag;          // the `lagr eval` flag it maps to
  std::string default_text;  // what a cell runs with when the key is absent
  std::string doc;
};

// Every option of the `eval:` map, in the order the cells' flags take.
const std::vector<EvalOptionDeclaration>& EvalOptionDeclarations();

// The `eval:` map under `root` as `lagr eval` flags (none when it is absent),
// in the declarations' order. A value `lagr eval` would refuse is a
// ConfigError naming file:line:col and the key. `feature_names` are `lagr
// eval --features`'s settings (the program passes them; the sweep library
// does not link the evaluation): when empty, any plain name passes here.
std::vector<std::string> DecodeEvalOptions(YamlMap& root, const std::vector<std::string>& feature_names);

// The declarations as a Markdown table (key, default, `lagr eval` flag, meaning).
std::string EvalOptionsTable();

}  // namespace lagr::tools
