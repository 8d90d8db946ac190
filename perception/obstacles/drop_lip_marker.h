// DropLipMarker: negative obstacles (the far side of a ledge, a ditch, a
// bank), which §3.1's "below the ground" half of its test finds only where
// the drop's face is in view. Seen from above, a face that falls away more
// steeply than the line of sight is hidden behind its lip: each image column
// ranges the ground up to the lip and, in the very next pixel with a range,
// ground far beyond and below it. So a drop shows in stereo as
//   - ground missing beyond a lip (the hidden face and foot),
//   - a range jump between neighbouring pixels of a column,
//   - and points beyond the jump lower than the lip by more than d: below the
//     ground the vehicle stands on, where a visible gentle descent would have
//     put points between.
// A lip is a GROUND pixel in near range followed, in its column (bottom-up,
// as the column scan goes), by three pixels with range (near or far: the foot
// of a drop is often beyond the reliable range) all lower by more than
// max_step_m (d) than it and than the ground plane of the vehicle frame V
// (the far side of tall grass seen over its tops is no drop: the ground
// beyond is the vehicle's own level), the first beyond it horizontally, and preceded by
// three GROUND pixels within d of it (smooth ground leads to it: not the top
// of an obstacle, OBSTACLE already, nor the ragged top of tall grass). A drop's
// edge runs across the image, while stereo's mismatched blobs (points put
// too far, so too low, along their rays) are small: a lip stands only when at
// least 6 of the 9 columns around it have one within 0.3 m of it. The lip and
// the GROUND pixels of its column within drop_lip_margin_m (horizontally)
// before it become OBSTACLE, so the cells at the edge are not traversable
// before the vehicle reaches them.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "perception/learner/appearance_histograms.h"
#include "perception/learner/perception_options.h"
#include "perception/stereo/range_image.h"

namespace lagr::perception {

class DropLipMarker {
 public:
  explicit DropLipMarker(const PerceptionOptions& options)
      : d_m_(static_cast<float>(options.max_step_m)), margin_m_(static_cast<float>(options.drop_lip_margin_m)) {}

  // Turns lips and their approach to OBSTACLE in `label` (row-major, like
  // `range`). Returns how many lips it found.
  int Mark(const RangeImage& range, std::vector<PointLabel>* label);

 private:
  const float d_m_;
  const float margin_m_;
  // Scratch, reused across frames.
  struct Candidate {
    std::size_t k;        // its place among its column's ranged pixels
    Eigen::Vector3f p_V;  // the lip's point
  };
  std::vector<std::size_t> ranged_;         // every column's ranged pixels, bottom-up, column after column
  std::vector<std::size_t> column_start_;   // column u's are ranged_[column_start_[u], column_start_[u + 1])
  std::vector<Candidate> candidates_;
  std::vector<std::size_t> candidate_start_;
};

}  // namespace lagr::perception
