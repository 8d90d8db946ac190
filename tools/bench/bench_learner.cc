// `lagr bench learner --out FILE.json`: the learner's per-frame cost on one
// core: obstacle detection, model building (§3.1) and whole-image
// classification (§3.2) of one 320x240 frame. Input is synthetic but
// realistic: a textured ground plane and a textured box 4 m ahead, ray-cast
// with ideal range (near to 8 m, far to 40 m), seen from a camera 1 m up,
// pitched 20 degrees down, as the vehicle drives forward 0.1 m a frame.
// frame_ms_median is the frame's CPU time on its one thread
// (CLOCK_THREAD_CPUTIME_ID), so other processes sharing the machine inflate it
// less than the wall clock; frame_wall_ms_median is reported beside it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>

#include <time.h>

#include "perception/learner/traversability_learner.h"
#include "tools/bench/bench_registry.h"

namespace lagr::tools {
namespace {

using perception::RangeImage;
using perception::RangeState;

struct BenchFrame {
  ImageRgb8 image;
  RangeImage range;
  perception::VehicleState state;
};

BenchFrame MakeFrame(int k, const PinholeIntrinsics& K, std::mt19937_64& rng) {
  const double th = 20.0 * M_PI / 180.0;
  Eigen::Isometry3d X_VC = Eigen::Isometry3d::Identity();
  X_VC.linear().col(0) = Eigen::Vector3d(0, -1, 0);
  X_VC.linear().col(1) = Eigen::Vector3d(-std::sin(th), 0, -std::cos(th));
  X_VC.linear().col(2) = Eigen::Vector3d(std::cos(th), 0, -std::sin(th));
  X_VC.translation() = Eigen::Vector3d(0, 0, 1.0);
  Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();
  X_WV.translation() = Eigen::Vector3d(0.1 * k, 0.0, 0.0);
  const Eigen::Vector3d box_min(4.0, -1.0, 0.0), box_max(5.0, 1.0, 0.8);  // in W

  BenchFrame f;
  const int w = K.width, h = K.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  f.image = {w, h, std::vector<uint8_t>(3 * n)};
  RangeImage& r = f.range;
  r.width = w;
  r.height = h;
  r.X_WV = X_WV;
  r.X_VC = X_VC;
  const Eigen::Vector3f nan3 = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  r.points_V.assign(n, nan3);
  r.points_W.assign(n, nan3);
  r.state.assign(n, RangeState::kNone);
  r.range_m.assign(n, std::numeric_limits<float>::quiet_NaN());
  std::uniform_int_distribution<int> noise(-25, 25);
  const Eigen::Vector3d o_W = X_WV * X_VC.translation();
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const std::size_t i = r.index(u, v);
      const Eigen::Vector3d d =
          X_WV.linear() * X_VC.linear() * Eigen::Vector3d((u - K.cx_px) / K.fx_px, (v - K.cy_px) / K.fy_px, 1.0);
      double t = d.z() < 0 ? -o_W.z() / d.z() : std::numeric_limits<double>::infinity();
      int what = std::isfinite(t) ? 0 : -1;
      double t0 = 0, t1 = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) {
        double p = (box_min[a] - o_W[a]) / d[a], q = (box_max[a] - o_W[a]) / d[a];
        if (p > q) std::swap(p, q);
        t0 = std::max(t0, p), t1 = std::min(t1, q);
      }
      if (t0 <= t1 && t0 < t) t = t0, what = 1;
      static const int kRgb[3][3] = {{120, 160, 230}, {70, 120, 50}, {150, 60, 40}};
      const int* rgb = kRgb[what + 1];
      const int lum = what < 0 ? 0 : noise(rng);
      for (int c = 0; c < 3; ++c)
        f.image.data[3 * i + c] = static_cast<uint8_t>(std::clamp(rgb[c] + lum + (what < 0 ? 0 : noise(rng) / 3), 0, 255));
      if (what < 0 || t > 40.0) continue;
      const Eigen::Vector3d p_W = o_W + t * d;
      r.points_W[i] = p_W.cast<float>();
      r.points_V[i] = (X_WV.inverse() * p_W).cast<float>();
      r.range_m[i] = static_cast<float>(t);
      r.state[i] = t <= 8.0 ? RangeState::kNear : RangeState::kFar;
    }
  f.state.pose.t_s = 0.1 * k;
  f.state.pose.X_WV = X_WV;
  return f;
}

double ThreadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

nlohmann::json RunLearnerBench(const BenchOptions& options) {
  const int repetitions = options.repetitions > 0 ? options.repetitions : (options.quick ? 20 : 300);
  const PinholeIntrinsics K{320, 240, 250.0, 250.0, 160.0, 120.0};
  std::mt19937_64 rng(42);
  std::vector<BenchFrame> frames;
  for (int k = 0; k < 20; ++k) frames.push_back(MakeFrame(k, K, rng));

  perception::TraversabilityLearner learner{perception::PerceptionOptions{}, RobotDescription{}};
  std::vector<double> ms, wall_ms;
  std::vector<double> cells;
  for (int rep = 0; rep < repetitions + 5; ++rep) {
    BenchFrame& f = frames[rep % frames.size()];
    f.state.pose.t_s = 0.1 * rep;  // simulation time keeps running
    const perception::CameraView view{&f.image, &f.range, K};
    const double cpu_start = ThreadCpuMs();
    const auto start = std::chrono::steady_clock::now();
    const TraversabilityEvidence e = learner.ProcessFrame(f.state, std::span<const perception::CameraView>(&view, 1));
    const auto stop = std::chrono::steady_clock::now();
    const double cpu_ms = ThreadCpuMs() - cpu_start;
    if (rep < 5) continue;  // warm-up: first models, caches
    ms.push_back(cpu_ms);
    wall_ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    cells.push_back(static_cast<double>(e.cells.size()));
  }
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  int classified = 0;
  for (const auto& w : learner.last_classifications()[0].windows) classified += w.cls != perception::WindowClass::kUnknown;
  return {{"frame_ms_median", Median(ms)},
          {"frame_ms_p90", sorted[static_cast<std::size_t>(0.9 * (sorted.size() - 1))]},
          {"frame_wall_ms_median", Median(wall_ms)},
          {"clock", "thread CPU time (frame_ms_*), steady clock (frame_wall_ms_median)"},
          {"frames", ms.size()},
          {"image", "320x240"},
          {"evidence_cells_median", Median(cells)},
          {"models", learner.library().prime_count()},
          {"windows_classified_last_frame", classified},
          {"windows_last_frame", learner.last_classifications()[0].windows.size()}};
}

const bool kRegistered = RegisterBench(
    {"learner", "Learner: obstacle detection, model building and classification of one 320x240 frame",
     &RunLearnerBench});

}  // namespace
}  // namespace lagr::tools
