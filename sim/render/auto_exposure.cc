#include "sim/render/auto_exposure.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace lagr::sim {

const std::vector<std::pair<std::string, ExposureMode>>& ExposureModeChoices() {
  static const std::vector<std::pair<std::string, ExposureMode>> kChoices = {{"fixed", ExposureMode::kFixed},
                                                                             {"auto", ExposureMode::kAuto}};
  return kChoices;
}

std::vector<std::string> ExposureModeNames() {
  std::vector<std::string> names;
  for (const auto& [name, mode] : ExposureModeChoices()) names.push_back(name);
  return names;
}

const std::string& ToString(ExposureMode mode) {
  for (const auto& [name, m] : ExposureModeChoices()) {
    if (m == mode) return name;
  }
  throw std::logic_error("ExposureMode: not a declared mode");
}

const Settings<AutoExposureOptions>& AutoExposureOptions::Declaration() {
  using O = AutoExposureOptions;
  static const Settings<O> s = [] {
    Settings<O> s("cameras.auto_exposure", "automatic exposure, with `exposure: auto`");
    s.Field("target_grey", &O::target_grey, Range::Closed(16, 240), "8-bit grey level",
            "the metered mean (luma of every 4th pixel of every 4th row, both eyes) the gain drives toward");
    s.Field("gain_min", &O::gain_min, Range::Closed(0.05, 1), "factor",
            "the least gain (shortest shutter, least gain together)");
    s.Field("gain_max", &O::gain_max, Range::Closed(1, 16), "factor", "the most gain");
    s.Field("time_constant_s", &O::time_constant_s, Range::Closed(0, 60), "s (simulation time)",
            "each frame moves log gain 1 - exp(-period / time_constant_s) of the way to the wanted gain; 0: "
            "all the way");
    return s;
  }();
  return s;
}

void AutoExposureOptions::Validate() const { Declaration().Validate(*this); }

double MeterGrey(const ImageRgb8& image) {
  // Integer luma weights (77, 150, 29) / 256: the Rec. 601 weights to 0.2 %.
  uint64_t sum = 0;
  uint64_t n = 0;
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 3;
  for (int v = 0; v < image.height; v += kMeteringStridePx) {
    const uint8_t* row = image.data.data() + static_cast<std::size_t>(v) * row_bytes;
    for (int u = 0; u < image.width; u += kMeteringStridePx) {
      const uint8_t* p = row + static_cast<std::size_t>(u) * 3;
      sum += 77u * p[0] + 150u * p[1] + 29u * p[2];
      ++n;
    }
  }
  return n == 0 ? 0.0 : static_cast<double>(sum) / (256.0 * static_cast<double>(n));
}

AutoExposure::AutoExposure(const AutoExposureOptions& options, double frame_period_s, double start_gain)
    : options_(options),
      step_fraction_(options.time_constant_s <= 0 ? 1.0 : 1.0 - std::exp(-frame_period_s / options.time_constant_s)),
      start_gain_(std::clamp(start_gain, options.gain_min, options.gain_max)),
      gain_(start_gain_) {
  options_.Validate();
}

double AutoExposure::WantedGain(double scene_grey) const {
  // A black scene (nothing metered) asks for all the gain there is.
  if (!(scene_grey > 0)) return options_.gain_max;
  return std::clamp(options_.target_grey / scene_grey, options_.gain_min, options_.gain_max);
}

void AutoExposure::Update(double scene_grey) {
  const double log_gain = std::log(gain_);
  gain_ = std::exp(log_gain + step_fraction_ * (std::log(WantedGain(scene_grey)) - log_gain));
  // exp(log(x)) may leave the limits by an ulp.
  gain_ = std::clamp(gain_, options_.gain_min, options_.gain_max);
}

}  // namespace lagr::sim
