// `lagr bench render --out FILE.json`: the cameras on worlds/field.yaml.
//
//  - frame_ms_median: one 320x240 camera frame, render plus read-back of colour,
//    depth and labels (Renderer::Render), over the four cameras of the rig
//    while the vehicle moves along the course line, after a warm-up (llvmpipe
//    frame times keep falling for a couple of hundred frames).
//  - sgbm_ms_median: StereoSGBM (3-way) on one pair's grey images, as
//    perception/stereo_range.cc runs it (left padding included);
//    stereo_range_ms_median: the whole StereoRange::ComputeRange.
//  - frame_cpu_ms_mean, sgbm_cpu_ms_median: the same in process CPU time (all
//    threads), which a loaded machine inflates far less than wall time.
//  - setup_ms and first_frame_ms: building the renderer (texture generation,
//    uploads, shader compiles) and the first frame, reported separately.
#include <chrono>
#include <ctime>
#include <cmath>

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/stereo_range.h"
#include "sim/gl_context.h"
#include "sim/heightfield.h"
#include "sim/procedural_texture.h"
#include "sim/render_stereo.h"
#include "sim/renderer.h"
#include "sim/world_loader.h"
#include "tools/bench_registry.h"
#include "tools/command_registry.h"
#include "vehicle/camera_rig_config.h"

namespace lagr::tools {
namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
// Process CPU time over all threads (llvmpipe's and OpenCV's workers included):
// on a loaded machine wall time inflates, CPU time much less.
double CpuMsSince(std::clock_t c0) { return 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC; }

nlohmann::json RunRenderBench(const BenchOptions& options) {
  sim::ApplyLlvmpipeMallocFix();
  const std::string world_path = sim::ResolveWorldPath("field");
  const sim::World world = sim::LoadWorld(world_path);
  const sim::Heightfield heightfield = sim::Heightfield::Build(world);
  const vehicle::CameraRigConfig rig = vehicle::CameraRigConfig::LoadFile(SourceDir() + "/vehicle/lagr.yaml");
  const int warmup = options.quick ? 10 : 200;
  const int frames = options.repetitions > 0 ? options.repetitions : (options.quick ? 20 : 400);

  auto t0 = Clock::now();
  sim::Renderer renderer(world, heightfield);
  const double setup_ms = MsSince(t0);

  // The vehicle drives from the start toward the goal, 5 cm per tick.
  const Eigen::Vector2d start = world.course.start_m, goal = world.course.goal_m;
  const double yaw = std::atan2(goal.y() - start.y(), goal.x() - start.x());
  auto camera_pose = [&](int tick, int camera) {
    const double s = std::fmod(0.05 * tick, (goal - start).norm() - 1.0);
    const Eigen::Vector2d p = start + s * (goal - start).normalized();
    const Eigen::Isometry3d X_WV = sim::StandingPose(heightfield, p.x(), p.y(), yaw);
    Eigen::Isometry3d X_WC = X_WV * rig.X_VC(camera / 2);
    if (camera % 2 == 1) X_WC.translation() += X_WC.linear() * Eigen::Vector3d(rig.baseline_m, 0, 0);
    return X_WC;
  };
  const PinholeIntrinsics K = rig.Intrinsics();
  t0 = Clock::now();
  renderer.Render(camera_pose(0, 0), K);
  const double first_frame_ms = MsSince(t0);

  for (int i = 0; i < warmup; ++i) renderer.Render(camera_pose(i / 4, i % 4), K);
  std::vector<double> frame_ms;
  int64_t blades = 0, chunks = 0;
  std::clock_t c0 = std::clock();
  for (int i = 0; i < frames; ++i) {
    const Eigen::Isometry3d X_WC = camera_pose(i / 4, i % 4);
    t0 = Clock::now();
    const sim::RenderedView v = renderer.Render(X_WC, K);
    frame_ms.push_back(MsSince(t0));
    blades += renderer.last_stats().blades_drawn;
    chunks += renderer.last_stats().terrain_chunks_drawn;
  }
  const double frame_cpu_ms_mean = CpuMsSince(c0) / frames;

  // Stereo on real rendered pairs.
  perception::StereoRange stereo;
  const int nd = stereo.options().NumDisparitiesFor(K.fx_px, rig.baseline_m);
  const int bs = stereo.options().block_size;
  cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(0, nd, bs, 8 * bs * bs, 32 * bs * bs, 1, 63, 10, 100, 2,
                                                        cv::StereoSGBM::MODE_SGBM_3WAY);
  std::vector<double> sgbm_ms, range_ms, sgbm_cpu_ms;
  const int pairs = options.quick ? 4 : 40;
  for (int i = 0; i < pairs; ++i) {
    const int pair = i % 2;
    const Eigen::Isometry3d X_WV = sim::StandingPose(heightfield, start.x() + 0.5 * i, start.y(), yaw);
    const sim::StereoRenderResult r = sim::RenderStereoFrame(renderer, X_WV, rig.PairModel(pair), pair, 0.0,
                                                             {rig.noise_sigma, rig.exposure_gain}, sim::MixSeed(1, i), false);
    cv::Mat l, rr, lp, rp, disparity;
    cv::cvtColor(cv::Mat(K.height, K.width, CV_8UC3, const_cast<uint8_t*>(r.frame.left.data.data())), l, cv::COLOR_RGB2GRAY);
    cv::cvtColor(cv::Mat(K.height, K.width, CV_8UC3, const_cast<uint8_t*>(r.frame.right.data.data())), rr, cv::COLOR_RGB2GRAY);
    cv::copyMakeBorder(l, lp, 0, 0, nd, 0, cv::BORDER_REPLICATE);
    cv::copyMakeBorder(rr, rp, 0, 0, nd, 0, cv::BORDER_REPLICATE);
    for (int rep = 0; rep < 3; ++rep) {
      t0 = Clock::now();
      c0 = std::clock();
      sgbm->compute(lp, rp, disparity);
      if (i > 0) sgbm_ms.push_back(MsSince(t0));
      if (i > 0) sgbm_cpu_ms.push_back(CpuMsSince(c0));  // the first pair warms OpenCV's thread pool
      t0 = Clock::now();
      stereo.ComputeRange(r.frame, X_WV);
      if (i > 0) range_ms.push_back(MsSince(t0));
    }
  }

  return {{"world", world_path},
          {"width_px", K.width},
          {"height_px", K.height},
          {"gl_renderer", renderer.context().renderer()},
          {"gl_version", renderer.context().version()},
          {"blades_in_world", renderer.blade_count()},
          {"blades_drawn_mean", static_cast<double>(blades) / frames},
          {"setup_ms", setup_ms},
          {"first_frame_ms", first_frame_ms},
          {"warmup_frames", warmup},
          {"frames", frames},
          {"terrain_chunks_drawn_mean", static_cast<double>(chunks) / frames},
          {"frame_ms_median", Median(frame_ms)},
          {"frame_cpu_ms_mean", frame_cpu_ms_mean},
          {"four_camera_tick_ms_median", 4 * Median(frame_ms)},
          {"num_disparities", nd},
          {"opencv_threads", cv::getNumThreads()},
          {"sgbm_ms_median", Median(sgbm_ms)},
          {"sgbm_cpu_ms_median", Median(sgbm_cpu_ms)},
          {"stereo_range_ms_median", Median(range_ms)}};
}

const bool kRegistered = RegisterBench(
    {"render", "Four 320x240 cameras on worlds/field.yaml (render + read-back) and SGBM per pair", &RunRenderBench});

}  // namespace
}  // namespace lagr::tools
