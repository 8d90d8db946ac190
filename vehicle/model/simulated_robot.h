// SimulatedRobot: the simulated LAGR robot on one course, the facade that
// `lagr drive`, `lagr bench physics` and the course runner use. It owns the
// Bullet world (sim::PhysicsWorld), the skid-steer vehicle and its non-camera
// sensors, and advances them one fixed physics step per Step() on the
// simulation clock: each sensor's reading appears in the step's result on the
// steps where it is due (SampleClock), so a consumer sees exactly what the
// robot's interface would deliver, time-stamped in simulation seconds.
//
// Ground truth (true_pose(), true_velocity_W()) is beside it for evaluation
// only; the onboard side (pose filter, perception, planner) gets the readings.
// Reset() rebuilds the physics, vehicle and sensors from scratch for a new run
// on the same world, so run n of a seed is bit-identical whatever ran before;
// each run draws its sensor noise from its own stream (seed, run index).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "sim/world/heightfield.h"
#include "sim/physics/physics_world.h"
#include "sim/world/world.h"
#include "vehicle/model/bumper_sensor.h"
#include "vehicle/model/gps_sensor.h"
#include "vehicle/model/imu_sensor.h"
#include "vehicle/interface/command_msgs.h"
#include "vehicle/interface/sensor_msgs.h"
#include "vehicle/model/ir_ranger_sensor.h"
#include "vehicle/model/motor_state_sensor.h"
#include "vehicle/model/local_tangent_plane.h"
#include "vehicle/model/sample_clock.h"
#include "vehicle/model/sensor_config.h"
#include "vehicle/model/sensor_faults.h"
#include "vehicle/model/skid_steer_vehicle.h"
#include "vehicle/model/vehicle_config.h"
#include "vehicle/model/wheel_encoder_sensor.h"

namespace lagr::vehicle {

// What one step produced: the readings that became due on it, and the status.
struct RobotStepResult {
  double t_s = 0.0;
  bool ok = true;          // false once the physics diverged (then no readings)
  std::string error;       // why, when !ok
  std::optional<GpsFix> gps;
  std::optional<ImuSample> imu;
  std::optional<WheelEncoders> encoders;
  std::optional<IrRanges> ir;
  std::optional<BumperState> bumper;
  std::optional<MotorState> motors;

  bool has_reading() const { return gps || imu || encoders || ir || bumper || motors; }
};

class SimulatedRobot {
 public:
  // `world` and `heightfield` must outlive the robot. Starts at the course start.
  SimulatedRobot(const sim::World& world, const sim::Heightfield& heightfield, const VehicleConfig& vehicle,
                 const SensorConfig& sensors, uint64_t seed, sim::PhysicsOptions physics = {});
  ~SimulatedRobot();

  // The faults its sensors suffer (not owned; must outlive the robot; nullptr:
  // none). Each reading is sampled as without faults, then the faults at its
  // time act on it: the sensors' noise streams are the same either way.
  void SetFaults(const SensorFaults* faults) { faults_ = faults; }

  // Holds `command` for one physics step, advances it, samples what is due.
  RobotStepResult Step(const WheelCommand& command);

  // New run on the same world from X_WV_start (z is taken from the terrain).
  void Reset(const Eigen::Isometry3d& X_WV_start);
  // The course's start pose from the world file.
  Eigen::Isometry3d CourseStartPose() const;

  Eigen::Isometry3d true_pose() const { return vehicle_->X_WV(); }  // X_WV ground truth
  Eigen::Vector3d true_velocity_W() const { return vehicle_->velocity_W(); }
  double time_s() const { return physics_->time_s(); }
  double step_s() const { return physics_options_.step_s; }
  int run_index() const { return run_index_; }
  // Testing only (sim::PhysicsWorld::SetNanVelocityForTesting): the next Step() fails.
  void ProvokePhysicsFaultForTesting() { physics_->SetNanVelocityForTesting(); }

  const SkidSteerVehicle& vehicle() const { return *vehicle_; }
  const sim::PhysicsWorld& physics() const { return *physics_; }
  const VehicleConfig& vehicle_config() const { return vehicle_config_; }
  const SensorConfig& sensor_config() const { return sensor_config_; }

 private:
  void Build(const Eigen::Isometry3d& X_WV_start);
  void ApplyGpsFaults(GpsFix& fix);

  const sim::World& world_;
  const sim::Heightfield& heightfield_;
  const VehicleConfig vehicle_config_;
  const SensorConfig sensor_config_;
  const sim::PhysicsOptions physics_options_;
  const uint64_t seed_;
  int run_index_ = 0;
  const SensorFaults* faults_ = nullptr;
  LocalTangentPlane plane_;
  GpsFix last_delivered_fix_;  // the stale fields of a fix in a faulted outage

  std::unique_ptr<sim::PhysicsWorld> physics_;
  std::unique_ptr<SkidSteerVehicle> vehicle_;
  std::unique_ptr<GpsSensor> gps_;
  std::unique_ptr<ImuSensor> imu_;
  std::unique_ptr<WheelEncoderSensor> encoders_;
  std::unique_ptr<IrRangerSensor> ir_;
  std::unique_ptr<BumperSensor> bumper_;
  std::unique_ptr<MotorStateSensor> motors_;
  std::optional<SampleClock> gps_clock_, imu_clock_, encoder_clock_, ir_clock_, bumper_clock_, motor_clock_;
  // IMU: mean acceleration over its sample interval, from the COM velocity.
  Eigen::Vector3d imu_last_velocity_W_ = Eigen::Vector3d::Zero();
  double imu_last_t_s_ = 0.0;
};

}  // namespace lagr::vehicle
