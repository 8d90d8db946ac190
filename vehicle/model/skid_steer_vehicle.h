// SkidSteerVehicle: the LAGR-like vehicle in Bullet.
//
// One rigid chassis (a compound of the body box and a front bumper plate) and a
// ray-cast wheel model of our own instead of wheel bodies: it is fast (one ray
// per wheel per step), deterministic, and turns in place the way a skid-steer
// vehicle does, by scrubbing its tyres sideways.
//
// Per step, for each wheel contact point (wheels_per_side per side, spread over
// the wheelbase):
//  1. a ray down the chassis z axis finds the ground (terrain and solids; brush
//     and grass are not ground). The suspension is a spring-damper about the rest
//     length plus the static preload, with a stiff bump stop past its travel.
//  2. the contact's slip velocity in the ground plane is (v_forward - omega * r,
//     v_lateral). Tyre force = -mu N s / max(|s|, slip_velocity_mps): a
//     regularized Coulomb law, linear for small slip and saturating at mu N
//     (mu from the ground material). Lateral friction is scaled by
//     lateral_friction_scale.
// Per side, one motor drives both wheels (one shared omega, like a chain drive):
// torque = clamp(motor_speed_gain * (v_cmd - omega r), +-max_torque_nm), current
// = torque / k_t (+ no-load current), and the side's wheel speed is integrated
// semi-implicitly (the tyre and controller stiffness are in the denominator),
// which stays stable at 1/240 s with a light drivetrain. Rolling resistance is a
// torque on the wheels (crr N r). Brush and barriers stop the vehicle through
// rigid contact with the chassis and bumper; the motors then stall at their
// torque limit and the wheels slip.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/physics/physics_world.h"
#include "vehicle/interface/command_msgs.h"
#include "vehicle/model/vehicle_config.h"

class btRigidBody;
class btCollisionShape;

namespace lagr::vehicle {

// One side's drive train.
struct DriveSideState {
  double command_mps = 0.0;     // clamped set-point
  double omega_radps = 0.0;     // wheel angular speed
  double angle_rad = 0.0;       // integrated wheel angle (encoders read it)
  double torque_nm = 0.0;       // motor torque at the wheels
  double current_a = 0.0;       // signed motor current
  double ground_speed_mps = 0.0;  // mean forward speed of this side's contact points
  int contacts = 0;             // wheels touching ground
};

class SkidSteerVehicle {
 public:
  enum Side { kLeft = 0, kRight = 1 };

  // Adds the chassis to `physics` at X_WV_start (vehicle frame V on the ground
  // at the footprint centre; z is taken from the terrain when `on_ground`).
  SkidSteerVehicle(sim::PhysicsWorld& physics, const VehicleConfig& config, const Eigen::Isometry3d& X_WV_start,
                   bool on_ground = true);
  ~SkidSteerVehicle();  // removes the chassis from the world, then deletes it
  SkidSteerVehicle(const SkidSteerVehicle&) = delete;
  SkidSteerVehicle& operator=(const SkidSteerVehicle&) = delete;

  const VehicleConfig& config() const { return config_; }

  // Held until the next call; speeds are clamped to drive.max_speed_mps.
  void SetCommand(const WheelCommand& command);

  // Before each physics step: wheel rays, suspension, tyre forces, motors.
  void ApplyForces(double dt_s);
  // After each physics step: integrates the wheel angles.
  void AfterStep(double dt_s);

  Eigen::Isometry3d X_WV() const;
  Eigen::Vector3d velocity_W() const;          // of the V origin
  Eigen::Vector3d angular_velocity_W() const;
  Eigen::Vector3d com_velocity_W() const;
  // Forward speed (velocity along the vehicle's x axis).
  double forward_speed_mps() const;

  const DriveSideState& side(Side s) const { return sides_[s]; }
  // True if a solid or brush touches the front bumper plate now (from Bullet's
  // contact manifolds; terrain and passable grass never press it).
  bool ComputeBumperContact() const;
  // True if any non-terrain body touches the chassis now.
  bool ComputeObstacleContact() const;

  const btRigidBody& chassis() const { return *chassis_; }

 private:
  struct Wheel {
    Eigen::Vector3d hardpoint_V;  // top of the suspension in V
    Side side;
    double last_distance_m = -1.0;
  };

  const VehicleConfig config_;
  sim::PhysicsWorld& physics_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::unique_ptr<btRigidBody> chassis_;
  std::vector<Wheel> wheels_;
  std::array<DriveSideState, 2> sides_;
  double preload_n_ = 0.0;
};

}  // namespace lagr::vehicle
