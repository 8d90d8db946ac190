// StereoRange: a stereo pair to range for every pixel of its left image.
//
// Real mode (the default): OpenCV StereoSGBM in its 3-way mode on the grey
// images gives disparity d; a rectified pair puts the point at depth
// Z = fx * baseline / d along the left optical axis, then into the vehicle frame
// (the pair's X_VC) and, with the estimated pose, the world frame. Both images
// are padded on the left by the disparity search range before matching, so
// pixels near the left edge whose match is in view still get a disparity (SGBM
// otherwise leaves that band empty). Points farther than reliable_range_m (the
// paper's 6.5 m, §3.1) are kFar: no range label, still available to the
// classifier (§3.2). `stereo: ideal` takes depth from StereoFrame::ideal_depth_m
// instead, to isolate learning from stereo error.
#pragma once

#include <memory>

#include <Eigen/Geometry>

#include "perception/stereo/range_image.h"
#include "perception/stereo/stereo_options.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr::perception {

class StereoRange {
 public:
  explicit StereoRange(const StereoOptions& options = {});
  ~StereoRange();
  StereoRange(const StereoRange&) = delete;
  StereoRange& operator=(const StereoRange&) = delete;

  // Range for `frame` seen from the estimated pose X_WV. Throws
  // std::invalid_argument if the images do not match the model's size, or if
  // ideal mode gets a frame without ideal depth.
  RangeImage ComputeRange(const StereoFrame& frame, const Eigen::Isometry3d& X_WV);

  // Disparity of the last ComputeRange in px (NaN where none); in ideal mode,
  // the disparity the ideal depth implies.
  const ImageF32& last_disparity_px() const { return disparity_px_; }
  const StereoOptions& options() const { return options_; }

 private:
  struct Matcher;
  const StereoOptions options_;
  std::unique_ptr<Matcher> matcher_;
  ImageF32 disparity_px_;
};

}  // namespace lagr::perception
