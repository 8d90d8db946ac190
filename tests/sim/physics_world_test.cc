// The Bullet world of a course: terrain matches the heightfield, solids stand
// where the world says, brush is a collision body and grass is not, grass drag
// grows with density and speed, and a NaN ends the run with an error value.
#include "sim/physics/physics_world.h"

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include "sim/world/heightfield.h"
#include "sim/world/world.h"
#include "tools/common/config_error.h"

namespace lagr::sim {
namespace {

Polygon Rect(double x0, double y0, double x1, double y1) {
  Polygon p;
  p.vertices_m = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  return p;
}

// A 40 m square of dirt with a 20 deg ramp rising east from x = -15.
World TestWorld() {
  World w;
  w.name = "physics_test";
  Material dirt;
  dirt.name = "dirt";
  w.materials.push_back(dirt);
  w.terrain.min_m = Eigen::Vector2d(-20, -20);
  w.terrain.max_m = Eigen::Vector2d(20, 20);
  w.terrain.resolution_m = 0.5;
  w.terrain.base_material = "dirt";
  RampSpec ramp;
  ramp.start_m = Eigen::Vector2d(-15, -12);
  ramp.length_m = 4.0;
  ramp.width_m = 4.0;
  ramp.slope_rad = 20.0 * std::numbers::pi / 180.0;
  w.terrain.ramps.push_back(ramp);
  return w;
}

struct Fixture {
  explicit Fixture(World world) : w(std::move(world)), hf(Heightfield::Build(w)), physics(w, hf) {}
  World w;
  Heightfield hf;
  PhysicsWorld physics;
};

std::optional<RayHit> Down(const PhysicsWorld& p, double x, double y, int mask = collision_group::kAll) {
  return p.CastRay(Eigen::Vector3d(x, y, 10.0), Eigen::Vector3d(x, y, -10.0), mask);
}

TEST(PhysicsWorldTest, TerrainMatchesTheHeightfield) {
  Fixture f(TestWorld());
  for (double x : {-19.3, -14.0, -13.2, -12.1, 0.0, 7.7, 19.5}) {
    for (double y : {-12.5, -11.0, 3.3}) {
      const auto hit = Down(f.physics, x, y);
      ASSERT_TRUE(hit) << "no terrain under (" << x << ", " << y << ")";
      EXPECT_EQ(hit->category, BodyCategory::kTerrain);
      EXPECT_NEAR(hit->point_W.z(), f.hf.HeightAt(x, y), 0.01) << "at (" << x << ", " << y << ")";
    }
  }
  const auto on_ramp = Down(f.physics, -13.0, -12.0);
  ASSERT_TRUE(on_ramp);
  EXPECT_NEAR(std::acos(on_ramp->normal_W.normalized().z()) * 180.0 / std::numbers::pi, 20.0, 0.5);
}

TEST(PhysicsWorldTest, SolidsStandOnTheTerrainWithTheirSizes) {
  World w = TestWorld();
  SolidObstacle box;
  box.kind = SolidKind::kBox;
  box.position_m = Eigen::Vector2d(5, 0);
  box.size_m = Eigen::Vector3d(1.0, 2.0, 0.8);
  SolidObstacle tree;
  tree.kind = SolidKind::kTree;
  tree.position_m = Eigen::Vector2d(0, 5);
  tree.size_m = Eigen::Vector3d(0.4, 0.4, 3.0);
  tree.canopy_radius_m = 2.0;
  SolidObstacle rock;
  rock.kind = SolidKind::kRock;
  rock.position_m = Eigen::Vector2d(-5, 5);
  rock.size_m = Eigen::Vector3d(1.2, 0.9, 0.6);
  w.solids = {box, tree, rock};
  Fixture f(w);
  EXPECT_EQ(f.physics.solid_body_count(), 3);
  const auto side = f.physics.CastRay(Eigen::Vector3d(0, 0, 0.4), Eigen::Vector3d(10, 0, 0.4));
  ASSERT_TRUE(side);
  EXPECT_EQ(side->category, BodyCategory::kSolid);
  EXPECT_NEAR(side->point_W.x(), 4.5, 0.01);
  const auto box_top = Down(f.physics, 5.2, 0.7);
  ASSERT_TRUE(box_top);
  EXPECT_NEAR(box_top->point_W.z(), 0.8, 0.01);
  const auto trunk = f.physics.CastRay(Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d(0, 10, 1.0));
  ASSERT_TRUE(trunk);
  EXPECT_NEAR(trunk->point_W.y(), 4.8, 0.01);
  const auto above_trunk = f.physics.CastRay(Eigen::Vector3d(0, 0, 3.2), Eigen::Vector3d(0, 10, 3.2));
  EXPECT_FALSE(above_trunk) << "the canopy has no collision body";
  const auto rock_top = Down(f.physics, -5, 5);
  ASSERT_TRUE(rock_top);
  EXPECT_EQ(rock_top->category, BodyCategory::kSolid);
  EXPECT_NEAR(rock_top->point_W.z(), 0.6, 0.01);
}

TEST(PhysicsWorldTest, BrushIsACollisionBodyAndGrassIsNot) {
  World w = TestWorld();
  VegetationPatch brush;
  brush.passable = false;
  brush.blade_height_m = 1.0;
  // An L shape: the notch at x, y in (4, 6) is open.
  brush.polygon.vertices_m = {{2, 2}, {6, 2}, {6, 4}, {4, 4}, {4, 6}, {2, 6}};
  VegetationPatch grass;
  grass.passable = true;
  grass.polygon = Rect(-6, -6, -2, -2);
  w.vegetation = {brush, grass};
  Fixture f(w);
  EXPECT_EQ(f.physics.brush_body_count(), 1);
  const auto in_brush = Down(f.physics, 3, 5);
  ASSERT_TRUE(in_brush);
  EXPECT_EQ(in_brush->category, BodyCategory::kBrush);
  EXPECT_NEAR(in_brush->point_W.z(), 1.0, 0.01);
  const auto in_notch = Down(f.physics, 5, 5);
  ASSERT_TRUE(in_notch);
  EXPECT_EQ(in_notch->category, BodyCategory::kTerrain) << "the notch of the L must stay open";
  const auto in_grass = Down(f.physics, -4, -4);
  ASSERT_TRUE(in_grass);
  EXPECT_EQ(in_grass->category, BodyCategory::kTerrain) << "passable grass must not be a rigid body";
  const auto masked = Down(f.physics, 3, 5, collision_group::kTerrain);
  ASSERT_TRUE(masked);
  EXPECT_EQ(masked->category, BodyCategory::kTerrain) << "the mask should skip the brush";
}

TEST(PhysicsWorldTest, GrassDragGrowsWithDensityAndSpeed) {
  World w = TestWorld();
  VegetationPatch sparse;
  sparse.passable = true;
  sparse.density_per_m2 = 200;
  sparse.blade_height_m = 0.6;
  sparse.polygon = Rect(0, 0, 4, 4);
  VegetationPatch dense = sparse;
  dense.density_per_m2 = 400;
  dense.polygon = Rect(6, 0, 10, 4);
  w.vegetation = {sparse, dense};
  Fixture f(w);
  const Eigen::Vector3d v1(1.0, 0.0, 0.5);  // the vertical part must not count
  const Eigen::Vector3d f_out = f.physics.GrassDragForce(Eigen::Vector3d(-3, -3, 0), v1);
  const Eigen::Vector3d f1 = f.physics.GrassDragForce(Eigen::Vector3d(2, 2, 0.3), v1);
  const Eigen::Vector3d f2 = f.physics.GrassDragForce(Eigen::Vector3d(2, 2, 0.3), 2.0 * v1);
  const Eigen::Vector3d f_dense = f.physics.GrassDragForce(Eigen::Vector3d(8, 2, 0.3), v1);
  EXPECT_EQ(f_out.norm(), 0.0);
  EXPECT_NEAR(f1.x(), -2.0 * f.physics.options().grass_drag_npmps, 1e-9) << "k (1 + |v|) v at 1 m/s";
  EXPECT_EQ(f1.z(), 0.0);
  EXPECT_GT(f2.norm(), 2.0 * f1.norm()) << "grows faster than linearly with speed";
  EXPECT_NEAR(f_dense.norm(), 2.0 * f1.norm(), 1e-9) << "proportional to density";
}

TEST(PhysicsWorldTest, ANanStateEndsTheRunWithAnError) {
  Fixture f(TestWorld());
  btSphereShape shape(0.2f);
  btVector3 inertia;
  shape.calculateLocalInertia(1.0f, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(1.0f, nullptr, &shape, inertia);
  info.m_startWorldTransform.setOrigin(btVector3(0, 0, 1));
  btRigidBody ball(info);
  f.physics.bullet_world().addRigidBody(&ball);
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(f.physics.Step().ok);
  ball.setLinearVelocity(btVector3(std::numeric_limits<float>::quiet_NaN(), 0, 0));
  const StepResult r = f.physics.Step();
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("NaN"), std::string::npos) << r.error;
  EXPECT_FALSE(f.physics.Step().ok) << "stays failed";
  EXPECT_EQ(f.physics.step_count(), 11);
  f.physics.bullet_world().removeRigidBody(&ball);
}

TEST(PhysicsWorldTest, ABallFallsAndRestsOnTheTerrainDeterministically) {
  auto drop = []() {
    Fixture f(TestWorld());
    btSphereShape shape(0.2f);
    btVector3 inertia;
    shape.calculateLocalInertia(1.0f, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(1.0f, nullptr, &shape, inertia);
    info.m_startWorldTransform.setOrigin(btVector3(3.3f, 1.1f, 2.0f));
    btRigidBody ball(info);
    f.physics.bullet_world().addRigidBody(&ball);
    for (int i = 0; i < 480; ++i) EXPECT_TRUE(f.physics.Step().ok);
    const btVector3 p = ball.getCenterOfMassPosition();
    f.physics.bullet_world().removeRigidBody(&ball);
    EXPECT_NEAR(f.physics.time_s(), 2.0, 1e-12);
    return Eigen::Vector3d(p.x(), p.y(), p.z());
  };
  const Eigen::Vector3d a = drop();
  const Eigen::Vector3d b = drop();
  EXPECT_NEAR(a.z(), 0.2, 0.02) << "resting on flat ground at its radius";
  EXPECT_TRUE(a == b) << a.transpose() << " vs " << b.transpose();
}

TEST(PhysicsWorldTest, BadOptionsAreRejected) {
  World w = TestWorld();
  Heightfield hf = Heightfield::Build(w);
  PhysicsOptions o;
  o.step_s = 0.0;
  EXPECT_THROW(PhysicsWorld(w, hf, o), lagr::ConfigError);
}

}  // namespace
}  // namespace lagr::sim
