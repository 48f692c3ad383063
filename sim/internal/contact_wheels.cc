#include <BulletCollision/NarrowPhaseCollision/btManifoldPoint.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "base/check.h"
#include "base/error.h"
#include "sim/internal/bullet_scene_impl.h"

// The wheels of WheelModel::kContacts (docs/performance.md, "Contact wheels"): parts of the
// chassis that spin, their floor contacts and motors solved by TyreSolver inside Bullet's
// solver, their treads met by Bullet's contacts elsewhere.

namespace faultbench::sim::internal {

// One wheel fixed to the chassis, turning about its axle: its tread (the same crowned cylinder
// as a wheel body's) meets the world through the solver's tyre contacts.
WheelTruth BulletScene::Impl::add_contact_wheel(const robots::RobotModel& model,
                                                const robots::DriveParams& drive,
                                                const std::string& joint_name, bool left,
                                                int side_wheel_count) {
  const robots::Joint& joint = wheel_joint(model, joint_name);
  const robots::Link& link = model.link(joint.child_link);
  const robots::PlacedGeometry* tread = nullptr;
  for (const robots::PlacedGeometry& c : link.collisions) {
    if (c.geometry.kind == robots::Geometry::Kind::kCylinder) {
      tread = &c;
      break;
    }
  }
  if (tread == nullptr) {
    throw base::InputError(model.source() + ": wheel link '" + joint.child_link +
                           "' needs a cylinder collision");
  }
  auto w = std::make_unique<Wheel>();
  const double half_width = tread->geometry.length / 2.0;
  auto cylinder = std::make_unique<btCylinderShapeZ>(
      btVector3(tread->geometry.radius, tread->geometry.radius, half_width));
  cylinder->setMargin(half_width);
  cylinder->setUserIndex(kTreadShape);
  w->cylinder = cylinder.get();
  w->urdf_radius = tread->geometry.radius;
  w->half_width = half_width;
  w->rolling_resistance = drive.rolling_resistance;
  w->side_wheel_count = side_wheel_count;
  w->stiffness = drive.tyre_stiffness;
  w->damping = drive.tyre_damping;
  w->slip_damping = drive.tyre_slip_damping;
  w->friction = drive.wheel_friction;
  const Eigen::Vector3d axis_base = joint.X_PJ.linear() * joint.axis;
  w->axis_C = X_LC.linear().transpose() * axis_base;
  w->hub_C = X_LC.inverse() * joint.X_PJ.translation();
  // Against anything but the floor the tread is a part of the chassis: Bullet's contacts with
  // walls and dropped objects hold it, its spin aside.
  auto* compound = static_cast<btCompoundShape*>(chassis->getCollisionShape());
  compound->addChildShape(to_bt(X_LC.inverse() * joint.X_PJ * tread->X_LS),
                          own(std::move(cylinder)));
  w->compound = compound;
  tread_wheel.resize(compound->getNumChildShapes(), -1);
  tread_wheel.back() = static_cast<int>(wheels.size());
  world.updateSingleAabb(chassis);
  const robots::Inertial& inertial = *link.inertial;
  const Eigen::Matrix3d R = joint.X_PJ.linear() * inertial.X_LI.linear();
  SolverWheel spin;
  spin.spin_inertia = axis_base.dot(R * inertial.inertia * R.transpose() * axis_base);
  if (!(spin.spin_inertia > 0.0)) {
    throw base::InputError("link '" + link.name + "': no inertia about its wheel axle");
  }
  tyre_spins.push_back(spin);
  return keep_wheel(std::move(w), joint_name, left);
}

namespace {

// Bullet's default for contact rows: the last step's impulses as a start.
constexpr double kWarmStartingFactor = 0.85;

Eigen::Matrix3d to_eigen(const btMatrix3x3& B) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) M(r, c) = B[r][c];
  }
  return M;
}

}  // namespace

// The floor, exactly: the tread is a disc (its radius less the half-width) swept by a sphere of
// the half-width, so its lowest point lies that far below the disc's lowest point.
void BulletScene::Impl::find_floor_contact(int i, const btTransform& T_WC,
                                           std::vector<SolverContact>& out) const {
  const Wheel& w = *wheels[i];
  const Eigen::Vector3d hub = to_eigen(T_WC * to_bt(w.hub_C));
  const Eigen::Vector3d axle = to_eigen(T_WC.getBasis() * to_bt(w.axis_C));
  const double disc_radius = w.cylinder->getHalfExtentsWithMargin().x() - w.half_width;
  Eigen::Vector3d down = -Eigen::Vector3d::UnitZ() + axle.z() * axle;
  down = down.squaredNorm() > 1e-12 ? down.normalized() : axle.unitOrthogonal();
  const Eigen::Vector3d lowest = hub + disc_radius * down;
  const double depth = w.half_width - lowest.z();
  if (depth <= 0.0) return;
  SolverContact c;
  c.wheel = i;
  c.point = Eigen::Vector3d(lowest.x(), lowest.y(), 0.0);
  c.normal = Eigen::Vector3d::UnitZ();
  c.depth = depth;
  c.friction = w.friction * floor_friction;
  c.stiffness = w.stiffness;
  c.damping = w.damping;
  c.slip_damping = w.slip_damping;
  out.push_back(c);
}

// Bullet meets a tread as a part of the chassis. Its contact points get the tread's surface
// velocity as their friction target (Bullet's "contact motion"), along the material's slip as
// Bullet would choose it, so a driven wheel pressed on a box rubs it as the spinning wheel does.
void BulletScene::Impl::drive_treads() {
  const btTransform& T_WC = chassis->getWorldTransform();
  const btVector3 w_chassis = chassis->getAngularVelocity();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const bool chassis_is_a = manifold->getBody0() == chassis;
    if (!chassis_is_a && manifold->getBody1() != chassis) continue;
    const btRigidBody* other =
        btRigidBody::upcast(chassis_is_a ? manifold->getBody1() : manifold->getBody0());
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      btManifoldPoint& cp = manifold->getContactPoint(p);
      const int i = tread_of(chassis_is_a ? cp.m_index0 : cp.m_index1);
      if (i < 0) continue;
      const Wheel* w = wheels[i].get();
      const btVector3 at = chassis_is_a ? cp.getPositionWorldOnA() : cp.getPositionWorldOnB();
      const btVector3 axle = T_WC.getBasis() * to_bt(w->axis_C);
      const btVector3 hub = T_WC * to_bt(w->hub_C);
      const double spin = tyre_spins[i].spin - axle.dot(w_chassis);
      const btVector3 surface = spin * axle.cross(at - hub);  // relative to the chassis
      btVector3 slip =
          chassis->getVelocityInLocalPoint(at - chassis->getCenterOfMassPosition()) + surface;
      if (other != nullptr) {
        slip -= other->getVelocityInLocalPoint(at - other->getCenterOfMassPosition());
      }
      const btVector3& n = cp.m_normalWorldOnB;
      btVector3 direction = slip - n * n.dot(slip);
      if (direction.length2() > 1e-20) {
        direction.normalize();
      } else {
        btVector3 unused;
        btPlaneSpace1(n, direction, unused);
      }
      cp.m_lateralFrictionDir1 = direction;
      cp.m_lateralFrictionDir2 = direction.cross(n).normalized();
      // Bullet drives (velocity of A - velocity of B) along the direction to the target.
      cp.m_contactMotion1 = (chassis_is_a ? -1.0 : 1.0) * surface.dot(direction);
      cp.m_contactMotion2 = 0.0;
      cp.m_contactPointFlags |= BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED;
    }
  }
}

void BulletScene::Impl::collect_tread_friction() {
  for (auto& w : wheels) w->tread_spin_impulse = 0.0;
  const btTransform& T_WC = chassis->getWorldTransform();
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const bool chassis_is_a = manifold->getBody0() == chassis;
    if (!chassis_is_a && manifold->getBody1() != chassis) continue;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& cp = manifold->getContactPoint(p);
      const int i = tread_of(chassis_is_a ? cp.m_index0 : cp.m_index1);
      if (i < 0 || !(cp.m_contactPointFlags & BT_CONTACT_FLAG_LATERAL_FRICTION_INITIALIZED)) {
        continue;
      }
      Wheel* w = wheels[i].get();
      const btVector3 at = chassis_is_a ? cp.getPositionWorldOnA() : cp.getPositionWorldOnB();
      const btVector3 on_tread =
          (chassis_is_a ? 1.0 : -1.0) * cp.m_appliedImpulseLateral1 * cp.m_lateralFrictionDir1;
      const btVector3 axle = T_WC.getBasis() * to_bt(w->axis_C);
      w->tread_spin_impulse += (at - T_WC * to_bt(w->hub_C)).cross(on_tread).dot(axle);
    }
  }
}

void BulletScene::Impl::prepare_tyres(double dt, const std::vector<WheelTruth>& truth) {
  const btTransform& T_WC = chassis->getWorldTransform();
  tyre_dt = dt;
  tyres_solved = false;
  tyre_chassis.inverse_mass = chassis->getInvMass();
  tyre_chassis.inverse_inertia = to_eigen(chassis->getInvInertiaTensorWorld());
  tyre_chassis.com = to_eigen(chassis->getCenterOfMassPosition());
  // The treads' friction from Bullet's last step turns the wheels, not the chassis.
  Eigen::Vector3d w_chassis = to_eigen(chassis->getAngularVelocity());
  for (const auto& w : wheels) {
    const Eigen::Vector3d axle = to_eigen(T_WC.getBasis() * to_bt(w->axis_C));
    w_chassis -= tyre_chassis.inverse_inertia * axle * w->tread_spin_impulse;
  }
  chassis->setAngularVelocity(to_bt(w_chassis));

  const std::vector<SolverContact> previous = std::move(contacts);
  contacts.clear();
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    const Wheel& w = *wheels[i];
    SolverWheel& sw = tyre_spins[i];
    sw.hub = to_eigen(T_WC * to_bt(w.hub_C));
    sw.axle = to_eigen(T_WC.getBasis() * to_bt(w.axis_C));
    // Rolling resistance: the ground's torque against the wheel's spin, proportional to load.
    const double tau = -w.rolling_resistance * truth[i].normal_force * truth[i].radius *
                       std::tanh(truth[i].angular_velocity / kRollingResistanceSpeedScale);
    sw.spin += (tau * dt + w.tread_spin_impulse) / sw.spin_inertia;
    sw.motor_impulse *= kWarmStartingFactor;
    find_floor_contact(static_cast<int>(i), T_WC, contacts);
  }
  for (SolverContact& c : contacts) {
    for (const SolverContact& p : previous) {
      if (p.wheel != c.wheel) continue;
      c.normal_impulse = kWarmStartingFactor * p.normal_impulse;
      c.friction_impulse = kWarmStartingFactor * p.friction_impulse;
    }
  }
}

double BulletScene::Impl::solve_tyres(int iteration) {
  btSolverBody* body = solver.working_body(chassis);
  if (body == nullptr) return 0.0;
  // The chassis' velocity as Bullet's iterations have it so far.
  const Eigen::Vector3d v =
      to_eigen(body->m_linearVelocity + body->m_externalForceImpulse + body->m_deltaLinearVelocity);
  const Eigen::Vector3d w = to_eigen(body->m_angularVelocity + body->m_externalTorqueImpulse +
                                     body->m_deltaAngularVelocity);
  tyre_chassis.v = v;
  tyre_chassis.w = w;
  if (iteration == 0) tyres.begin(tyre_dt, tyre_chassis, tyre_spins, contacts);
  const double residual = tyres.iterate();
  body->m_deltaLinearVelocity += to_bt(Eigen::Vector3d(tyre_chassis.v - v));
  body->m_deltaAngularVelocity += to_bt(Eigen::Vector3d(tyre_chassis.w - w));
  tyres_solved = true;
  return residual;
}

void BulletScene::Impl::finish_tyres() {
  FB_CHECK(tyres_solved);
  tyre_load.assign(wheels.size(), 0.0);
  for (const SolverContact& c : contacts) tyre_load[c.wheel] += c.normal_impulse / tyre_dt;
  collect_tread_friction();
}

}  // namespace faultbench::sim::internal
