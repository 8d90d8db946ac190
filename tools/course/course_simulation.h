// CourseSimulation: the simulator's side of a course. It steps the Bullet world
// and the vehicle's sensors, renders the cameras when a camera tick falls due,
// and writes what the robot receives, in order, into the robot's input stream
// (vehicle/interface/robot_stream.h). It decides nothing about the robot: the
// course runner feeds the stream to the onboard software and the observers.
//
// Cadence on the physics clock (SimulatedRobot::step_s): each sensor at its own
// rate (vehicle/model/sample_clock.h), the cameras every round(camera period /
// step) steps of a run; a tick's four images get their pixel noise from a
// stream of (seed, run, tick, pair) of their own. With `cameras.exposure:
// auto` each pair has its own gain (sim/render/auto_exposure.h), back at the
// start gain at each run's start, updated by every tick it renders.
//
// Sensor faults (vehicle/model/sensor_faults.h) act here and in the simulated
// robot's sensors only: a dropped camera tick is not rendered, a late one is
// delivered delay_s later with its capture stamp (never in the same step as
// another tick), a lost pair's frame is left out of the tick (a tick with no
// frame left is not delivered).
//
// Light variants (tools/course/light_variant.h): each camera tick is also
// rendered under each variant's lighting, by a renderer of its own, at the
// same true poses with the same noise seeds and vehicle shadow; the variant's
// frames are those the drive's tick delivers (a lost pair is lost in each),
// each pair with its own auto exposure per variant. The true labels do not
// depend on the light: a variant's must equal the drive's, pixel for pixel
// (std::logic_error otherwise).
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sim/render/auto_exposure.h"
#include "sim/render/parallel_stereo_renderer.h"
#include "sim/render/renderer.h"
#include "sim/world/heightfield.h"
#include "sim/world/world.h"
#include "tools/course/light_variant.h"
#include "vehicle/interface/robot_stream.h"
#include "vehicle/model/camera_rig_config.h"
#include "vehicle/model/fault_schedule.h"
#include "vehicle/model/sensor_config.h"
#include "vehicle/model/sensor_faults.h"
#include "vehicle/model/simulated_robot.h"
#include "vehicle/model/vehicle_config.h"

namespace lagr::tools {

// Steps per period on a clock of step_s (at least 1).
int StepsPer(double period_s, double step_s);

struct CourseSimulationOptions {
  bool cameras = true;         // false: no renderer (the oracle plans on the true map)
  int render_threads = 1;      // sim/render/parallel_stereo_renderer.h; results do not depend on it
  bool ideal_depth = false;    // render depth into each frame (`stereo: ideal`)
  vehicle::FaultSchedule faults;  // none by default
  double fault_horizon_s = 0.0;   // random faults are drawn over this much of each run
  std::vector<LightVariant> light_variants;  // none by default; needs cameras
};

// What one physics step produced besides the stream.
struct SimulationStep {
  double t_s = 0.0;
  bool ok = true;               // false once the physics diverged
  std::string error;
  bool camera_tick = false;     // a CameraTick was appended
  // With truth requested, per pair the left eye's truth (depth, labels) of this tick.
  std::vector<sim::RenderedView> left_truth;
  // With light variants and a camera tick: per variant, the same tick
  // rendered under its light (the same frames, in the same order).
  std::vector<CameraTick> light_ticks;
};

class CourseSimulation {
 public:
  // `world` and `heightfield` must outlive the simulation.
  CourseSimulation(const sim::World& world, const sim::Heightfield& heightfield,
                   const vehicle::VehicleConfig& vehicle, const vehicle::SensorConfig& sensors,
                   const vehicle::CameraRigConfig& rig, uint64_t seed, const CourseSimulationOptions& options);

  // A new run from X_WV_start (run 1 starts where the robot was built), in
  // the light the world's course gives run `run` (sim::Course::LightingOfRun).
  void StartRun(int run, const Eigen::Isometry3d& X_WV_start);
  // Holds `command` for one physics step and appends, in order, the readings
  // that fell due and the camera tick if one did. Truth for the tick's left
  // eyes is read back only `with_truth`.
  SimulationStep Step(const WheelCommand& command, bool with_truth, std::vector<RobotInput>& stream);

  Eigen::Isometry3d CourseStartPose() const { return robot_.CourseStartPose(); }
  Eigen::Isometry3d true_pose() const { return robot_.true_pose(); }
  double time_s() const { return robot_.time_s(); }
  // Testing only (sim::PhysicsWorld::SetNanVelocityForTesting): the next Step() fails.
  void ProvokePhysicsFaultForTesting() { robot_.ProvokePhysicsFaultForTesting(); }
  double step_s() const { return robot_.step_s(); }
  std::size_t pair_count() const { return pair_models_.size(); }
  // The faults at work; nullptr without a schedule.
  const vehicle::SensorFaults* faults() const { return faults_.get(); }

 private:
  struct LateTick {
    int64_t due_step = 0;  // run step to deliver on (or after)
    CameraTick tick;
    std::vector<sim::RenderedView> left_truth;
    std::vector<CameraTick> light_ticks;
  };
  // Each pair's camera noise, its gain the pair's auto exposure's if any.
  std::vector<sim::CameraNoise> PairNoise(const std::vector<sim::AutoExposure>& exposure) const;
  // Renders the tick at `t_s` under every light variant, with the drive's
  // noise seeds and vehicle shadow; `drive` is the drive's own render of it
  // (its truth read back), for the labels check.
  std::vector<CameraTick> RenderLightVariants(double t_s, const std::vector<sim::StereoRenderResult>& drive,
                                              std::span<const uint64_t> noise_seeds, const sim::ShadowCaster& caster);

  const sim::Course& course_;
  vehicle::SimulatedRobot robot_;
  std::unique_ptr<vehicle::SensorFaults> faults_;
  const double fault_horizon_s_;
  std::deque<LateTick> late_;
  std::unique_ptr<sim::ParallelStereoRenderer> renderer_;
  const sim::CameraNoise noise_;
  std::vector<sim::AutoExposure> exposure_;  // one per pair with auto exposure, else none
  const std::vector<LightVariant> light_variants_;
  std::vector<std::unique_ptr<sim::ParallelStereoRenderer>> light_renderers_;  // per light variant
  std::vector<std::vector<sim::AutoExposure>> light_exposure_;                 // per light variant, as exposure_
  const std::vector<StereoPairModel> pair_models_;
  const RobotBody body_;  // its chassis casts the vehicle's shadow
  const uint64_t seed_;
  const bool ideal_depth_;
  const int camera_steps_;
  int run_ = 1;
  int64_t run_step_ = 0;   // physics steps since the run started
  int64_t tick_ = 0;       // camera ticks since the course started
};

}  // namespace lagr::tools
