// PhysicsWorld: the Bullet world of one course, built from a sim::World and its
// sim::Heightfield.
//
//  - terrain: one btHeightfieldTerrainShape over the Heightfield's float grid
//    (the typed `const float*` constructor: the `void*` one misreads floats in a
//    double build). Bullet centres the shape's bounding box on the body origin,
//    so the body sits at the grid centre and at the mid height.
//  - solids: static boxes (box, fence, wall, bale), upright cylinders (tree
//    trunks; canopies are above the vehicle and have no collision shape) and
//    ellipsoids (rocks), each standing with its base on the terrain height at
//    its centre.
//  - impassable brush: the patch polygon, ear-clipped into triangles, each
//    extruded to a convex prism of the blade height; one static compound body
//    with a stiff, damped (compliant) contact so the vehicle sinks a few
//    millimetres into it but cannot push through.
//  - passable grass: no rigid contact at all; a drag force on registered
//    bodies inside the patch, F = -k * drag_coefficient * (density / 200 per m^2)
//    * (blade height / 0.6 m) * (v + v|v| / 1 m/s), i.e. growing with density
//    and speed (viscous plus quadratic, as stems bend and break).
//  - a fixed step (default 1/240 s) on a simulation clock; after each step every
//    dynamic body is checked, and a NaN, a runaway speed or a body that left the
//    terrain ends the run with an error value (StepResult), never a hang.
//
// Bullet types appear here only as forward declarations: the vehicle layer adds
// its chassis through bullet_world(). One thread, fixed step, no wall clock:
// the same world gives bit-identical results.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/world/heightfield.h"
#include "sim/world/world.h"
#include "tools/common/settings.h"

class btDiscreteDynamicsWorld;
class btRigidBody;
class btCollisionObject;

namespace lagr::sim {

// What a collision object is, stored in its user index so that ray casts and
// contact sensors can tell terrain from obstacles.
enum class BodyCategory : int {
  kUnknown = 0,
  kTerrain = 1,
  kSolid = 2,
  kBrush = 3,
  kVehicle = 4,
};

// Bullet collision filter groups (bit masks) of our bodies.
namespace collision_group {
inline constexpr int kTerrain = 1 << 6;
inline constexpr int kSolid = 1 << 7;
inline constexpr int kBrush = 1 << 8;
inline constexpr int kVehicle = 1 << 9;
inline constexpr int kAll = kTerrain | kSolid | kBrush | kVehicle;
}  // namespace collision_group

struct PhysicsOptions {
  double step_s = 1.0 / 240.0;       // fixed physics step
  double gravity_mps2 = 9.81;
  int solver_iterations = 10;
  // Brush contact: stiffness [N/m] and damping [N s/m] of the compliant contact.
  double brush_stiffness_npm = 2.0e5;
  double brush_damping_nspm = 4.0e3;
  double brush_friction = 0.6;
  double solid_friction = 0.6;
  // Grass drag gain k [N per (m/s)] at the reference density and blade height.
  double grass_drag_npmps = 150.0;
  // Divergence guards: a body faster than this, or this far outside the terrain.
  double max_speed_mps = 50.0;
  double max_angular_speed_radps = 100.0;
  double max_outside_terrain_m = 5.0;

  void Validate() const;  // throws ConfigError naming the key and value
  static const Settings<PhysicsOptions>& Declaration();
};

// Result of one step. `ok` is false once the simulation diverged; `error` says how.
struct StepResult {
  bool ok = true;
  std::string error;
};

struct RayHit {
  double distance_m = 0.0;
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();
  BodyCategory category = BodyCategory::kUnknown;
  const btCollisionObject* object = nullptr;  // non-owning
};

class PhysicsWorld {
 public:
  // `world` and `heightfield` must outlive this object (the terrain shape reads
  // the heightfield's samples in place).
  PhysicsWorld(const World& world, const Heightfield& heightfield, PhysicsOptions options = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  const PhysicsOptions& options() const { return options_; }
  const World& world() const { return world_; }
  const Heightfield& heightfield() const { return heightfield_; }
  double time_s() const { return static_cast<double>(step_count_) * options_.step_s; }
  int64_t step_count() const { return step_count_; }

  // Applies grass drag to the registered bodies, advances one fixed step and
  // checks every dynamic body. Once a step failed, every later call fails too.
  StepResult Step();
  // Testing only: sets every dynamic body's linear velocity to NaN, as a
  // diverged solver leaves it, so that the next Step() reports the failure.
  // Lets a test provoke a physics failure in a real Bullet world on demand.
  void SetNanVelocityForTesting();

  // Bodies that feel grass drag (the vehicle chassis). Non-owning; the caller
  // unregisters before deleting the body.
  void RegisterDragBody(btRigidBody* body);
  void UnregisterDragBody(btRigidBody* body);

  // Grass drag force in W on a body at `position_W` moving at `velocity_W`;
  // zero outside passable patches. Only the horizontal velocity counts.
  Eigen::Vector3d GrassDragForce(const Eigen::Vector3d& position_W,
                                 const Eigen::Vector3d& velocity_W) const;
  // The passable vegetation patch at (x, y), if any (the densest one wins).
  const VegetationPatch* PassablePatchAt(const Eigen::Vector2d& p_W) const;

  // Closest hit along from->to among objects whose group is in `mask`
  // (collision_group bits); nullopt when nothing is hit.
  std::optional<RayHit> CastRay(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W,
                                int mask = collision_group::kAll) const;

  // Category of a collision object (from its user index).
  static BodyCategory CategoryOf(const btCollisionObject& object);

  // The Bullet world, for the vehicle layer to add its bodies (which it must
  // remove again before deleting them) and for contact queries.
  btDiscreteDynamicsWorld& bullet_world();
  const btDiscreteDynamicsWorld& bullet_world() const;

  int solid_body_count() const;
  int brush_body_count() const;

 private:
  struct Impl;
  const PhysicsOptions options_;
  const World& world_;
  const Heightfield& heightfield_;
  std::unique_ptr<Impl> impl_;
  int64_t step_count_ = 0;
  StepResult failed_;
};

}  // namespace lagr::sim
