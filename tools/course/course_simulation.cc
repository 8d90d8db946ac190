#include "tools/course/course_simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "sim/render/shadow_caster.h"
#include "tools/common/seed_stream.h"

namespace lagr::tools {
namespace {

std::vector<StereoPairModel> PairModels(const vehicle::CameraRigConfig& rig) {
  std::vector<StereoPairModel> models;
  for (std::size_t p = 0; p < rig.pairs.size(); ++p) models.push_back(rig.PairModel(static_cast<int>(p)));
  return models;
}

}  // namespace

int StepsPer(double period_s, double step_s) {
  return std::max(1, static_cast<int>(std::lround(period_s / step_s)));
}

CourseSimulation::CourseSimulation(const sim::World& world, const sim::Heightfield& heightfield,
                                   const vehicle::VehicleConfig& vehicle, const vehicle::SensorConfig& sensors,
                                   const vehicle::CameraRigConfig& rig, uint64_t seed,
                                   const CourseSimulationOptions& options)
    : course_(world.course),
      robot_(world, heightfield, vehicle, sensors, seed),
      faults_(options.faults.empty() ? nullptr : std::make_unique<vehicle::SensorFaults>(options.faults, seed)),
      fault_horizon_s_(options.fault_horizon_s),
      noise_{rig.noise_sigma, rig.exposure_gain},
      light_variants_(options.light_variants),
      pair_models_(PairModels(rig)),
      body_(vehicle.body),
      seed_(seed),
      ideal_depth_(options.ideal_depth),
      camera_steps_(StepsPer(rig.period_s(), robot_.step_s())) {
  if (options.cameras) {
    renderer_ = std::make_unique<sim::ParallelStereoRenderer>(world, heightfield, options.render_threads);
  }
  if (rig.exposure == sim::ExposureMode::kAuto) {
    exposure_.assign(pair_models_.size(), sim::AutoExposure(rig.auto_exposure, rig.period_s(), rig.exposure_gain));
  }
  if (!light_variants_.empty() && !options.cameras) {
    throw std::invalid_argument("course simulation: light variants need the cameras");
  }
  for (std::size_t l = 0; l < light_variants_.size(); ++l) {
    // One thread each: one context draws at a time anyway (parallel_stereo_renderer.h).
    light_renderers_.push_back(std::make_unique<sim::ParallelStereoRenderer>(world, heightfield, 1));
    light_exposure_.push_back(exposure_);
  }
  robot_.SetFaults(faults_.get());
}

void CourseSimulation::StartRun(int run, const Eigen::Isometry3d& X_WV_start) {
  if (run > 1) robot_.Reset(X_WV_start);
  run_ = run;
  run_step_ = 0;
  if (renderer_) renderer_->SetLighting(course_.LightingOfRun(run));
  for (std::size_t l = 0; l < light_renderers_.size(); ++l) {
    light_renderers_[l]->SetLighting(light_variants_[l].Apply(course_.LightingOfRun(run)));
    for (sim::AutoExposure& e : light_exposure_[l]) e.Reset();
  }
  late_.clear();  // a late tick of the previous run is lost with it
  for (sim::AutoExposure& e : exposure_) e.Reset();
  if (faults_) faults_->StartRun(run, fault_horizon_s_);
}

SimulationStep CourseSimulation::Step(const WheelCommand& command, bool with_truth, std::vector<RobotInput>& stream) {
  const vehicle::RobotStepResult s = robot_.Step(command);
  ++run_step_;
  SimulationStep out;
  out.t_s = s.t_s;
  out.ok = s.ok;
  out.error = s.error;
  if (!s.ok) return out;
  if (s.imu) stream.emplace_back(*s.imu);
  if (s.encoders) stream.emplace_back(*s.encoders);
  if (s.gps) stream.emplace_back(*s.gps);
  if (s.ir) stream.emplace_back(*s.ir);
  if (s.bumper) stream.emplace_back(*s.bumper);
  if (s.motors) stream.emplace_back(*s.motors);
  if (renderer_ && run_step_ % camera_steps_ == 0) {
    const vehicle::CameraTickFate fate = faults_ ? faults_->CameraTick(s.t_s) : vehicle::CameraTickFate{};
    if (!fate.dropped) {
      const std::size_t n = pair_models_.size();
      std::vector<uint64_t> noise_seeds(n);
      for (std::size_t p = 0; p < n; ++p) {
        noise_seeds[p] = MixSeed(seed_, (static_cast<uint64_t>(run_) << 40) + static_cast<uint64_t>(tick_) * n + p);
      }
      // The light variants' labels check needs the drive's truth.
      const bool render_truth = with_truth || !light_renderers_.empty();
      const sim::ShadowCaster caster = sim::ChassisShadowCaster(body_, robot_.true_pose());
      std::vector<sim::StereoRenderResult> rendered = renderer_->Render(
          robot_.true_pose(), pair_models_, s.t_s, PairNoise(exposure_), noise_seeds, render_truth, ideal_depth_, caster);
      std::vector<CameraTick> light_ticks = RenderLightVariants(s.t_s, rendered, noise_seeds, caster);
      CameraTick tick{s.t_s, {}};
      std::vector<sim::RenderedView> truth;
      for (sim::StereoRenderResult& r : rendered) {
        // The camera meters every frame it takes, delivered or not.
        if (!exposure_.empty()) exposure_[static_cast<std::size_t>(r.frame.pair_index)].Update(r.metered_grey);
        if (faults_ && faults_->PairLost(s.t_s, r.frame.pair_index)) continue;
        tick.frames.push_back(std::move(r.frame));
        if (with_truth) truth.push_back(std::move(r.left_truth));
      }
      if (tick.frames.empty()) {
        // Every pair lost: nothing to deliver.
      } else if (fate.delay_s > 0.0) {
        late_.push_back({run_step_ + StepsPer(fate.delay_s, robot_.step_s()), std::move(tick), std::move(truth),
                         std::move(light_ticks)});
      } else {
        stream.emplace_back(std::move(tick));
        out.left_truth = std::move(truth);
        out.light_ticks = std::move(light_ticks);
        out.camera_tick = true;
      }
    }
    ++tick_;
  }
  if (!out.camera_tick) {
    for (auto it = late_.begin(); it != late_.end(); ++it) {
      if (it->due_step > run_step_) continue;
      stream.emplace_back(std::move(it->tick));
      out.left_truth = std::move(it->left_truth);
      out.light_ticks = std::move(it->light_ticks);
      out.camera_tick = true;
      late_.erase(it);
      break;
    }
  }
  return out;
}

namespace {

void RequireSameLabels(const sim::LabelImage& variant, const sim::LabelImage& drive, const std::string& light,
                       double t_s, int pair_index, const char* eye) {
  if (variant.width != drive.width || variant.height != drive.height || variant.material_id != drive.material_id ||
      variant.true_class != drive.true_class) {
    throw std::logic_error(fmt::format("light variant '{}': the {} eye's true labels of pair {} at t = {:.3f} s differ "
                                       "from the drive's (labels must not depend on the light)",
                                       light, eye, pair_index, t_s));
  }
}

}  // namespace

std::vector<sim::CameraNoise> CourseSimulation::PairNoise(const std::vector<sim::AutoExposure>& exposure) const {
  std::vector<sim::CameraNoise> noise(pair_models_.size(), noise_);
  for (std::size_t p = 0; p < exposure.size(); ++p) noise[p].exposure_gain = exposure[p].gain();
  return noise;
}

std::vector<CameraTick> CourseSimulation::RenderLightVariants(double t_s,
                                                              const std::vector<sim::StereoRenderResult>& drive,
                                                              std::span<const uint64_t> noise_seeds,
                                                              const sim::ShadowCaster& caster) {
  std::vector<CameraTick> ticks;
  for (std::size_t l = 0; l < light_renderers_.size(); ++l) {
    std::vector<sim::StereoRenderResult> rendered = light_renderers_[l]->Render(
        robot_.true_pose(), pair_models_, t_s, PairNoise(light_exposure_[l]), noise_seeds, true, ideal_depth_, caster);
    CameraTick tick{t_s, {}};
    for (std::size_t k = 0; k < rendered.size(); ++k) {
      sim::StereoRenderResult& r = rendered[k];
      const int pair = r.frame.pair_index;
      RequireSameLabels(r.left_truth.labels, drive.at(k).left_truth.labels, light_variants_[l].name, t_s, pair, "left");
      RequireSameLabels(r.right_truth.labels, drive.at(k).right_truth.labels, light_variants_[l].name, t_s, pair,
                        "right");
      if (!light_exposure_[l].empty()) light_exposure_[l][static_cast<std::size_t>(pair)].Update(r.metered_grey);
      if (faults_ && faults_->PairLost(t_s, pair)) continue;
      tick.frames.push_back(std::move(r.frame));
    }
    ticks.push_back(std::move(tick));
  }
  return ticks;
}

}  // namespace lagr::tools
