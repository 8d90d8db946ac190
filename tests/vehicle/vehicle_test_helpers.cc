#include "tests/vehicle/vehicle_test_helpers.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace lagr::vehicle::testing {
using perception::PoseFilterOptions;
using tools::WheelCommandScript;

sim::World FlatWorld(double half_extent_m) {
  sim::World w;
  w.name = "test_flat";
  sim::Material dirt;
  dirt.name = "dirt";
  dirt.texture = "dirt";
  dirt.friction = 0.8;
  dirt.rolling_resistance = 0.02;
  dirt.id = 0;
  w.materials.push_back(dirt);
  w.terrain.min_m = Eigen::Vector2d(-half_extent_m, -half_extent_m);
  w.terrain.max_m = Eigen::Vector2d(half_extent_m, half_extent_m);
  w.terrain.resolution_m = 0.25;
  w.terrain.base_material = "dirt";
  w.terrain.base_material_id = 0;
  return w;
}

sim::Polygon Rect(double x0, double y0, double x1, double y1) {
  sim::Polygon p;
  p.vertices_m = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  return p;
}

void AddBarrier(sim::World& world, double x_m) {
  sim::SolidObstacle s;
  s.name = "barrier";
  s.kind = sim::SolidKind::kFence;
  s.position_m = Eigen::Vector2d(x_m, 0.0);
  s.yaw_rad = 0.5 * std::numbers::pi;  // length along y, across the path
  s.size_m = Eigen::Vector3d(6.0, 0.05, 1.0);
  world.solids.push_back(s);
}

void AddVegetation(sim::World& world, double x0, double x1, bool passable, double density_per_m2) {
  sim::VegetationPatch v;
  v.name = passable ? "grass" : "brush";
  v.polygon = Rect(x0, -3.0, x1, 3.0);
  v.passable = passable;
  v.density_per_m2 = density_per_m2;
  v.blade_height_m = passable ? 0.6 : 1.0;
  world.vegetation.push_back(v);
}

void AddRamp(sim::World& world, double x0, double slope_deg) {
  sim::RampSpec r;
  r.start_m = Eigen::Vector2d(x0, 0.0);
  r.heading_rad = 0.0;
  r.length_m = 12.0;
  r.width_m = 6.0;
  r.slope_rad = slope_deg * std::numbers::pi / 180.0;
  r.plateau = true;
  world.terrain.ramps.push_back(r);
}

VehicleConfig DefaultVehicleConfig() { return VehicleConfig::LoadFile(LAGR_SOURCE_DIR "/vehicle/lagr.yaml"); }
SensorConfig DefaultSensorConfig() { return SensorConfig::LoadFile(LAGR_SOURCE_DIR "/vehicle/lagr.yaml"); }
PoseFilterOptions DefaultPoseFilterOptions() {
  return PoseFilterOptions::LoadFile(LAGR_SOURCE_DIR "/vehicle/lagr.yaml");
}

WheelCommandScript Script(const std::string& csv_rows) {
  return WheelCommandScript::Parse("t_s,left_mps,right_mps\n" + csv_rows, "test.csv");
}

VehicleRig::VehicleRig(sim::World world, const VehicleConfig& config, double start_x_m, double start_yaw_rad)
    : world_(std::move(world)), heightfield_(sim::Heightfield::Build(world_)) {
  physics_ = std::make_unique<sim::PhysicsWorld>(world_, heightfield_);
  Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();
  X_WV.linear() = Eigen::AngleAxisd(start_yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WV.translation() = Eigen::Vector3d(start_x_m, 0.0, 0.0);
  vehicle_ = std::make_unique<SkidSteerVehicle>(*physics_, config, X_WV);
}

VehicleRig::VehicleRig(sim::World world, const VehicleConfig& config, const Eigen::Isometry3d& X_WV)
    : world_(std::move(world)), heightfield_(sim::Heightfield::Build(world_)) {
  physics_ = std::make_unique<sim::PhysicsWorld>(world_, heightfield_);
  vehicle_ = std::make_unique<SkidSteerVehicle>(*physics_, config, X_WV, /*on_ground=*/false);
}

void VehicleRig::Drive(double left_mps, double right_mps, double seconds,
                       const std::function<void(const VehicleRig&)>& each_step) {
  vehicle_->SetCommand({time_s(), left_mps, right_mps});
  const double dt = physics_->options().step_s;
  const auto steps = static_cast<int64_t>(std::llround(seconds / dt));
  for (int64_t i = 0; i < steps; ++i) {
    vehicle_->ApplyForces(dt);
    const sim::StepResult r = physics_->Step();
    ASSERT_TRUE(r.ok) << r.error;
    vehicle_->AfterStep(dt);
    if (each_step) each_step(*this);
  }
}

}  // namespace lagr::vehicle::testing
