#include "perception/stereo/stereo_options.h"

#include <algorithm>
#include <cmath>

namespace lagr::perception {

const Settings<StereoOptions>& StereoOptions::Declaration() {
  static const Settings<StereoOptions> s = [] {
    Settings<StereoOptions> s("perception", "stereo range: how each pair becomes range");
    s.Part("stereo");
    s.Choice("stereo", &StereoOptions::mode, {{"sgbm", StereoMode::kSgbm}, {"ideal", StereoMode::kIdeal}},
             "`sgbm`: OpenCV StereoSGBM (MODE_SGBM_3WAY) on the grey images; `ideal`: range from the rendered left "
             "depth (StereoFrame::ideal_depth_m), to isolate learning from stereo error");
    s.Group("stereo_options", "the SGBM matcher", [](Settings<StereoOptions>& g) {
      g.Field("reliable_range_m", &StereoOptions::reliable_range_m, Range::LeftOpen(0, 100), "m",
              "points farther from the camera are `kFar`: no GROUND/OBSTACLE label, still classified (the paper's "
              "figure, §3.1)");
      g.Field("min_range_m", &StereoOptions::min_range_m, Range::LeftOpen(0, 10), "m",
              "nearest range the disparity search covers when `num_disparities` is 0");
      g.Field("num_disparities", &StereoOptions::num_disparities, Range::Closed(0, 512), "px",
              "0 = ceil to 16 of fx·baseline/min_range_m (48 at 320x240, 96 at 640x480)", IntRule::MultipleOf(16));
      g.Field("block_size", &StereoOptions::block_size, Range::Closed(1, 21), "px",
              "SGBM window; P1 = 8·block², P2 = 32·block²", IntRule::Odd());
      g.Field("uniqueness_ratio", &StereoOptions::uniqueness_ratio, Range::Closed(0, 100), "%",
              "margin of the best match over the second best");
      g.Field("speckle_window", &StereoOptions::speckle_window, Range::Closed(0, 10000), "px",
              "disparity blobs smaller than this are removed (0 = off)");
      g.Field("speckle_range", &StereoOptions::speckle_range, Range::Closed(0, 64), "px",
              "disparity spread allowed inside a blob");
      g.Field("disp12_max_diff", &StereoOptions::disp12_max_diff, Range::Closed(-1, 64), "px",
              "left-right consistency check (-1 = off)");
      g.Field("pre_filter_cap", &StereoOptions::pre_filter_cap, Range::Closed(1, 63), "", "SGBM's prefilter clamp");
    });
    return s;
  }();
  return s;
}

void StereoOptions::Validate() const { Declaration().Validate(*this); }

StereoOptions StereoOptions::FromYaml(YamlMap& perception) { return Declaration().FromSection(perception); }

int StereoOptions::NumDisparitiesFor(double fx_px, double baseline_m) const {
  if (num_disparities > 0) return num_disparities;
  const double d_max = fx_px * baseline_m / min_range_m;
  return std::max(16, static_cast<int>(std::ceil(d_max / 16.0)) * 16);
}

}  // namespace lagr::perception
