#include "perception/learner/window_classifier.h"

#include <cmath>

namespace lagr::perception {

Eigen::Vector3d FlatGroundCamera::RayDirection_V(double u, double v) const {
  const Eigen::Vector3d ray_C((u - intrinsics.cx_px) / intrinsics.fx_px, (v - intrinsics.cy_px) / intrinsics.fy_px,
                              1.0);
  return X_VC.linear() * ray_C;
}

bool FlatGroundCamera::BelowHorizon(double u, double v) const {
  return RayDirection_V(u, v).z() < 0.0 && X_VC.translation().z() > 0.0;
}

std::optional<Eigen::Vector3d> FlatGroundCamera::GroundPoint_W(double u, double v, double max_range_m) const {
  if (!BelowHorizon(u, v)) return std::nullopt;
  const Eigen::Vector3d o_V = X_VC.translation();
  const Eigen::Vector3d d_V = RayDirection_V(u, v);
  const double t = -o_V.z() / d_V.z();
  const Eigen::Vector3d p_V = o_V + t * d_V;
  if ((p_V - o_V).head<2>().norm() > max_range_m) return std::nullopt;
  return X_WV * p_V;
}

void WindowClassification::Reset(int width, int height, int px) {
  window_px = px;
  image_width = width;
  image_height = height;
  cols = width / px;
  rows = height / px;
  windows.assign(static_cast<std::size_t>(cols) * rows, WindowResult{});
  const int v_top = height - rows * px;  // the tiling sits on the bottom edge
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      WindowResult& w = at(c, r);
      w.u0 = c * px;
      w.v0 = v_top + r * px;
    }
}

const WindowResult* WindowClassification::WindowAtPixel(int u, int v) const {
  const int v_top = image_height - rows * window_px;
  if (u < 0 || v < v_top || u >= cols * window_px || v >= image_height) return nullptr;
  return &at(u / window_px, (v - v_top) / window_px);
}

WindowClass WindowClassification::ClassAtPixel(int u, int v) const {
  const WindowResult* w = WindowAtPixel(u, v);
  return w ? w->cls : WindowClass::kUnknown;
}

void AssignGroundPoints(const FlatGroundCamera& camera, double max_range_m, WindowClassification* windows) {
  const int px = windows->window_px;
  // §3.2 classifies "from directly in front of the vehicle to the horizon":
  // what looks above it (sky, mostly, that matched a ground model by colour)
  // is left unknown. It had no ground point, so this changes no evidence.
  const auto unclassify = [](WindowResult& w) {
    w.cls = WindowClass::kUnknown;
    w.obstacle_probability = 0.5f;
    w.model_id = -1;
    w.run_base = false;
    w.has_ground = false;
  };
  for (int c = 0; c < windows->cols; ++c) {
    // The base of the OBSTACLE run we are in, if any (bottom-up: near to far).
    bool in_run = false;
    bool run_has_ground = false;
    bool run_above_horizon = false;
    Eigen::Vector2d run_ground = Eigen::Vector2d::Zero();
    for (int r = windows->rows - 1; r >= 0; --r) {
      WindowResult& w = windows->at(c, r);
      w.run_base = false;
      w.has_ground = false;
      if (w.cls == WindowClass::kObstacle) {
        if (!in_run) {  // the obstacle first appears here: its foot
          in_run = true;
          w.run_base = true;
          const double u = w.u0 + 0.5 * px, v = w.v0 + px;
          const auto p = camera.GroundPoint_W(u, v, max_range_m);
          run_has_ground = p.has_value();
          if (p) run_ground = p->head<2>();
          run_above_horizon = !p && !camera.BelowHorizon(u, v);
        }
        if (run_above_horizon) {  // a run whose foot is above the horizon stands on nothing we see
          unclassify(w);
          continue;
        }
        w.has_ground = run_has_ground;
        w.ground_W = run_ground;
      } else {
        in_run = false;
        if (w.cls == WindowClass::kGround) {
          const double u = w.u0 + 0.5 * px, v = w.v0 + 0.5 * px;
          const auto p = camera.GroundPoint_W(u, v, max_range_m);
          if (p) {
            w.has_ground = true, w.ground_W = p->head<2>();
          } else if (!camera.BelowHorizon(u, v)) {
            unclassify(w);  // ground above the horizon: sky
          }
        }
      }
    }
  }
}

void WindowClassifier::Classify(const FeatureImage& features, const RangeImage* range, const ModelLibrary& library,
                                const FlatGroundCamera& camera, WindowClassification* out) const {
  const int px = options_.window_px;
  out->Reset(features.width(), features.height(), px);
  const bool have_range = range && range->width == features.width() && range->height == features.height();
  const int min_valid = px * px / 2;
  for (WindowResult& w : out->windows) {
    AppearanceHistograms a;
    int near = 0;
    for (int v = w.v0; v < w.v0 + px; ++v) {
      const PixelFeature* row = &features.features()[static_cast<std::size_t>(v) * features.width()];
      for (int u = w.u0; u < w.u0 + px; ++u) {
        if (row[u].valid()) a.Add(row[u]);
      }
      if (have_range) {
        const RangeState* s = &range->state[range->index(0, v)];
        for (int u = w.u0; u < w.u0 + px; ++u) near += s[u] == RangeState::kNear;
      }
    }
    w.beyond_stereo = near < options_.beyond_stereo_near_fraction * px * px;
    if (static_cast<int>(a.points) < min_valid) continue;
    const auto match = library.FindBestMatch(Normalize(a), options_.accept_threshold);
    if (!match) continue;
    const double p = library.ObstacleProbability(match->model_id);
    w.model_id = match->model_id;
    w.dist = match->dist;
    w.obstacle_probability = static_cast<float>(p);
    w.cls = library.IsTraversable(p) ? WindowClass::kGround : WindowClass::kObstacle;
  }
  AssignGroundPoints(camera, options_.max_projection_range_m, out);
}

void WindowClassifier::AppendFarEvidence(const WindowClassification& windows, std::vector<CellEvidence>* out) {
  for (const WindowResult& w : windows.windows) {
    if (!w.beyond_stereo || !w.has_ground) continue;
    const bool emit = w.cls == WindowClass::kGround || (w.cls == WindowClass::kObstacle && w.run_base);
    if (!emit) continue;
    out->push_back({w.ground_W, w.obstacle_probability, EvidenceSource::kLearnedFar});
  }
}

}  // namespace lagr::perception
