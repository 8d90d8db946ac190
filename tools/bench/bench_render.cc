// `lagr bench render --out FILE.json`: the cameras on worlds/field.yaml.
//
//  - frame_ms_median: one 320x240 camera frame, render plus read-back of colour,
//    depth and labels (Renderer::Render), over the four cameras of the rig
//    while the vehicle moves along the course line, after a warm-up (llvmpipe
//    frame times keep falling for a couple of hundred frames).
//  - sgbm_ms_median: StereoSGBM (3-way) on one pair's grey images, as
//    perception/stereo/stereo_range.cc runs it (left padding included);
//    stereo_range_ms_median: the whole StereoRange::ComputeRange.
//  - sgbm_both_pairs_ms_median: both pairs of one camera tick matched side by
//    side, one on a worker thread; sgbm_ms_per_pair_side_by_side is half of it;
//    stereo_range_both_pairs_ms_median likewise for two ComputeRange calls. On a
//    quiet 2-core machine this was only ~4 % better than one pair after the
//    other (3-way SGBM already keeps both cores busy); vehicle/onboard/onboard_stack.cc
//    matches them side by side all the same, since in a course the serial
//    parts of ComputeRange then overlap too.
//  - frame_cpu_ms_mean, sgbm_cpu_ms_median: the same in process CPU time (all
//    threads), which a loaded machine inflates far less than wall time.
//  - shadows_*: the same frames with the world's lighting and with shadows on
//    (the static shadow map and the vehicle's chassis box as a caster),
//    alternately; shadows_cost_ratio_median is the median per-frame ratio,
//    shadow_map_ms the cost of drawing the shadow map for a sun;
//    vehicle_shadow_cost_ratio_median the same frame with the caster over
//    without it (static shadow only), drawn right after;
//    vehicle_shadow_caster_draws_mean the draw calls per frame that test the
//    caster (those its shadow may reach, RenderStats::caster_draws), against
//    vehicle_shadow_terrain_and_tile_draws_mean terrain chunks and blade
//    tiles drawn.
//  - auto_exposure_meter_us_median: metering one camera's frame for auto
//    exposure (sim/render/auto_exposure.h: MeterGrey, every 4th pixel of every
//    4th row), on a tick's four frames; auto_exposure_tick_us_median: what auto
//    exposure adds to a four-camera tick (four meterings, two gain updates);
//    auto_exposure_share_of_tick: that over four_camera_tick_ms_median.
//  - setup_ms and first_frame_ms: building the renderer (texture generation,
//    uploads, shader compiles) and the first frame, reported separately.
//  - barrier_*: the same rig on worlds/barrier.yaml (dense brush, ~575,000
//    blades) at poses along the worst stretch: the approach and corridor
//    entrance (x -16..-6, y 1.5, facing the bush wall ahead), the turn north,
//    lane 1 (x -6, y 2..29 going north) and lane 1 facing either bush wall.
//    One tick is the four cameras rendered as the course renders them (each
//    pair's level of detail from its midpoint); barrier_tick_ms_median, _p90
//    and _max over all poses, plus per stretch medians.
//    barrier_tick_cpu_ms_median: process CPU time of a tick (both llvmpipe
//    threads), less inflated by a loaded machine.
//    barrier_tick_ms_median_40x30: the same ticks at 1/8 the resolution (same
//    field of view): what is left there is per-vertex/per-triangle work, the
//    difference to the full figure is per-fragment work.
//    barrier_course_tick_ms_median, _p90: the same poses as `lagr course`
//    renders a tick: colour only plus camera noise, all four eyes drawn by one
//    renderer before any is read back (sim/render/parallel_stereo_renderer.h, the
//    course's default); barrier_course_tick_ms_median_2_renderers: the eyes
//    shared by two renderers, two each (--render-threads 2). Until session 6
//    the course drew one eye at a time on two renderers
//    (barrier_parallel_tick_ms_median, no longer measured).
//    barrier_course_tick_shadows_ms_median: those course ticks with shadows
//    on (the world's sun, the chassis as the caster), each pose also drawn
//    without them right before; barrier_shadows_cost_ratio_median the median
//    per-pose ratio of with over without, the shadows' cost where blades and
//    bush cores fill the views.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <future>
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "perception/stereo/stereo_range.h"
#include "sim/render/auto_exposure.h"
#include "sim/render/gl_context.h"
#include "sim/world/heightfield.h"
#include "sim/render/parallel_stereo_renderer.h"
#include "sim/render/procedural_texture.h"
#include "sim/render/render_stereo.h"
#include "sim/render/renderer.h"
#include "sim/render/shadow_caster.h"
#include "sim/world/world_loader.h"
#include "tools/bench/bench_registry.h"
#include "tools/lagr/command_registry.h"
#include "vehicle/interface/robot_description.h"
#include "vehicle/model/camera_rig_config.h"
#include "tools/common/data_dir.h"

namespace lagr::tools {
namespace {

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
// Process CPU time over all threads (llvmpipe's and OpenCV's workers included):
// on a loaded machine wall time inflates, CPU time much less.
double CpuMsSince(std::clock_t c0) { return 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC; }

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1);
  return v[k];
}

// Vehicle poses (x, y, yaw rad) along the corridor entrance and lane 1 of
// worlds/barrier.yaml, tagged by stretch.
struct BarrierPose {
  double x, y, yaw;
  const char* stretch;
};

std::vector<BarrierPose> BarrierPoses(bool quick) {
  constexpr double kDeg = 3.14159265358979323846 / 180;
  std::vector<BarrierPose> poses;
  const double step = quick ? 4.0 : 1.0;
  for (double x = -16; x <= -6 + 1e-9; x += step / 2) poses.push_back({x, 1.5, 0.0, "entrance"});
  for (double yaw = 0; yaw <= 90 + 1e-9; yaw += quick ? 45 : 10) poses.push_back({-6, 1.5, yaw * kDeg, "turn"});
  for (double y = 2; y <= 29 + 1e-9; y += step) poses.push_back({-6, y, 90 * kDeg, "lane"});
  for (double y = 4; y <= 28 + 1e-9; y += 4 * step) {
    poses.push_back({-6, y, 0.0, "facing_wall"});
    poses.push_back({-6, y, 180 * kDeg, "facing_wall"});
  }
  return poses;
}

nlohmann::json BarrierFigures(const vehicle::CameraRigConfig& rig, const RobotBody& body, const BenchOptions& options) {
  const std::string world_path = sim::ResolveWorldPath("barrier");
  const sim::World world = sim::LoadWorld(world_path);
  const sim::Heightfield heightfield = sim::Heightfield::Build(world);
  auto t0 = Clock::now();
  sim::Renderer renderer(world, heightfield);
  const double setup_ms = MsSince(t0);
  const PinholeIntrinsics K = rig.Intrinsics();
  PinholeIntrinsics K_small = K;
  K_small.width = K.width / 8;
  K_small.height = K.height / 8;
  K_small.fx_px = K_small.fy_px = K.fx_px / 8;
  K_small.cx_px = 0.5 * (K_small.width - 1);
  K_small.cy_px = 0.5 * (K_small.height - 1);
  int64_t blades = 0;
  // One tick: both pairs, each eye with the pair's midpoint as LOD origin.
  auto tick = [&](const BarrierPose& p, const PinholeIntrinsics& k) {
    const Eigen::Isometry3d X_WV = sim::StandingPose(heightfield, p.x, p.y, p.yaw);
    const auto t = Clock::now();
    for (int pair = 0; pair < 2; ++pair) {
      const sim::StereoEyePoses eyes = sim::EyePoses(X_WV, rig.PairModel(pair));
      for (const Eigen::Isometry3d& X_WC : {eyes.X_WL, eyes.X_WR}) {
        renderer.Render(X_WC, k, eyes.midpoint_W());
        blades += renderer.last_stats().blades_drawn;
      }
    }
    return MsSince(t);
  };
  const std::vector<BarrierPose> poses = BarrierPoses(options.quick);
  const int warmup = options.quick ? 2 : 20;
  for (int i = 0; i < warmup; ++i) tick(poses[static_cast<size_t>(i) % poses.size()], K);
  blades = 0;
  const int reps = options.quick ? 1 : 3;
  std::vector<double> all, small, cpu;
  std::map<std::string, std::vector<double>> by_stretch;
  for (int r = 0; r < reps; ++r) {
    for (const BarrierPose& p : poses) {
      const std::clock_t c0 = std::clock();
      const double ms = tick(p, K);
      cpu.push_back(CpuMsSince(c0));
      all.push_back(ms);
      by_stretch[p.stretch].push_back(ms);
    }
  }
  const double blades_per_tick = static_cast<double>(blades) / static_cast<double>(all.size());
  for (const BarrierPose& p : poses) small.push_back(tick(p, K_small));

  // The same ticks as `lagr course` draws them: colour only, camera noise.
  const std::array<StereoPairModel, 2> models = {rig.PairModel(0), rig.PairModel(1)};
  const sim::CameraNoise pair_noise{rig.noise_sigma, rig.exposure_gain};
  const std::array<sim::CameraNoise, 2> noise = {pair_noise, pair_noise};
  const auto course_ticks = [&](int renderers) {
    std::vector<double> ms;
    sim::ParallelStereoRenderer course_renderer(world, heightfield, renderers);
    uint64_t frame = 0;
    auto course_tick = [&](const BarrierPose& p) {
      const Eigen::Isometry3d X_WV = sim::StandingPose(heightfield, p.x, p.y, p.yaw);
      const std::array<uint64_t, 2> seeds = {MixSeed(1, 2 * frame), MixSeed(1, 2 * frame + 1)};
      ++frame;
      const auto t = Clock::now();
      course_renderer.Render(X_WV, models, 0.0, noise, seeds, false, false);
      return MsSince(t);
    };
    for (int i = 0; i < warmup; ++i) course_tick(poses[static_cast<size_t>(i) % poses.size()]);
    for (int r = 0; r < reps; ++r)
      for (const BarrierPose& p : poses) ms.push_back(course_tick(p));
    return ms;
  };
  const std::vector<double> course = course_ticks(1);
  const std::vector<double> course_2 = course_ticks(2);

  // The same course ticks with shadows (the world's sun, the chassis as the
  // caster) and without, one after the other at each pose, so load falls on
  // both alike; the ratio is the median over poses of with / without.
  std::vector<double> shadowed_ms, shadow_ratio;
  {
    sim::ParallelStereoRenderer course_renderer(world, heightfield, 1);
    sim::Lighting shadowed = world.course.lighting;
    shadowed.shadows = true;
    course_renderer.SetLighting(shadowed);  // draws the shadow map, kept for the same sun
    uint64_t frame = 0;
    auto course_tick = [&](const BarrierPose& p, bool shadows) {
      const Eigen::Isometry3d X_WV = sim::StandingPose(heightfield, p.x, p.y, p.yaw);
      const std::array<uint64_t, 2> seeds = {MixSeed(1, 2 * frame), MixSeed(1, 2 * frame + 1)};
      ++frame;
      course_renderer.SetLighting(shadows ? shadowed : world.course.lighting);
      const auto t = Clock::now();
      course_renderer.Render(X_WV, models, 0.0, noise, seeds, false, false,
                             shadows ? std::optional<sim::ShadowCaster>(sim::ChassisShadowCaster(body, X_WV))
                                     : std::nullopt);
      return MsSince(t);
    };
    for (int i = 0; i < warmup; ++i) course_tick(poses[static_cast<size_t>(i) % poses.size()], i % 2 == 1);
    for (int r = 0; r < reps; ++r) {
      for (const BarrierPose& p : poses) {
        const double plain = course_tick(p, false);
        shadowed_ms.push_back(course_tick(p, true));
        shadow_ratio.push_back(shadowed_ms.back() / plain);
      }
    }
  }
  nlohmann::json j = {{"barrier_world", world_path},
                      {"barrier_setup_ms", setup_ms},
                      {"barrier_blades_in_world", renderer.blade_count()},
                      {"barrier_blades_dropped_for_cores", renderer.blades_dropped_for_cores()},
                      {"barrier_core_boxes", renderer.vegetation_core_boxes()},
                      {"barrier_poses", poses.size()},
                      {"barrier_ticks", all.size()},
                      {"barrier_blades_drawn_per_tick_mean", blades_per_tick},
                      {"barrier_tick_ms_median", Median(all)},
                      {"barrier_tick_ms_p90", Percentile(all, 0.9)},
                      {"barrier_tick_ms_max", Percentile(all, 1.0)},
                      {"barrier_tick_cpu_ms_median", Median(cpu)},
                      {"barrier_tick_ms_median_40x30", Median(small)},
                      {"barrier_course_tick_ms_median", Median(course)},
                      {"barrier_course_tick_ms_p90", Percentile(course, 0.9)},
                      {"barrier_course_tick_ms_median_2_renderers", Median(course_2)},
                      {"barrier_course_tick_shadows_ms_median", Median(shadowed_ms)},
                      {"barrier_shadows_cost_ratio_median", Median(shadow_ratio)}};
  for (const auto& [name, v] : by_stretch) j["barrier_tick_ms_median_" + name] = Median(v);
  return j;
}

nlohmann::json RunRenderBench(const BenchOptions& options) {
  sim::ApplyLlvmpipeMallocFix();
  const std::string world_path = sim::ResolveWorldPath("field");
  const sim::World world = sim::LoadWorld(world_path);
  const sim::Heightfield heightfield = sim::Heightfield::Build(world);
  const vehicle::CameraRigConfig rig = vehicle::CameraRigConfig::LoadFile(DataPath("vehicle/lagr.yaml"));
  const RobotDescription robot = RobotDescription::LoadFile(DataPath("vehicle/lagr.yaml"));
  const int warmup = options.quick ? 10 : 200;
  const int frames = options.repetitions > 0 ? options.repetitions : (options.quick ? 20 : 400);

  auto t0 = Clock::now();
  sim::Renderer renderer(world, heightfield);
  const double setup_ms = MsSince(t0);

  // The vehicle drives from the start toward the goal, 5 cm per tick.
  const Eigen::Vector2d start = world.course.start_m, goal = world.course.goal_m;
  const double yaw = std::atan2(goal.y() - start.y(), goal.x() - start.x());
  auto vehicle_pose = [&](int tick) {
    const double s = std::fmod(0.05 * tick, (goal - start).norm() - 1.0);
    const Eigen::Vector2d p = start + s * (goal - start).normalized();
    return sim::StandingPose(heightfield, p.x(), p.y(), yaw);
  };
  auto camera_pose = [&](int tick, int camera) {
    const sim::StereoEyePoses eyes = sim::EyePoses(vehicle_pose(tick), rig.PairModel(camera / 2));
    return camera % 2 == 0 ? eyes.X_WL : eyes.X_WR;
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

  // Auto exposure: each tick meters its four frames (the first tick's here:
  // left and right eye of pair 0, then of pair 1) and updates two gains.
  // Timed 100 ticks at a time (one metering takes microseconds).
  std::vector<sim::RenderedView> views;
  for (int camera = 0; camera < 4; ++camera) views.push_back(renderer.Render(camera_pose(0, camera), K));
  std::array<sim::AutoExposure, 2> exposure = {
      sim::AutoExposure(rig.auto_exposure, rig.period_s(), rig.exposure_gain),
      sim::AutoExposure(rig.auto_exposure, rig.period_s(), rig.exposure_gain)};
  std::vector<double> meter_us, exposure_tick_us;
  double metered_sum = 0;  // reported, so the metering is not optimized away
  int64_t meterings = 0;
  for (int rep = 0; rep < (options.quick ? 20 : 200); ++rep) {
    constexpr int kTicks = 100;
    t0 = Clock::now();
    for (int k = 0; k < kTicks; ++k) metered_sum += sim::MeterGrey(views[static_cast<std::size_t>(k) % 4].rgb);
    meterings += kTicks;
    meter_us.push_back(1000.0 * MsSince(t0) / kTicks);
    t0 = Clock::now();
    for (int k = 0; k < kTicks; ++k) {
      for (int pair = 0; pair < 2; ++pair) {
        const std::size_t eye = 2 * static_cast<std::size_t>(pair);
        const double grey = 0.5 * (sim::MeterGrey(views[eye].rgb) + sim::MeterGrey(views[eye + 1].rgb));
        exposure[static_cast<std::size_t>(pair)].Update(grey);
      }
    }
    exposure_tick_us.push_back(1000.0 * MsSince(t0) / kTicks);
  }

  // Shadows: the same poses drawn with and without them, one after the other
  // (so load falls on both alike); the cost ratio is the median over poses of
  // with / without. shadow_map_ms: drawing the shadow map for a new sun.
  sim::Lighting shadowed = world.course.lighting;
  shadowed.shadows = true;
  t0 = Clock::now();
  renderer.SetLighting(shadowed);
  const double shadow_map_ms = MsSince(t0);
  std::vector<double> plain_ms, shadow_ms, shadow_ratio, plain_cpu_ms, shadow_cpu_ms, static_ms, caster_ratio;
  int64_t caster_draws = 0, shadow_draws = 0;
  const int shadow_frames = std::max(8, frames / 2);
  for (int i = 0; i < shadow_frames; ++i) {
    const Eigen::Isometry3d X_WC = camera_pose(i / 4, i % 4);
    renderer.SetLighting(world.course.lighting);
    t0 = Clock::now();
    std::clock_t cpu0 = std::clock();
    renderer.Render(X_WC, K);
    plain_ms.push_back(MsSince(t0));
    plain_cpu_ms.push_back(CpuMsSince(cpu0));
    const sim::ShadowCaster caster = sim::ChassisShadowCaster(robot.body, vehicle_pose(i / 4));
    renderer.SetLighting(shadowed);
    t0 = Clock::now();
    cpu0 = std::clock();
    renderer.Render(X_WC, K, std::nullopt, {}, caster);
    shadow_ms.push_back(MsSince(t0));
    shadow_cpu_ms.push_back(CpuMsSince(cpu0));
    caster_draws += renderer.last_stats().caster_draws;
    shadow_draws += renderer.last_stats().terrain_chunks_drawn + renderer.last_stats().vegetation_tiles_drawn;
    shadow_ratio.push_back(shadow_ms.back() / plain_ms.back());
    // The vehicle's shadow alone: the same frame with the static shadow only.
    t0 = Clock::now();
    renderer.Render(X_WC, K);
    static_ms.push_back(MsSince(t0));
    caster_ratio.push_back(shadow_ms.back() / static_ms.back());
  }
  renderer.SetLighting(world.course.lighting);

  // Stereo on real rendered pairs: each pair alone, and both pairs of one
  // camera tick side by side (one on a worker thread).
  perception::StereoRange stereo, stereo_other;
  const perception::StereoOptions& so = stereo.options();
  const int nd = so.NumDisparitiesFor(K.fx_px, rig.baseline_m);
  const int bs = so.block_size;
  auto make_sgbm = [&] {
    return cv::StereoSGBM::create(0, nd, bs, 8 * bs * bs, 32 * bs * bs, so.disp12_max_diff, so.pre_filter_cap,
                                  so.uniqueness_ratio, so.speckle_window, so.speckle_range, cv::StereoSGBM::MODE_SGBM_3WAY);
  };
  cv::Ptr<cv::StereoSGBM> sgbm = make_sgbm(), sgbm_other = make_sgbm();
  auto padded_grey = [&](const ImageRgb8& img) {
    cv::Mat grey, padded;
    cv::cvtColor(cv::Mat(K.height, K.width, CV_8UC3, const_cast<uint8_t*>(img.data.data())), grey, cv::COLOR_RGB2GRAY);
    cv::copyMakeBorder(grey, padded, 0, 0, nd, 0, cv::BORDER_REPLICATE);
    return padded;
  };
  std::vector<double> sgbm_ms, range_ms, sgbm_cpu_ms, sgbm_both_ms, range_both_ms;
  const int ticks = options.quick ? 3 : 20;
  for (int i = 0; i < ticks; ++i) {
    const Eigen::Isometry3d X_WV = sim::StandingPose(heightfield, start.x() + 1.0 * i, start.y(), yaw);
    std::array<sim::StereoRenderResult, 2> r;
    std::array<cv::Mat, 2> lp, rp;
    for (int pair = 0; pair < 2; ++pair) {
      r[pair] = sim::RenderStereoFrame(renderer, X_WV, rig.PairModel(pair), pair, 0.0,
                                       {rig.noise_sigma, rig.exposure_gain}, MixSeed(1, 2 * i + pair), false);
      lp[pair] = padded_grey(r[pair].frame.left);
      rp[pair] = padded_grey(r[pair].frame.right);
    }
    for (int rep = 0; rep < 3; ++rep) {
      const bool record = i > 0;  // the first tick warms OpenCV's thread pool
      for (int pair = 0; pair < 2; ++pair) {
        cv::Mat disparity;
        t0 = Clock::now();
        c0 = std::clock();
        sgbm->compute(lp[pair], rp[pair], disparity);
        if (record) sgbm_ms.push_back(MsSince(t0));
        if (record) sgbm_cpu_ms.push_back(CpuMsSince(c0));
        t0 = Clock::now();
        stereo.ComputeRange(r[pair].frame, X_WV);
        if (record) range_ms.push_back(MsSince(t0));
      }
      cv::Mat d0, d1;
      t0 = Clock::now();
      auto other = std::async(std::launch::async, [&] { sgbm_other->compute(lp[1], rp[1], d1); });
      sgbm->compute(lp[0], rp[0], d0);
      other.get();
      if (record) sgbm_both_ms.push_back(MsSince(t0));
      t0 = Clock::now();
      auto other_range = std::async(std::launch::async, [&] { return stereo_other.ComputeRange(r[1].frame, X_WV); });
      stereo.ComputeRange(r[0].frame, X_WV);
      other_range.get();
      if (record) range_both_ms.push_back(MsSince(t0));
    }
  }

  nlohmann::json barrier = BarrierFigures(rig, robot.body, options);
  nlohmann::json out = {{"world", world_path},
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
          {"auto_exposure_meter_us_median", Median(meter_us)},
          {"auto_exposure_tick_us_median", Median(exposure_tick_us)},
          {"auto_exposure_share_of_tick", Median(exposure_tick_us) / (1000.0 * 4 * Median(frame_ms))},
          {"auto_exposure_metered_grey_mean", metered_sum / static_cast<double>(meterings)},
          {"auto_exposure_gains", {exposure[0].gain(), exposure[1].gain()}},
          {"shadow_map_ms", shadow_map_ms},
          {"shadow_map_px", renderer.options().shadow_map_px},
          {"shadows_off_frame_ms_median", Median(plain_ms)},
          {"shadows_on_frame_ms_median", Median(shadow_ms)},
          {"shadows_cost_ratio_median", Median(shadow_ratio)},
          {"shadows_static_only_frame_ms_median", Median(static_ms)},
          {"vehicle_shadow_cost_ratio_median", Median(caster_ratio)},
          {"vehicle_shadow_caster_draws_mean", static_cast<double>(caster_draws) / shadow_frames},
          {"vehicle_shadow_terrain_and_tile_draws_mean", static_cast<double>(shadow_draws) / shadow_frames},
          {"shadows_off_frame_cpu_ms_median", Median(plain_cpu_ms)},
          {"shadows_on_frame_cpu_ms_median", Median(shadow_cpu_ms)},
          {"shadows_cpu_cost_ratio", Median(shadow_cpu_ms) / Median(plain_cpu_ms)},
          {"num_disparities", nd},
          {"opencv_threads", cv::getNumThreads()},
          {"sgbm_ms_median", Median(sgbm_ms)},
          {"sgbm_cpu_ms_median", Median(sgbm_cpu_ms)},
          {"sgbm_both_pairs_ms_median", Median(sgbm_both_ms)},
          {"sgbm_ms_per_pair_side_by_side", 0.5 * Median(sgbm_both_ms)},
          {"stereo_range_ms_median", Median(range_ms)},
          {"stereo_range_both_pairs_ms_median", Median(range_both_ms)}};
  out.update(barrier);
  return out;
}

const bool kRegistered = RegisterBench(
    {"render", "Four 320x240 cameras on worlds/field.yaml and in the barrier corridor (render + read-back), SGBM per pair", &RunRenderBench});

}  // namespace
}  // namespace lagr::tools
