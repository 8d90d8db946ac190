// Automatic exposure of a simulated stereo head, as the LAGR robot's
// Bumblebee-class cameras adjust shutter and gain: the camera meters its own
// image and moves its gain, frame by frame, toward the gain that brings the
// metered brightness to a target, within fixed limits. Both eyes of a pair
// share one gain (the head sets both sensors alike, so left and right match).
//
// The law, per pair and per frame of period T (docs/cameras.md, "Exposure"):
//   metered m: the mean grey (Rec. 601 luma) of every 4th pixel of every 4th
//     row of the frame's render at unit gain, averaged over both eyes; the
//     camera meters its image before clipping, which is gain * m;
//   wanted g* = clamp(target_grey / m, gain_min, gain_max);
//   log g <- log g + (1 - exp(-T / time_constant_s)) * (log g* - log g).
// The new gain exposes the next frame (a camera meters a frame it has already
// taken), so a still view's gain reaches 63 % of the way to g* (in log space)
// after one time constant. Ground truth (depth, labels) never sees the gain.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "tools/common/settings.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr::sim {

enum class ExposureMode {
  kFixed,  // the rig's exposure_gain on every frame
  kAuto,   // AutoExposure, starting each run from exposure_gain
};

// The modes by name, as the vehicle file's `cameras.exposure` and `lagr course
// --exposure` take them: fixed, auto.
const std::vector<std::pair<std::string, ExposureMode>>& ExposureModeChoices();
std::vector<std::string> ExposureModeNames();
const std::string& ToString(ExposureMode mode);

struct AutoExposureOptions {
  double target_grey = 105.0;    // metered mean the gain drives toward (8-bit)
  double gain_min = 0.25;        // the limits of shutter and gain together, as one factor
  double gain_max = 4.0;
  double time_constant_s = 0.5;  // of simulation time

  // Throws ConfigError naming the key and value.
  void Validate() const;
  static const Settings<AutoExposureOptions>& Declaration();
};

// Metering: every kMeteringStridePx-th pixel of every kMeteringStridePx-th row.
inline constexpr int kMeteringStridePx = 4;

// The mean grey (0.299 R + 0.587 G + 0.114 B, 0..255) of the metering grid of
// an image; 0 for an empty one.
double MeterGrey(const ImageRgb8& image);

// One stereo pair's exposure state.
class AutoExposure {
 public:
  // `start_gain` (clamped to the limits) is the gain at construction and after Reset().
  AutoExposure(const AutoExposureOptions& options, double frame_period_s, double start_gain);

  // The gain the next frame is exposed with.
  double gain() const { return gain_; }
  // Back to the start gain (each run starts alike).
  void Reset() { gain_ = start_gain_; }
  // The gain that would bring a scene metered at `scene_grey` (at unit gain) to the target.
  double WantedGain(double scene_grey) const;
  // One frame: the scene, metered at unit gain, moves the gain toward WantedGain.
  void Update(double scene_grey);
  // The share of the way (in log gain) one frame moves: 1 - exp(-T / time constant).
  double step_fraction() const { return step_fraction_; }

 private:
  AutoExposureOptions options_;
  double step_fraction_;
  double start_gain_;
  double gain_;
};

}  // namespace lagr::sim
