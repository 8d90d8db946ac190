// The Bullet world of a course; see physics_world.h for what is built and why.
#include "sim/physics/physics_world.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <fmt/format.h>

#include "tools/common/config_error.h"

namespace lagr::sim {
namespace {

constexpr double kReferenceDensityPerM2 = 200.0;
constexpr double kReferenceBladeHeightM = 0.6;

btVector3 ToBt(const Eigen::Vector3d& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z()));
}
Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

// Even-odd crossing test (the same rule as the world loader's).
bool InsidePolygon(const Polygon& polygon, const Eigen::Vector2d& p) {
  const auto& v = polygon.vertices_m;
  bool inside = false;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
        p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x()) {
      inside = !inside;
    }
  }
  return inside;
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// Ear clipping of a simple polygon into triangles (vertex index triples). O(n^3)
// worst case, fine for the few dozen vertices of a vegetation patch.
std::vector<std::array<int, 3>> Triangulate(const Polygon& polygon) {
  const auto& v = polygon.vertices_m;
  std::vector<int> idx(v.size());
  for (size_t i = 0; i < v.size(); ++i) idx[i] = static_cast<int>(i);
  double area = 0.0;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) area += v[j].x() * v[i].y() - v[i].x() * v[j].y();
  if (area < 0) std::reverse(idx.begin(), idx.end());  // make it counter-clockwise
  std::vector<std::array<int, 3>> tris;
  int guard = 0;
  while (idx.size() > 3 && guard++ < 10000) {
    bool clipped = false;
    const int n = static_cast<int>(idx.size());
    for (int k = 0; k < n; ++k) {
      const int a = idx[(k + n - 1) % n], b = idx[k], c = idx[(k + 1) % n];
      if (Cross(v[a], v[b], v[c]) <= 1e-12) continue;  // reflex or degenerate
      bool contains = false;
      for (int m : idx) {
        if (m == a || m == b || m == c) continue;
        if (Cross(v[a], v[b], v[m]) >= 0 && Cross(v[b], v[c], v[m]) >= 0 && Cross(v[c], v[a], v[m]) >= 0) {
          contains = true;
          break;
        }
      }
      if (contains) continue;
      tris.push_back({a, b, c});
      idx.erase(idx.begin() + k);
      clipped = true;
      break;
    }
    if (!clipped) break;  // numerically degenerate remainder: drop it
  }
  if (idx.size() == 3) tris.push_back({idx[0], idx[1], idx[2]});
  return tris;
}

}  // namespace

const Settings<PhysicsOptions>& PhysicsOptions::Declaration() {
  using O = PhysicsOptions;
  static const Settings<O> s = [] {
    const Range pos = Range::Positive(), nonneg = Range::NonNegative();
    Settings<O> s("physics", "the Bullet world (code defaults, not in any file)");
    s.Field("step_s", &O::step_s, Range::LeftOpen(0, 0.02), "s", "fixed physics step (1/240 s)");
    s.Field("gravity_mps2", &O::gravity_mps2, pos, "m/s²", "gravity");
    s.Field("solver_iterations", &O::solver_iterations, Range::Closed(1, 1e6), "",
            "Bullet sequential-impulse iterations");
    s.Field("brush_stiffness_npm", &O::brush_stiffness_npm, pos, "N/m", "compliant contact of impassable brush");
    s.Field("brush_damping_nspm", &O::brush_damping_nspm, pos, "N·s/m", "its damping");
    s.Field("brush_friction", &O::brush_friction, nonneg, "", "contact friction of brush");
    s.Field("solid_friction", &O::solid_friction, nonneg, "", "contact friction of solids");
    s.Field("grass_drag_npmps", &O::grass_drag_npmps, nonneg, "N/(m/s)",
            "grass drag gain k at 200 stems/m², 0.6 m blades");
    s.Field("max_speed_mps", &O::max_speed_mps, pos, "m/s",
            "a body faster than this has exploded: the run ends with an error");
    s.Field("max_angular_speed_radps", &O::max_angular_speed_radps, pos, "rad/s",
            "a body spinning faster than this has exploded");
    s.Field("max_outside_terrain_m", &O::max_outside_terrain_m, pos, "m",
            "a body this far outside (or below) the terrain ends the run");
    return s;
  }();
  return s;
}

void PhysicsOptions::Validate() const { Declaration().Validate(*this); }

struct PhysicsWorld::Impl {
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies;
  std::vector<btRigidBody*> drag_bodies;  // non-owning
  int solid_count = 0;
  int brush_count = 0;

  btRigidBody* AddStatic(btCollisionShape* shape, const btTransform& X_WB, BodyCategory category, int group,
                         double friction) {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
    info.m_startWorldTransform = X_WB;
    info.m_friction = static_cast<btScalar>(friction);
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(static_cast<int>(category));
    world->addRigidBody(body.get(), group, -1);
    static_bodies.push_back(std::move(body));
    return static_bodies.back().get();
  }

  template <typename Shape, typename... Args>
  Shape* MakeShape(Args&&... args) {
    auto s = std::make_unique<Shape>(std::forward<Args>(args)...);
    Shape* raw = s.get();
    shapes.push_back(std::move(s));
    return raw;
  }

  ~Impl() {
    // Bodies leave the world before they are deleted.
    if (world) {
      for (auto& b : static_bodies) world->removeRigidBody(b.get());
    }
    static_bodies.clear();
    world.reset();
    shapes.clear();
  }
};

PhysicsWorld::PhysicsWorld(const World& world, const Heightfield& heightfield, PhysicsOptions options)
    : options_(options), world_(world), heightfield_(heightfield), impl_(std::make_unique<Impl>()) {
  options_.Validate();
  if (heightfield_.nx() < 2 || heightfield_.ny() < 2) {
    throw std::invalid_argument("PhysicsWorld: the heightfield has fewer than 2 x 2 vertices");
  }
  Impl& im = *impl_;
  im.collision_config = std::make_unique<btDefaultCollisionConfiguration>();
  im.dispatcher = std::make_unique<btCollisionDispatcher>(im.collision_config.get());
  im.broadphase = std::make_unique<btDbvtBroadphase>();
  im.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  im.world = std::make_unique<btDiscreteDynamicsWorld>(im.dispatcher.get(), im.broadphase.get(), im.solver.get(),
                                                       im.collision_config.get());
  im.world->setGravity(btVector3(0, 0, static_cast<btScalar>(-options_.gravity_mps2)));
  im.world->getSolverInfo().m_numIterations = options_.solver_iterations;

  // Terrain. Bullet centres the shape's AABB on the body origin.
  const float min_h = heightfield_.min_height_m();
  const float max_h = std::max(heightfield_.max_height_m(), min_h + 1e-3f);
  auto* terrain = im.MakeShape<btHeightfieldTerrainShape>(heightfield_.nx(), heightfield_.ny(),
                                                          heightfield_.heights().data(), min_h, max_h, 2, false);
  const auto res = static_cast<btScalar>(heightfield_.resolution_m());
  terrain->setLocalScaling(btVector3(res, res, 1));
  const Eigen::Vector2d centre = 0.5 * (heightfield_.min_m() + heightfield_.max_m());
  btTransform X_WT = btTransform::getIdentity();
  X_WT.setOrigin(btVector3(static_cast<btScalar>(centre.x()), static_cast<btScalar>(centre.y()),
                           0.5f * (min_h + max_h)));
  im.AddStatic(terrain, X_WT, BodyCategory::kTerrain, collision_group::kTerrain, 0.6);

  // Solids stand with their base on the lowest terrain under their footprint.
  for (const SolidObstacle& s : world_.solids) {
    const double c = std::cos(s.yaw_rad), sn = std::sin(s.yaw_rad);
    double base = heightfield_.HeightAt(s.position_m.x(), s.position_m.y());
    for (int dx : {-1, 1}) {
      for (int dy : {-1, 1}) {
        const double lx = 0.5 * dx * s.size_m.x(), ly = 0.5 * dy * s.size_m.y();
        base = std::min(base, heightfield_.HeightAt(s.position_m.x() + c * lx - sn * ly,
                                                    s.position_m.y() + sn * lx + c * ly));
      }
    }
    btCollisionShape* shape = nullptr;
    const btVector3 half = ToBt(0.5 * s.size_m);
    switch (s.kind) {
      case SolidKind::kTree:
        shape = im.MakeShape<btCylinderShapeZ>(btVector3(half.x(), half.x(), half.z()));
        break;
      case SolidKind::kRock: {
        const btVector3 origin(0, 0, 0);
        const btScalar radius = 1;
        auto* ellipsoid = im.MakeShape<btMultiSphereShape>(&origin, &radius, 1);
        ellipsoid->setLocalScaling(half);
        shape = ellipsoid;
        break;
      }
      default:
        shape = im.MakeShape<btBoxShape>(half);
        break;
    }
    btTransform X_WS;
    X_WS.setIdentity();
    X_WS.setRotation(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(s.yaw_rad)));
    X_WS.setOrigin(btVector3(static_cast<btScalar>(s.position_m.x()), static_cast<btScalar>(s.position_m.y()),
                             static_cast<btScalar>(base + 0.5 * s.size_m.z())));
    im.AddStatic(shape, X_WS, BodyCategory::kSolid, collision_group::kSolid, options_.solid_friction);
    ++im.solid_count;
  }

  // Impassable brush: extruded ear-clipped prisms in one compound, compliant contact.
  for (const VegetationPatch& patch : world_.vegetation) {
    if (patch.passable || patch.polygon.vertices_m.size() < 3) continue;
    double low = 1e300, high = -1e300;
    for (const auto& p : patch.polygon.vertices_m) {
      const double h = heightfield_.HeightAt(p.x(), p.y());
      low = std::min(low, h);
      high = std::max(high, h);
    }
    low -= 0.3;  // reach below the terrain so nothing slips under the patch
    high += patch.blade_height_m;
    auto* compound = im.MakeShape<btCompoundShape>();
    for (const auto& tri : Triangulate(patch.polygon)) {
      auto* prism = im.MakeShape<btConvexHullShape>();
      for (int k : tri) {
        const auto& p = patch.polygon.vertices_m[static_cast<size_t>(k)];
        prism->addPoint(btVector3(static_cast<btScalar>(p.x()), static_cast<btScalar>(p.y()),
                                  static_cast<btScalar>(low)), false);
        prism->addPoint(btVector3(static_cast<btScalar>(p.x()), static_cast<btScalar>(p.y()),
                                  static_cast<btScalar>(high)), false);
      }
      prism->setMargin(0.005f);  // the default 4 cm would grow the patch outward
      prism->recalcLocalAabb();
      compound->addChildShape(btTransform::getIdentity(), prism);
    }
    btRigidBody* body = im.AddStatic(compound, btTransform::getIdentity(), BodyCategory::kBrush,
                                     collision_group::kBrush, options_.brush_friction);
    body->setContactStiffnessAndDamping(static_cast<btScalar>(options_.brush_stiffness_npm),
                                        static_cast<btScalar>(options_.brush_damping_nspm));
    ++im.brush_count;
  }
}

PhysicsWorld::~PhysicsWorld() = default;

btDiscreteDynamicsWorld& PhysicsWorld::bullet_world() { return *impl_->world; }
const btDiscreteDynamicsWorld& PhysicsWorld::bullet_world() const { return *impl_->world; }
int PhysicsWorld::solid_body_count() const { return impl_->solid_count; }
int PhysicsWorld::brush_body_count() const { return impl_->brush_count; }

void PhysicsWorld::RegisterDragBody(btRigidBody* body) { impl_->drag_bodies.push_back(body); }
void PhysicsWorld::UnregisterDragBody(btRigidBody* body) {
  auto& v = impl_->drag_bodies;
  v.erase(std::remove(v.begin(), v.end(), body), v.end());
}

const VegetationPatch* PhysicsWorld::PassablePatchAt(const Eigen::Vector2d& p_W) const {
  const VegetationPatch* best = nullptr;
  for (const VegetationPatch& patch : world_.vegetation) {
    if (!patch.passable || patch.polygon.vertices_m.size() < 3) continue;
    if (best && patch.density_per_m2 <= best->density_per_m2) continue;
    if (InsidePolygon(patch.polygon, p_W)) best = &patch;
  }
  return best;
}

Eigen::Vector3d PhysicsWorld::GrassDragForce(const Eigen::Vector3d& position_W,
                                             const Eigen::Vector3d& velocity_W) const {
  const VegetationPatch* patch = PassablePatchAt(position_W.head<2>());
  if (!patch) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d v(velocity_W.x(), velocity_W.y(), 0.0);
  const double speed = v.norm();
  const double gain = options_.grass_drag_npmps * patch->drag_coefficient *
                      (patch->density_per_m2 / kReferenceDensityPerM2) *
                      (patch->blade_height_m / kReferenceBladeHeightM);
  return -gain * (1.0 + speed) * v;
}

void PhysicsWorld::SetNanVelocityForTesting() {
  const auto& objects = impl_->world->getCollisionObjectArray();
  const btScalar nan = std::numeric_limits<btScalar>::quiet_NaN();
  for (int i = 0; i < objects.size(); ++i) {
    btRigidBody* body = btRigidBody::upcast(objects[i]);
    if (body && !body->isStaticOrKinematicObject()) body->setLinearVelocity(btVector3(nan, nan, nan));
  }
}

StepResult PhysicsWorld::Step() {
  if (!failed_.ok) return failed_;
  Impl& im = *impl_;
  for (btRigidBody* body : im.drag_bodies) {
    const Eigen::Vector3d f =
        GrassDragForce(ToEigen(body->getCenterOfMassPosition()), ToEigen(body->getLinearVelocity()));
    if (f.squaredNorm() > 0) {
      body->activate(true);
      body->applyCentralForce(ToBt(f));
    }
  }
  const auto dt = static_cast<btScalar>(options_.step_s);
  im.world->stepSimulation(dt, 0, dt);  // exactly one fixed step, no interpolation
  ++step_count_;

  const Eigen::Vector2d lo = heightfield_.min_m().array() - options_.max_outside_terrain_m;
  const Eigen::Vector2d hi = heightfield_.max_m().array() + options_.max_outside_terrain_m;
  const auto& objects = im.world->getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    const btRigidBody* body = btRigidBody::upcast(objects[i]);
    if (!body || body->isStaticOrKinematicObject()) continue;
    const Eigen::Vector3d p = ToEigen(body->getCenterOfMassPosition());
    const Eigen::Vector3d v = ToEigen(body->getLinearVelocity());
    const Eigen::Vector3d w = ToEigen(body->getAngularVelocity());
    std::string error;
    if (!p.allFinite() || !v.allFinite() || !w.allFinite()) {
      error = "a body's state became NaN or infinite";
    } else if (v.norm() > options_.max_speed_mps) {
      error = fmt::format("a body exploded: speed {:.1f} m/s exceeds {:.1f} m/s", v.norm(), options_.max_speed_mps);
    } else if (w.norm() > options_.max_angular_speed_radps) {
      error = fmt::format("a body exploded: angular speed {:.1f} rad/s exceeds {:.1f} rad/s", w.norm(),
                          options_.max_angular_speed_radps);
    } else if (p.x() < lo.x() || p.y() < lo.y() || p.x() > hi.x() || p.y() > hi.y() ||
               p.z() < heightfield_.min_height_m() - options_.max_outside_terrain_m) {
      error = fmt::format("a body left the terrain at ({:.2f}, {:.2f}, {:.2f}) m", p.x(), p.y(), p.z());
    }
    if (!error.empty()) {
      failed_ = {false, fmt::format("physics diverged at t = {:.4f} s: {}", time_s(), error)};
      return failed_;
    }
  }
  return {};
}

std::optional<RayHit> PhysicsWorld::CastRay(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W,
                                            int mask) const {
  const btVector3 from = ToBt(from_W), to = ToBt(to_W);
  btCollisionWorld::ClosestRayResultCallback cb(from, to);
  cb.m_collisionFilterGroup = -1;
  cb.m_collisionFilterMask = mask;
  impl_->world->rayTest(from, to, cb);
  if (!cb.hasHit()) return std::nullopt;
  RayHit hit;
  hit.point_W = ToEigen(cb.m_hitPointWorld);
  hit.normal_W = ToEigen(cb.m_hitNormalWorld);
  hit.distance_m = (hit.point_W - from_W).norm();
  hit.object = cb.m_collisionObject;
  hit.category = cb.m_collisionObject ? CategoryOf(*cb.m_collisionObject) : BodyCategory::kUnknown;
  return hit;
}

BodyCategory PhysicsWorld::CategoryOf(const btCollisionObject& object) {
  const int u = object.getUserIndex();
  if (u < 0 || u > static_cast<int>(BodyCategory::kVehicle)) return BodyCategory::kUnknown;
  return static_cast<BodyCategory>(u);
}

}  // namespace lagr::sim
