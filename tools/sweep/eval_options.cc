#include "tools/sweep/eval_options.h"

#include <algorithm>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "tools/sweep/experiment.h"

namespace lagr::tools {
namespace {

// `points_per_frame`: a whole number >= 1, or `all`.
std::string DecodePointsPerFrame(YamlMap& o, const std::string& key) {
  const std::string text = o.GetString(key, "");
  if (text == "all") return text;
  if (text.empty() || text.find_first_not_of("-+0123456789") != std::string::npos) {
    o.Fail(key, fmt::format("expected a whole number >= 1 or 'all', got '{}'", text));
  }
  return std::to_string(o.GetInt(key, 0, Range::Closed(1, 1e9)));
}

}  // namespace

const std::vector<EvalOptionDeclaration>& EvalOptionDeclarations() {
  static const std::vector<EvalOptionDeclaration> d = {
      {"points_per_frame", "--points-per-frame", "3",
       "pixels scored per left image and camera tick: a whole number >= 1, or `all` (every scorable pixel)"},
      {"features", "--features", "all",
       "the learner's feature setting, one of `lagr eval --features`'s (`all`, `no-texture`, `no-color`, "
       "`only-color`, `all-multiscale`, `no-color-multiscale`; not `ablation`, which writes one result per "
       "setting: sweep each setting as its own experiment)"},
      {"vehicle", "--vehicle", "vehicle/lagr.yaml",
       "a vehicle file, relative to the experiment file (passed absolute): the learner's `perception:` keys"},
  };
  return d;
}

std::vector<std::string> DecodeEvalOptions(YamlMap& root, const std::vector<std::string>& feature_names) {
  std::vector<std::string> flags;
  std::optional<YamlMap> o = root.GetMap("eval");
  if (!o) return flags;
  std::vector<std::string> keys;
  for (const EvalOptionDeclaration& d : EvalOptionDeclarations()) keys.push_back(d.key);
  o->RejectUnknownKeys(keys);
  for (const EvalOptionDeclaration& d : EvalOptionDeclarations()) {
    if (!o->Has(d.key)) continue;
    std::string value;
    if (d.key == "points_per_frame") {
      value = DecodePointsPerFrame(*o, d.key);
    } else if (d.key == "features") {
      value = o->GetString(d.key, "");
      if (value == "ablation") {
        o->Fail(d.key, "'ablation' writes one result per setting; name one setting (an experiment a setting)");
      }
      if (!feature_names.empty() && std::find(feature_names.begin(), feature_names.end(), value) == feature_names.end()) {
        o->Fail(d.key, fmt::format("'{}' is not one of: {}", value, fmt::join(feature_names, ", ")));
      }
      if (value.empty() || value.find_first_of("\t\n") != std::string::npos) o->Fail(d.key, "expected a setting's name");
    } else {  // vehicle
      value = DecodeFileOption(*o, d.key);
    }
    flags.insert(flags.end(), {d.flag, value});
  }
  o->Finish();
  return flags;
}

std::string EvalOptionsTable() {
  std::string md = "| key | default | `lagr eval` flag | meaning |\n|---|---|---|---|\n";
  for (const EvalOptionDeclaration& d : EvalOptionDeclarations()) {
    md += fmt::format("| `{}` | `{}` | `{}` | {} |\n", d.key, d.default_text, d.flag, d.doc);
  }
  return md;
}

}  // namespace lagr::tools
