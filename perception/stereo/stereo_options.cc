#include "perception/stereo/stereo_options.h"

#include <cmath>

#include <fmt/format.h>

#include "tools/common/config_error.h"

namespace lagr::perception {
namespace {

void Check(bool ok, const char* name, double value, const char* what) {
  if (!ok) throw ConfigError(fmt::format("perception.{} ({}) {}", name, value, what));
}

}  // namespace

void StereoOptions::Validate() const {
  Check(reliable_range_m > 0, "stereo_options.reliable_range_m", reliable_range_m, "must be positive");
  Check(min_range_m > 0, "stereo_options.min_range_m", min_range_m, "must be positive");
  Check(num_disparities >= 0 && num_disparities % 16 == 0 && num_disparities <= 512, "stereo_options.num_disparities",
        num_disparities, "must be 0 or a multiple of 16 up to 512");
  Check(block_size >= 1 && block_size <= 21 && block_size % 2 == 1, "stereo_options.block_size", block_size,
        "must be odd, in [1, 21]");
  Check(uniqueness_ratio >= 0 && uniqueness_ratio <= 100, "stereo_options.uniqueness_ratio", uniqueness_ratio,
        "must be in [0, 100]");
  Check(speckle_window >= 0, "stereo_options.speckle_window", speckle_window, "must be >= 0");
  Check(speckle_range >= 0, "stereo_options.speckle_range", speckle_range, "must be >= 0");
  Check(disp12_max_diff >= -1, "stereo_options.disp12_max_diff", disp12_max_diff, "must be >= -1");
  Check(pre_filter_cap >= 1 && pre_filter_cap <= 63, "stereo_options.pre_filter_cap", pre_filter_cap, "must be in [1, 63]");
}

StereoOptions StereoOptions::FromYaml(YamlMap& perception) {
  StereoOptions o;
  o.mode = perception.GetEnum("stereo", "sgbm", {"sgbm", "ideal"}) == "ideal" ? StereoMode::kIdeal : StereoMode::kSgbm;
  if (auto m = perception.GetMap("stereo_options")) {
    o.reliable_range_m = m->Get("reliable_range_m", o.reliable_range_m, Range::LeftOpen(0, 100));
    o.min_range_m = m->Get("min_range_m", o.min_range_m, Range::LeftOpen(0, 10));
    o.num_disparities = m->GetInt("num_disparities", o.num_disparities, Range::Closed(0, 512));
    if (o.num_disparities % 16 != 0) m->Fail("num_disparities", fmt::format("{} is not a multiple of 16", o.num_disparities));
    o.block_size = m->GetInt("block_size", o.block_size, Range::Closed(1, 21));
    if (o.block_size % 2 == 0) m->Fail("block_size", fmt::format("{} is not odd", o.block_size));
    o.uniqueness_ratio = m->GetInt("uniqueness_ratio", o.uniqueness_ratio, Range::Closed(0, 100));
    o.speckle_window = m->GetInt("speckle_window", o.speckle_window, Range::Closed(0, 10000));
    o.speckle_range = m->GetInt("speckle_range", o.speckle_range, Range::Closed(0, 64));
    o.disp12_max_diff = m->GetInt("disp12_max_diff", o.disp12_max_diff, Range::Closed(-1, 64));
    o.pre_filter_cap = m->GetInt("pre_filter_cap", o.pre_filter_cap, Range::Closed(1, 63));
    m->Finish();
  }
  o.Validate();
  return o;
}

int StereoOptions::NumDisparitiesFor(double fx_px, double baseline_m) const {
  if (num_disparities > 0) return num_disparities;
  const double d_max = fx_px * baseline_m / min_range_m;
  return std::max(16, static_cast<int>(std::ceil(d_max / 16.0)) * 16);
}

}  // namespace lagr::perception
