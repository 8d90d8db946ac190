// WindowClassifier: classification of whole scenes (§3.2).
//
// A window (window_px square, 16 x 16 by default) tiles the image, aligned to
// its bottom edge. Each window's pixel features are summed into an
// AppearanceHistograms exactly like a cell's, normalized, and matched with the
// prime models by the same Dist; the best match under accept_threshold labels
// the window with that model's traversability (OBSTACLE when its obstacle
// probability is at or above traversable_below, else GROUND); otherwise the
// window stays unknown.
//
// Results reach the world through the flat-ground assumption: the plane
// z = 0 of the vehicle frame, through the wheels (Fig. 5). AssignGroundPoints
// walks each window column bottom-up (near to far); a GROUND window maps to
// where the ray through its centre meets the plane; an OBSTACLE window that
// starts a run maps to where the ray through the middle of its bottom edge
// meets the plane, and every OBSTACLE window contiguous above it in the column
// maps to that same point, so a tall obstacle lands on its base only (obstacles
// are assumed normal to the ground and touching it). Rays above the horizon or
// beyond max_projection_range_m have no ground point. Windows that look above
// the horizon (a GROUND window by its centre, an OBSTACLE run by its foot) are
// left unknown: §3.2 classifies from in front of the vehicle to the horizon,
// and what matched a model up there is sky.
// A window is beyond stereo when fewer than beyond_stereo_near_fraction of its
// pixels have near range; only those reach the world model from here (as
// kLearnedFar), since within stereo range the cells already speak.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "perception/learner/model_library.h"
#include "perception/learner/perception_options.h"
#include "perception/learner/pixel_features.h"
#include "perception/stereo/range_image.h"
#include "vehicle/interface/onboard_msgs.h"
#include "vehicle/interface/sensor_msgs.h"

namespace lagr::perception {

enum class WindowClass : uint8_t { kUnknown = 0, kGround = 1, kObstacle = 2 };

// A camera looking at the flat ground plane through the wheels.
struct FlatGroundCamera {
  PinholeIntrinsics intrinsics;
  Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_VC = Eigen::Isometry3d::Identity();

  // Where the ray through pixel (u, v) meets the plane z_V = 0, in W; none
  // above the horizon or beyond max_range_m (horizontal, from the camera).
  std::optional<Eigen::Vector3d> GroundPoint_W(double u, double v, double max_range_m) const;
  // Whether the ray through pixel (u, v) meets that plane at all, at any range.
  bool BelowHorizon(double u, double v) const;

 private:
  Eigen::Vector3d RayDirection_V(double u, double v) const;
};

struct WindowResult {
  int u0 = 0, v0 = 0;  // top-left pixel
  WindowClass cls = WindowClass::kUnknown;
  float obstacle_probability = 0.5f;
  int model_id = -1;
  double dist = 0.0;
  bool beyond_stereo = true;
  bool run_base = false;  // the lowest window of an OBSTACLE run in its column
  bool has_ground = false;  // whether ground_W is set
  Eigen::Vector2d ground_W = Eigen::Vector2d::Zero();
};

struct WindowClassification {
  int window_px = 16;
  int cols = 0, rows = 0;  // windows; row 0 is the top
  int image_width = 0, image_height = 0;
  std::vector<WindowResult> windows;  // row-major

  WindowResult& at(int col, int row) { return windows[static_cast<std::size_t>(row) * cols + col]; }
  const WindowResult& at(int col, int row) const { return windows[static_cast<std::size_t>(row) * cols + col]; }
  // The class of the window covering pixel (u, v); unknown outside the tiling.
  // (The hook for evaluation against per-pixel truth.)
  WindowClass ClassAtPixel(int u, int v) const;
  const WindowResult* WindowAtPixel(int u, int v) const;
  // Sets windows' geometry for an image, every window unknown.
  void Reset(int image_width, int image_height, int window_px);
};

// Bottom-up flat-ground projection, and unknown above the horizon (see the file comment).
void AssignGroundPoints(const FlatGroundCamera& camera, double max_range_m, WindowClassification* windows);

class WindowClassifier {
 public:
  explicit WindowClassifier(const PerceptionOptions& options) : options_(options) {}

  // `range` may be null (no stereo: every window is beyond stereo).
  void Classify(const FeatureImage& features, const RangeImage* range, const ModelLibrary& library,
                const FlatGroundCamera& camera, WindowClassification* out) const;

  // The beyond-stereo results as world-model evidence (kLearnedFar), one per
  // GROUND window and one per OBSTACLE run, at its ground point.
  static void AppendFarEvidence(const WindowClassification& windows, std::vector<CellEvidence>* out);

 private:
  const PerceptionOptions options_;
};

}  // namespace lagr::perception
