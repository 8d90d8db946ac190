// The skid-steer vehicle: chassis in Bullet plus our ray-cast wheel model; see
// skid_steer_vehicle.h for the model and why it is built this way.
#include "vehicle/model/skid_steer_vehicle.h"

#include <algorithm>
#include <cmath>

#include <btBulletDynamicsCommon.h>

namespace lagr::vehicle {
namespace {

btVector3 ToBt(const Eigen::Vector3d& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z()));
}
Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

Eigen::Isometry3d ToEigen(const btTransform& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  X.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  X.translation() = ToEigen(t.getOrigin());
  return X;
}

btTransform ToBt(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  btTransform t;
  t.setRotation(btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()),
                             static_cast<btScalar>(q.z()), static_cast<btScalar>(q.w())));
  t.setOrigin(ToBt(X.translation()));
  return t;
}

constexpr double kBumpStopFactor = 20.0;  // bump stop stiffness / suspension stiffness

}  // namespace

SkidSteerVehicle::SkidSteerVehicle(sim::PhysicsWorld& physics, const VehicleConfig& config,
                                   const Eigen::Isometry3d& X_WV_start, bool on_ground)
    : config_(config), physics_(physics) {
  config_.Validate();
  const BodyConfig& b = config_.body;
  const DriveConfig& d = config_.drive;

  // Chassis compound, in the body frame B: V translated up to the centre of mass.
  auto compound = std::make_unique<btCompoundShape>();
  const double main_length = b.length_m - b.bumper_depth_m;
  const double main_height = b.height_m - b.ground_clearance_m;
  auto main_box = std::make_unique<btBoxShape>(
      btVector3(static_cast<btScalar>(0.5 * main_length), static_cast<btScalar>(0.5 * b.width_m),
                static_cast<btScalar>(0.5 * main_height)));
  main_box->setMargin(0.01f);
  btTransform X_BM = btTransform::getIdentity();
  X_BM.setOrigin(btVector3(static_cast<btScalar>(-0.5 * b.bumper_depth_m), 0,
                           static_cast<btScalar>(b.ground_clearance_m + 0.5 * main_height - b.cg_height_m)));
  compound->addChildShape(X_BM, main_box.get());
  const double bumper_height = b.bumper_height_m - b.ground_clearance_m;
  auto bumper = std::make_unique<btBoxShape>(
      btVector3(static_cast<btScalar>(0.5 * b.bumper_depth_m), static_cast<btScalar>(0.5 * b.width_m),
                static_cast<btScalar>(0.5 * bumper_height)));
  bumper->setMargin(0.005f);
  btTransform X_BP = btTransform::getIdentity();
  X_BP.setOrigin(btVector3(static_cast<btScalar>(0.5 * b.length_m - 0.5 * b.bumper_depth_m), 0,
                           static_cast<btScalar>(b.ground_clearance_m + 0.5 * bumper_height - b.cg_height_m)));
  compound->addChildShape(X_BP, bumper.get());

  // Solid-box inertia of the whole body envelope (the wheels are inside it).
  const double m = b.mass_kg, L = b.length_m, W = b.width_m, H = b.height_m;
  const btVector3 inertia(static_cast<btScalar>(m * (W * W + H * H) / 12.0),
                          static_cast<btScalar>(m * (L * L + H * H) / 12.0),
                          static_cast<btScalar>(m * (L * L + W * W) / 12.0));
  Eigen::Isometry3d X_WV = X_WV_start;
  if (on_ground) {
    const Eigen::Vector3d p = X_WV.translation();
    X_WV.translation().z() = physics_.heightfield().HeightAt(p.x(), p.y());
  }
  Eigen::Isometry3d X_VB = Eigen::Isometry3d::Identity();
  X_VB.translation() = Eigen::Vector3d(0, 0, b.cg_height_m);
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(m), nullptr, compound.get(), inertia);
  info.m_startWorldTransform = ToBt(X_WV * X_VB);
  info.m_friction = 0.5f;
  info.m_linearDamping = 0.0f;
  info.m_angularDamping = 0.0f;
  chassis_ = std::make_unique<btRigidBody>(info);
  chassis_->setUserIndex(static_cast<int>(sim::BodyCategory::kVehicle));
  chassis_->setActivationState(DISABLE_DEACTIVATION);
  shapes_.push_back(std::move(main_box));
  shapes_.push_back(std::move(bumper));
  shapes_.push_back(std::move(compound));
  physics_.bullet_world().addRigidBody(chassis_.get(), sim::collision_group::kVehicle, -1);
  physics_.RegisterDragBody(chassis_.get());

  const int n = d.wheels_per_side;
  for (Side s : {kLeft, kRight}) {
    const double y = (s == kLeft ? 0.5 : -0.5) * d.track_width_m;
    for (int k = 0; k < n; ++k) {
      const double x = n == 1 ? 0.0 : -0.5 * d.wheelbase_m + d.wheelbase_m * k / (n - 1);
      wheels_.push_back({Eigen::Vector3d(x, y, d.wheel_radius_m + d.suspension_travel_m), s, -1.0});
    }
  }
  preload_n_ = m * physics_.options().gravity_mps2 / static_cast<double>(wheels_.size());
}

SkidSteerVehicle::~SkidSteerVehicle() {
  physics_.UnregisterDragBody(chassis_.get());
  physics_.bullet_world().removeRigidBody(chassis_.get());
  chassis_.reset();
  shapes_.clear();
}

void SkidSteerVehicle::SetCommand(const WheelCommand& command) {
  const double vmax = config_.drive.max_speed_mps;
  sides_[kLeft].command_mps = std::clamp(command.left_mps, -vmax, vmax);
  sides_[kRight].command_mps = std::clamp(command.right_mps, -vmax, vmax);
}

Eigen::Isometry3d SkidSteerVehicle::X_WV() const {
  Eigen::Isometry3d X_VB = Eigen::Isometry3d::Identity();
  X_VB.translation() = Eigen::Vector3d(0, 0, config_.body.cg_height_m);
  return ToEigen(chassis_->getWorldTransform()) * X_VB.inverse();
}

Eigen::Vector3d SkidSteerVehicle::com_velocity_W() const { return ToEigen(chassis_->getLinearVelocity()); }
Eigen::Vector3d SkidSteerVehicle::angular_velocity_W() const { return ToEigen(chassis_->getAngularVelocity()); }

Eigen::Vector3d SkidSteerVehicle::velocity_W() const {
  const Eigen::Vector3d r = X_WV().translation() - ToEigen(chassis_->getCenterOfMassPosition());
  return com_velocity_W() + angular_velocity_W().cross(r);
}

double SkidSteerVehicle::forward_speed_mps() const { return velocity_W().dot(X_WV().linear().col(0)); }

void SkidSteerVehicle::ApplyForces(double dt_s) {
  const DriveConfig& d = config_.drive;
  const sim::World& world = physics_.world();
  const sim::Heightfield& hf = physics_.heightfield();
  const Eigen::Isometry3d X_WV = this->X_WV();
  const Eigen::Matrix3d R_WV = X_WV.linear();
  const Eigen::Vector3d down_W = -R_WV.col(2);
  const Eigen::Vector3d p_com = ToEigen(chassis_->getCenterOfMassPosition());
  const Eigen::Vector3d v_com = com_velocity_W();
  const Eigen::Vector3d w_W = angular_velocity_W();
  const double rest_distance = d.wheel_radius_m + d.suspension_travel_m;
  const double max_distance = d.wheel_radius_m + 2.0 * d.suspension_travel_m;
  const double r = d.wheel_radius_m;

  struct Contact {
    bool touching = false;
    Eigen::Vector3d point_W, forward_W, lateral_W;
    double normal_force_n = 0, mu = 0, crr = 0, v_forward = 0, v_lateral = 0;
  };
  std::vector<Contact> contacts(wheels_.size());
  for (auto& s : sides_) {
    s.contacts = 0;
    s.ground_speed_mps = 0.0;
  }

  for (size_t i = 0; i < wheels_.size(); ++i) {
    Wheel& wheel = wheels_[i];
    const Eigen::Vector3d from = X_WV * wheel.hardpoint_V;
    const auto hit = physics_.CastRay(from, from + max_distance * down_W,
                                      sim::collision_group::kTerrain | sim::collision_group::kSolid);
    Contact& c = contacts[i];
    if (!hit) {
      wheel.last_distance_m = -1.0;
      continue;
    }
    const double dist = hit->distance_m;
    const double compression = rest_distance - dist;
    const double rate = wheel.last_distance_m < 0 ? 0.0 : (dist - wheel.last_distance_m) / dt_s;
    wheel.last_distance_m = dist;
    double n_force = preload_n_ + d.suspension_stiffness_npm * compression - d.suspension_damping_nspm * rate;
    if (compression > d.suspension_travel_m) {
      n_force += kBumpStopFactor * d.suspension_stiffness_npm * (compression - d.suspension_travel_m);
    }
    n_force = std::max(0.0, n_force);
    if (n_force <= 0.0) continue;
    c.touching = true;
    c.point_W = hit->point_W;
    c.normal_force_n = n_force;
    const Eigen::Vector3d normal = hit->normal_W.normalized();
    Eigen::Vector3d fwd = R_WV.col(0) - R_WV.col(0).dot(normal) * normal;
    fwd.normalize();
    c.forward_W = fwd;
    c.lateral_W = normal.cross(fwd);
    const Eigen::Vector3d v_point = v_com + w_W.cross(c.point_W - p_com);
    c.v_forward = v_point.dot(c.forward_W);
    c.v_lateral = v_point.dot(c.lateral_W);
    if (hit->category == sim::BodyCategory::kTerrain && !world.materials.empty()) {
      const uint16_t id = hf.MaterialAt(c.point_W.x(), c.point_W.y());
      const sim::Material& mat = world.materials[std::min<size_t>(id, world.materials.size() - 1)];
      c.mu = mat.friction;
      c.crr = mat.rolling_resistance;
    } else {
      c.mu = physics_.options().solid_friction;
      c.crr = 0.02;
    }
    DriveSideState& side = sides_[wheel.side];
    side.contacts += 1;
    side.ground_speed_mps += c.v_forward;
  }

  const double v0 = d.slip_velocity_mps;
  for (Side s : {kLeft, kRight}) {
    DriveSideState& side = sides_[s];
    if (side.contacts > 0) side.ground_speed_mps /= side.contacts;
    const double omega = side.omega_radps;
    // Tyre longitudinal force (on the chassis) and its stiffness d(sum F)/d(omega).
    double tyre_force = 0.0, tyre_stiffness = 0.0, rolling_torque = 0.0;
    for (size_t i = 0; i < wheels_.size(); ++i) {
      if (wheels_[i].side != s || !contacts[i].touching) continue;
      const Contact& c = contacts[i];
      const double sx = c.v_forward - omega * r;
      const double sy = c.v_lateral;
      const double smag = std::hypot(sx, sy);
      const double limit = c.mu * c.normal_force_n;
      tyre_force += -limit * sx / std::max(smag, v0);
      if (smag < v0) tyre_stiffness += limit * r / v0;
      rolling_torque += c.crr * c.normal_force_n * r * omega * r / std::max(std::abs(omega * r), v0);
    }
    // Motor: proportional speed controller behind a torque limit.
    const double raw_torque = d.motor_speed_gain * (side.command_mps - omega * r);
    const bool saturated = std::abs(raw_torque) >= d.max_torque_nm;
    const double motor_torque = std::clamp(raw_torque, -d.max_torque_nm, d.max_torque_nm);
    const double motor_stiffness = saturated ? 0.0 : d.motor_speed_gain * r;
    const double rolling_stiffness = rolling_torque != 0.0 && std::abs(omega * r) < v0
                                         ? rolling_torque / omega : 0.0;
    const double net = motor_torque - r * tyre_force - rolling_torque;
    const double denom = d.drivetrain_inertia_kgm2 + dt_s * (motor_stiffness + r * tyre_stiffness + rolling_stiffness);
    side.omega_radps = omega + dt_s * net / denom;
    const double new_raw = d.motor_speed_gain * (side.command_mps - side.omega_radps * r);
    side.torque_nm = std::clamp(new_raw, -d.max_torque_nm, d.max_torque_nm);
    const double no_load = std::abs(side.omega_radps) > 1e-3 ? (side.omega_radps > 0 ? 1.0 : -1.0) : 0.0;
    side.current_a = side.torque_nm / d.motor_torque_constant_nm_per_a + no_load * d.no_load_current_a;
  }

  // Apply suspension and tyre forces at the contact points, with the new wheel speeds.
  const double lateral_scale = d.lateral_friction_scale;
  for (size_t i = 0; i < wheels_.size(); ++i) {
    const Contact& c = contacts[i];
    if (!c.touching) continue;
    const double omega = sides_[wheels_[i].side].omega_radps;
    const double sx = c.v_forward - omega * r;
    const double sy = c.v_lateral;
    const double smag = std::hypot(sx, sy);
    const double limit = c.mu * c.normal_force_n;
    const double fx = -limit * sx / std::max(smag, v0);
    const double fy = -lateral_scale * limit * sy / std::max(smag, v0);
    const Eigen::Vector3d f = c.normal_force_n * R_WV.col(2) + fx * c.forward_W + fy * c.lateral_W;
    chassis_->applyForce(ToBt(f), ToBt(c.point_W - p_com));
  }
}

void SkidSteerVehicle::AfterStep(double dt_s) {
  for (auto& s : sides_) s.angle_rad += s.omega_radps * dt_s;
}

namespace {

// Visits the chassis's contact points with a category other than terrain,
// passing the point in the vehicle frame.
template <typename F>
bool AnyChassisContact(const btRigidBody& chassis, const btDiscreteDynamicsWorld& world, double cg_height_m, F&& pred) {
  const btDispatcher* dispatcher = world.getDispatcher();
  const int n = dispatcher->getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = const_cast<btDispatcher*>(dispatcher)->getManifoldByIndexInternal(i);
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    const bool chassis_is_a = a == &chassis;
    if (!chassis_is_a && b != &chassis) continue;
    const btCollisionObject* other = chassis_is_a ? b : a;
    const sim::BodyCategory cat = sim::PhysicsWorld::CategoryOf(*other);
    if (cat != sim::BodyCategory::kSolid && cat != sim::BodyCategory::kBrush) continue;
    for (int k = 0; k < m->getNumContacts(); ++k) {
      const btManifoldPoint& pt = m->getContactPoint(k);
      if (pt.getDistance() > 0.005f) continue;
      const btVector3& local = chassis_is_a ? pt.m_localPointA : pt.m_localPointB;
      if (pred(Eigen::Vector3d(local.x(), local.y(), local.z() + cg_height_m))) return true;
    }
  }
  return false;
}

}  // namespace

bool SkidSteerVehicle::ComputeBumperContact() const {
  const double front = 0.5 * config_.body.length_m - config_.body.bumper_depth_m - 0.002;
  return AnyChassisContact(*chassis_, physics_.bullet_world(), config_.body.cg_height_m,
                           [front](const Eigen::Vector3d& p_V) { return p_V.x() >= front; });
}

bool SkidSteerVehicle::ComputeObstacleContact() const {
  return AnyChassisContact(*chassis_, physics_.bullet_world(), config_.body.cg_height_m,
                           [](const Eigen::Vector3d&) { return true; });
}

}  // namespace lagr::vehicle
