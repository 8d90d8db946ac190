// Shared fixtures of the vehicle tests: minimal worlds built in code (flat dirt,
// with a barrier, grass, brush or a ramp), and a rig that steps the vehicle.
#pragma once

#include <functional>
#include <memory>

#include "sim/world/heightfield.h"
#include "sim/physics/physics_world.h"
#include "sim/world/world.h"
#include "perception/pose/pose_filter.h"
#include "vehicle/model/sensor_config.h"
#include "vehicle/model/simulated_robot.h"
#include "vehicle/model/skid_steer_vehicle.h"
#include "vehicle/model/vehicle_config.h"
#include "tools/drive/wheel_command_script.h"

namespace lagr::vehicle::testing {

// A flat square of dirt, [-half, half]^2 metres, at 0.25 m resolution.
sim::World FlatWorld(double half_extent_m = 25.0);
// A closed rectangle polygon [x0, x1] x [y0, y1].
sim::Polygon Rect(double x0, double y0, double x1, double y1);
// Adds a fence panel across the x axis at x = x_m (1 m high, 6 m long).
void AddBarrier(sim::World& world, double x_m);
// Adds a vegetation patch covering x in [x0, x1], |y| < 3.
void AddVegetation(sim::World& world, double x0, double x1, bool passable, double density_per_m2 = 200.0);
// Adds a ramp rising along +x from x0, `slope_deg`, 12 m long, 6 m wide, with a plateau.
void AddRamp(sim::World& world, double x0, double slope_deg);

// The configs of vehicle/lagr.yaml.
VehicleConfig DefaultVehicleConfig();
SensorConfig DefaultSensorConfig();
perception::PoseFilterOptions DefaultPoseFilterOptions();

// A script from rows of (t_s, left, right) given in code.
tools::WheelCommandScript Script(const std::string& csv_rows);

// A world and its heightfield kept together for a SimulatedRobot.
struct RobotWorld {
  explicit RobotWorld(sim::World w) : world(std::move(w)), heightfield(sim::Heightfield::Build(world)) {}
  sim::World world;
  sim::Heightfield heightfield;
};

// Physics + vehicle over one world, stepped at the physics step.
class VehicleRig {
 public:
  explicit VehicleRig(sim::World world, const VehicleConfig& config = DefaultVehicleConfig(),
                      double start_x_m = 0.0, double start_yaw_rad = 0.0);
  // Starts at the full pose X_WV (e.g. tilted to lie on a slope), not dropped to the ground.
  VehicleRig(sim::World world, const VehicleConfig& config, const Eigen::Isometry3d& X_WV);
  // Steps for `seconds` with a constant command; `each_step` (optional) sees
  // the rig after every step. Fails the test if the physics diverged.
  void Drive(double left_mps, double right_mps, double seconds,
             const std::function<void(const VehicleRig&)>& each_step = {});
  double time_s() const { return physics_->time_s(); }
  const SkidSteerVehicle& vehicle() const { return *vehicle_; }
  const sim::PhysicsWorld& physics() const { return *physics_; }

 private:
  sim::World world_;
  sim::Heightfield heightfield_;
  std::unique_ptr<sim::PhysicsWorld> physics_;
  std::unique_ptr<SkidSteerVehicle> vehicle_;
};

}  // namespace lagr::vehicle::testing
