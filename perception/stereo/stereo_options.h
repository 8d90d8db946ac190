// StereoOptions: how perception/stereo/stereo_range.h turns a stereo pair into range.
// Decoded from the `perception` section of vehicle/lagr.yaml (docs/cameras.md):
//
//   stereo: sgbm            # or `ideal`: take range from the rendered depth
//   stereo_options:
//     reliable_range_m: 6.5 # the paper's figure: farther points carry no range label
//     min_range_m: 0.7      # sets the disparity search range when num_disparities is 0
//     num_disparities: 0    # 0 = from min_range_m; else a positive multiple of 16
//     block_size: 5
//     uniqueness_ratio: 10
//     speckle_window: 100
//     speckle_range: 2
//     disp12_max_diff: 1
//     pre_filter_cap: 63
#pragma once

#include <string>

#include "tools/common/settings.h"

namespace lagr::perception {

enum class StereoMode { kSgbm, kIdeal };

struct StereoOptions {
  StereoMode mode = StereoMode::kSgbm;
  double reliable_range_m = 6.5;  // beyond it a point is kFar (no GROUND/OBSTACLE label)
  double min_range_m = 0.7;       // nearest range the disparity search covers (auto mode)
  int num_disparities = 0;        // 0 = ceil to 16 of fx * baseline / min_range_m
  int block_size = 5;             // SGBM matching window, odd
  int uniqueness_ratio = 10;      // percent margin of the best match over the second
  int speckle_window = 100;       // px: disparity blobs smaller than this are removed (0 = off)
  int speckle_range = 2;          // px of disparity variation inside a blob
  int disp12_max_diff = 1;        // px: left-right consistency check (-1 = off)
  int pre_filter_cap = 63;

  // Throws ConfigError naming the key and value.
  void Validate() const;
  // Reads `stereo` and `stereo_options` from a mapping (the `perception`
  // section, whose owner, perception_options.h, rejects its unknown keys);
  // absent keys keep their defaults.
  static StereoOptions FromYaml(YamlMap& perception);
  static const Settings<StereoOptions>& Declaration();
  // The disparity search range for cameras with focal length fx_px and a baseline.
  int NumDisparitiesFor(double fx_px, double baseline_m) const;
};

}  // namespace lagr::perception
