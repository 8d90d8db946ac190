#include "vehicle/model/simulated_robot.h"
#include "tools/common/seed_stream.h"

namespace lagr::vehicle {

SimulatedRobot::SimulatedRobot(const sim::World& world, const sim::Heightfield& heightfield,
                               const VehicleConfig& vehicle, const SensorConfig& sensors, uint64_t seed,
                               sim::PhysicsOptions physics)
    : world_(world),
      heightfield_(heightfield),
      vehicle_config_(vehicle),
      sensor_config_(sensors),
      physics_options_(physics),
      seed_(seed),
      plane_(world.course.origin_latitude_deg, world.course.origin_longitude_deg) {
  vehicle_config_.Validate();
  sensor_config_.Validate();
  physics_options_.Validate();
  Build(CourseStartPose());
}

SimulatedRobot::~SimulatedRobot() {
  vehicle_.reset();  // the chassis leaves the Bullet world before the world goes
  physics_.reset();
}

Eigen::Isometry3d SimulatedRobot::CourseStartPose() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(world_.course.start_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(world_.course.start_m.x(), world_.course.start_m.y(), 0.0);
  return X;
}

void SimulatedRobot::Reset(const Eigen::Isometry3d& X_WV_start) {
  ++run_index_;
  Build(X_WV_start);
}

void SimulatedRobot::Build(const Eigen::Isometry3d& X_WV_start) {
  vehicle_.reset();
  physics_.reset();
  physics_ = std::make_unique<sim::PhysicsWorld>(world_, heightfield_, physics_options_);
  vehicle_ = std::make_unique<SkidSteerVehicle>(*physics_, vehicle_config_, X_WV_start, /*on_ground=*/true);
  // One noise stream per run: SplitMix of (seed, run) inside SensorRng.
  const uint64_t run_seed = seed_ * 0x100000001B3ULL + static_cast<uint64_t>(run_index_);
  gps_ = std::make_unique<GpsSensor>(sensor_config_.gps, plane_, run_seed);
  last_delivered_fix_ = GpsFix{};
  imu_ = std::make_unique<ImuSensor>(sensor_config_.imu, physics_options_.gravity_mps2, run_seed);
  imu_->Initialize(0.0, vehicle_->X_WV().linear());
  encoders_ = std::make_unique<WheelEncoderSensor>(sensor_config_.encoders, vehicle_config_.drive.wheel_radius_m);
  ir_ = std::make_unique<IrRangerSensor>(sensor_config_.ir, vehicle_config_.body, run_seed);
  bumper_ = std::make_unique<BumperSensor>(sensor_config_.bumper);
  motors_ = std::make_unique<MotorStateSensor>(sensor_config_.motors, run_seed);
  const double dt = physics_options_.step_s;
  gps_clock_.emplace(sensor_config_.gps.rate_hz, dt);
  imu_clock_.emplace(sensor_config_.imu.rate_hz, dt);
  encoder_clock_.emplace(sensor_config_.encoders.rate_hz, dt);
  ir_clock_.emplace(sensor_config_.ir.rate_hz, dt);
  bumper_clock_.emplace(sensor_config_.bumper.rate_hz, dt);
  motor_clock_.emplace(sensor_config_.motors.rate_hz, dt);
  imu_last_velocity_W_ = vehicle_->com_velocity_W();
  imu_last_t_s_ = 0.0;
}

RobotStepResult SimulatedRobot::Step(const WheelCommand& command) {
  const double dt = physics_options_.step_s;
  vehicle_->SetCommand(command);
  vehicle_->ApplyForces(dt);
  const sim::StepResult status = physics_->Step();
  RobotStepResult out;
  out.t_s = physics_->time_s();
  if (!status.ok) {
    out.ok = false;
    out.error = status.error;
    return out;
  }
  vehicle_->AfterStep(dt);
  const int64_t k = physics_->step_count();
  const double t = out.t_s;
  if (gps_clock_->Due(k)) {
    out.gps = gps_->Sample(t, vehicle_->X_WV().translation().head<2>());
    if (faults_) ApplyGpsFaults(*out.gps);
  }
  if (imu_clock_->Due(k)) {
    if (faults_) imu_->SetFaultGyroBias(faults_->GyroBias(t));
    const Eigen::Vector3d v = vehicle_->com_velocity_W();
    const Eigen::Vector3d a_W = (v - imu_last_velocity_W_) / (t - imu_last_t_s_);
    imu_last_velocity_W_ = v;
    imu_last_t_s_ = t;
    const Eigen::Matrix3d R_WV = vehicle_->X_WV().linear();
    out.imu = imu_->Sample(t, R_WV, R_WV.transpose() * vehicle_->angular_velocity_W(), a_W);
  }
  if (encoder_clock_->Due(k)) {
    out.encoders = encoders_->Sample(t, vehicle_->side(SkidSteerVehicle::kLeft).angle_rad,
                                     vehicle_->side(SkidSteerVehicle::kRight).angle_rad);
  }
  if (faults_ && out.encoders && faults_->EncodersOut(t)) out.encoders.reset();
  if (ir_clock_->Due(k)) out.ir = ir_->Sample(t, vehicle_->X_WV(), *physics_);
  bumper_->Observe(*vehicle_);
  if (bumper_clock_->Due(k)) {
    out.bumper = bumper_->Sample(t);
    if (faults_ && faults_->BumperStuck(t)) out.bumper->pressed = true;
  }
  if (motor_clock_->Due(k)) out.motors = motors_->Sample(t, *vehicle_);
  return out;
}

void SimulatedRobot::ApplyGpsFaults(GpsFix& fix) {
  const double t = fix.t_s;
  if (faults_->GpsOut(t)) {
    // As the receiver's own dropouts: the last fix it gave, marked invalid.
    GpsFix stale = last_delivered_fix_;
    stale.t_s = t;
    stale.valid = false;
    fix = stale;
    return;
  }
  if (fix.valid) {
    const Eigen::Vector2d offset = faults_->GpsOffset(t);
    if (!offset.isZero()) {
      fix.east_m += offset.x();
      fix.north_m += offset.y();
      fix.latitude_deg = plane_.LatitudeDeg(fix.north_m);
      fix.longitude_deg = plane_.LongitudeDeg(fix.east_m);
    }
    last_delivered_fix_ = fix;
  }
}

}  // namespace lagr::vehicle
