#include "sim/internal/bullet_scene.h"

#include <BulletCollision/CollisionDispatch/btCompoundCollisionAlgorithm.h>
#include <LinearMath/btAabbUtil2.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>

#include "base/check.h"
#include "base/error.h"
#include "sim/internal/bullet_scene_impl.h"

namespace faultbench::sim::internal {

namespace {

// A contact wheel's tread is a child of the chassis' compound; its floor contact is the tyre
// solver's, so Bullet skips that pair. Stateless, as Bullet's global callback must be.
bool collide_compound_child(const btCollisionShape* a, const btCollisionShape* b) {
  const int x = a->getUserIndex(), y = b->getUserIndex();
  return !((x == kTreadShape && y == kFloorShape) || (x == kFloorShape && y == kTreadShape));
}

// Thin collision margins keep contact geometry within a few mm of the URDF's shapes.
constexpr double kShapeMargin = 0.002;  // m

Eigen::Matrix3d box_inertia(double mass, const Eigen::Vector3d& size) {
  const Eigen::Vector3d s2 = size.cwiseProduct(size);
  return Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()).asDiagonal() *
         (mass / 12.0);
}

// Mass properties in the link frame, payloads merged by the parallel-axis theorem.
struct MassProperties {
  double mass = 0.0;
  Eigen::Vector3d com_L = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_L = Eigen::Matrix3d::Zero();  // about com_L, link axes
};

MassPart link_part(const robots::Inertial& inertial) {
  const Eigen::Matrix3d R = inertial.X_LI.linear();
  return {inertial.mass, inertial.X_LI.translation(), R * inertial.inertia * R.transpose()};
}

MassProperties merged_mass(const robots::Inertial& inertial, const std::vector<Payload>& payloads,
                           const std::vector<MassPart>& carried) {
  std::vector<MassPart> parts{link_part(inertial)};
  for (const Payload& p : payloads) {
    parts.push_back({p.mass, Eigen::Vector3d(p.x, p.y, p.z),
                     box_inertia(p.mass, Eigen::Vector3d(p.size_x, p.size_y, p.size_z))});
  }
  parts.insert(parts.end(), carried.begin(), carried.end());
  MassProperties out;
  for (const MassPart& p : parts) {
    out.mass += p.m;
    out.com_L += p.m * p.c;
  }
  out.com_L /= out.mass;
  for (const MassPart& p : parts) {
    const Eigen::Vector3d d = p.c - out.com_L;
    out.inertia_L +=
        p.I + p.m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return out;
}

}  // namespace

btRigidBody* BulletScene::Impl::add_body(double mass, const Eigen::Vector3d& inertia,
                                         btCollisionShape* shape, const Eigen::Isometry3d& X_W,
                                         double friction, int group, int mask) {
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, to_bt(inertia));
  info.m_friction = friction;
  info.m_startWorldTransform = to_bt(X_W);
  auto body = std::make_unique<btRigidBody>(info);
  if (mass > 0.0) body->setActivationState(DISABLE_DEACTIVATION);
  world.addRigidBody(body.get(), group, mask);
  bodies.push_back(std::move(body));
  return bodies.back().get();
}

btRigidBody* BulletScene::Impl::add_static_box(const Eigen::Isometry3d& X_W,
                                               const Eigen::Vector3d& size, double friction,
                                               int mask) {
  auto box = std::make_unique<btBoxShape>(to_bt(Eigen::Vector3d(size / 2.0)));
  box->setMargin(kShapeMargin);
  return add_body(0.0, Eigen::Vector3d::Zero(), own(std::move(box)), X_W, friction,
                  kGroupEnvironment, mask);
}

btRigidBody* BulletScene::Impl::add_link(const robots::Link& link, const Eigen::Isometry3d& X_WL,
                                         const std::vector<Payload>& payloads,
                                         const std::vector<MassPart>& carried, double friction,
                                         Eigen::Isometry3d* X_LB_out,
                                         btCylinderShape** first_cylinder) {
  if (!link.inertial) throw base::InputError("link '" + link.name + "' has no <inertial>");
  if (link.collisions.empty()) {
    throw base::InputError("link '" + link.name + "' has no <collision> to touch the world");
  }
  const MassProperties mp = merged_mass(*link.inertial, payloads, carried);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d principal = mp.inertia_L.diagonal();
  const Eigen::Matrix3d off = mp.inertia_L - Eigen::Matrix3d(mp.inertia_L.diagonal().asDiagonal());
  if (off.cwiseAbs().maxCoeff() > 1e-12 * mp.inertia_L.trace()) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(mp.inertia_L);
    R = eig.eigenvectors();
    if (R.determinant() < 0.0) R.col(2) = -R.col(2);
    principal = eig.eigenvalues();
  }
  Eigen::Isometry3d X_LB = Eigen::Isometry3d::Identity();
  X_LB.linear() = R;
  X_LB.translation() = mp.com_L;

  auto compound = std::make_unique<btCompoundShape>();
  for (const robots::PlacedGeometry& c : link.collisions) {
    std::unique_ptr<btCollisionShape> shape;
    switch (c.geometry.kind) {
      case robots::Geometry::Kind::kBox:
        shape = std::make_unique<btBoxShape>(to_bt(Eigen::Vector3d(c.geometry.box_size / 2.0)));
        break;
      case robots::Geometry::Kind::kCylinder: {
        auto cyl = std::make_unique<btCylinderShapeZ>(
            btVector3(c.geometry.radius, c.geometry.radius, c.geometry.length / 2.0));
        if (first_cylinder != nullptr && *first_cylinder == nullptr) *first_cylinder = cyl.get();
        shape = std::move(cyl);
        break;
      }
      case robots::Geometry::Kind::kSphere:
        shape = std::make_unique<btSphereShape>(c.geometry.radius);
        break;
      case robots::Geometry::Kind::kMesh:
        throw base::InputError("link '" + link.name +
                               "': mesh collision geometry is not supported; use primitives");
    }
    shape->setMargin(kShapeMargin);
    compound->addChildShape(to_bt(X_LB.inverse() * c.X_LS), own(std::move(shape)));
  }
  btCollisionShape* shape = own(std::move(compound));
  *X_LB_out = X_LB;
  // The robot's links never touch one another (hinges hold the wheels clear of the chassis
  // and of each other), so the broadphase pairs them with everything but the robot.
  return add_body(mp.mass, principal, shape, X_WL * X_LB, friction, kGroupRobot, ~kGroupRobot);
}

namespace {

// A pose in the world at (x, y, z), turned by yaw about z.
Eigen::Isometry3d at(double x, double y, double z, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(x, y, z);
  X.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X;
}

}  // namespace

// Arena: the floor's top at z = 0, walls with inner faces at +-size/2, known obstacles. The
// floor is there twice, as one surface. The robot alone rolls on a plane, which Bullet collides
// with a convex shape by one support point (a wheel's cylinder on a box costs a GJK query per
// step, over a third of the step's time). Everything else, rays and dropped boxes, meets a box,
// whose box-box manifolds hold a box resting on the floor as they always have.
void BulletScene::Impl::add_arena(const ArenaSpec& a) {
  const double outer_x = a.size_x + 2 * a.wall_thickness, outer_y = a.size_y + 2 * a.wall_thickness;
  if (!contact_wheels) {
    add_body(0.0, Eigen::Vector3d::Zero(),
             own(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0)),
             Eigen::Isometry3d::Identity(), a.floor_friction, kGroupFloorPlane, kGroupRobot);
  }
  // With contact wheels the floor meets the chassis (should it tip over) but never a tread.
  btRigidBody* floor =
      add_static_box(at(0, 0, -0.05, 0), Eigen::Vector3d(outer_x + 1.0, outer_y + 1.0, 0.1),
                     a.floor_friction, contact_wheels ? kMaskAll : ~kGroupRobot);
  floor->getCollisionShape()->setUserIndex(kFloorShape);
  floor_friction = a.floor_friction;
  const double hz = a.wall_height / 2, t = a.wall_thickness;
  add_static_box(at(0, (a.size_y + t) / 2, hz, 0), Eigen::Vector3d(outer_x, t, a.wall_height), 0.5);
  add_static_box(at(0, -(a.size_y + t) / 2, hz, 0), Eigen::Vector3d(outer_x, t, a.wall_height),
                 0.5);
  add_static_box(at((a.size_x + t) / 2, 0, hz, 0), Eigen::Vector3d(t, a.size_y, a.wall_height),
                 0.5);
  add_static_box(at(-(a.size_x + t) / 2, 0, hz, 0), Eigen::Vector3d(t, a.size_y, a.wall_height),
                 0.5);
  for (const ArenaBox& b : a.obstacles) {
    add_static_box(at(b.x, b.y, b.size_z / 2, b.yaw), Eigen::Vector3d(b.size_x, b.size_y, b.size_z),
                   0.5);
  }
}

// The chassis: the root link, with the payloads it carries (no other link may carry one).
void BulletScene::Impl::add_chassis(const WorldSpec& spec, const Eigen::Isometry3d& X_WBase) {
  const robots::RobotModel& model = spec.robot;
  std::vector<Payload> chassis_payloads;
  for (const Payload& p : spec.payloads) {
    if (p.link != model.root_link()) {
      throw base::InputError("payload '" + p.name + "': only the root link '" + model.root_link() +
                             "' can carry a payload");
    }
    chassis_payloads.push_back(p);
  }
  // Wheels fixed to the chassis but for their spin: their masses ride with it, and all their
  // inertia but the spin's, which the solver gives the wheel alone.
  std::vector<MassPart> wheel_parts;
  if (contact_wheels) {
    const robots::DriveParams& drive = spec.params.drive;
    for (const auto* joints : {&drive.left_joints, &drive.right_joints}) {
      for (const std::string& name : *joints) {
        const robots::Joint& joint = model.joint(name);
        const robots::Link& link = model.link(joint.child_link);
        if (!link.inertial) throw base::InputError("link '" + link.name + "' has no <inertial>");
        MassPart part = link_part(*link.inertial);
        const Eigen::Matrix3d R = joint.X_PJ.linear();
        const Eigen::Vector3d axle = R * joint.axis;
        part.c = joint.X_PJ * part.c;
        part.I = R * part.I * R.transpose();
        part.I -= axle.dot(part.I * axle) * axle * axle.transpose();
        wheel_parts.push_back(part);
      }
    }
  }
  chassis = add_link(model.link(model.root_link()), X_WBase, chassis_payloads, wheel_parts, 0.5,
                     &X_LC, nullptr);
}

const robots::Joint& wheel_joint(const robots::RobotModel& model, const std::string& joint_name) {
  const robots::Joint& joint = model.joint(joint_name);
  if (joint.parent_link != model.root_link()) {
    throw base::InputError(model.source() + ": wheel joint '" + joint_name +
                           "' must hang from the root link");
  }
  if (joint.type != robots::Joint::Type::kContinuous &&
      joint.type != robots::Joint::Type::kRevolute) {
    throw base::InputError(model.source() + ": wheel joint '" + joint_name +
                           "' must be continuous");
  }
  return joint;
}

// One wheel: its body on a hinge to the chassis, about its joint's axis.
WheelTruth BulletScene::Impl::add_wheel(const robots::RobotModel& model,
                                        const robots::DriveParams& drive,
                                        const std::string& joint_name, bool left,
                                        int side_wheel_count, const Eigen::Isometry3d& X_WBase) {
  const robots::Joint& joint = wheel_joint(model, joint_name);
  auto w = std::make_unique<Wheel>();
  Eigen::Isometry3d X_LB;
  w->body = add_link(model.link(joint.child_link), X_WBase * joint.X_PJ, {}, {},
                     drive.wheel_friction, &X_LB, &w->cylinder);
  if (w->cylinder == nullptr) {
    throw base::InputError(model.source() + ": wheel link '" + joint.child_link +
                           "' needs a cylinder collision");
  }
  w->compound = static_cast<btCompoundShape*>(w->body->getCollisionShape());
  // A crowned tread: the URDF's cylinder as a disc swept by a sphere of the tyre's half-width
  // (Bullet's margin), the same outer radius and width. On a flat cylinder the point nearest
  // the floor jumps from one face to the other whenever the chassis rolls through level, and
  // a chassis on four such wheels rocks at tens of hertz without end (0.42 m/s^2 of vertical
  // acceleration, 14x the IMU's noise); on the crown it moves across the tread with the roll.
  w->cylinder->setMargin(w->cylinder->getHalfExtentsWithMargin().z());
  w->compound->recalculateLocalAabb();
  // A pneumatic tyre is compliant: without it a rigid four-wheeled chassis stands on two
  // diagonal wheels as soon as one radius changes.
  w->body->setContactStiffnessAndDamping(drive.tyre_stiffness, drive.tyre_damping);
  w->urdf_radius = w->cylinder->getHalfExtentsWithMargin().x();
  w->rolling_resistance = drive.rolling_resistance;
  w->side_wheel_count = side_wheel_count;
  const Eigen::Vector3d axis_base = joint.X_PJ.linear() * joint.axis;
  w->axis_C = X_LC.linear().transpose() * axis_base;
  const Eigen::Vector3d pivot_C = X_LC.inverse() * joint.X_PJ.translation();
  const Eigen::Vector3d pivot_in_wheel = X_LB.inverse().translation();
  const Eigen::Vector3d axis_in_wheel = X_LB.linear().transpose() * joint.axis;
  auto hinge =
      std::make_unique<btHingeConstraint>(*chassis, *w->body, to_bt(pivot_C), to_bt(pivot_in_wheel),
                                          to_bt(w->axis_C), to_bt(axis_in_wheel), false);
  hinge->setJointFeedback(&w->feedback);
  hinge->enableFeedback(true);
  w->hinge = hinge.get();
  world.addConstraint(hinge.get(), true);
  constraints.push_back(std::move(hinge));
  w->body->setUserIndex(static_cast<int>(wheels.size()));
  return keep_wheel(std::move(w), joint_name, left);
}

BulletScene::BulletScene(const WorldSpec& spec) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  dt_ = 1.0 / spec.physics.rate;
  s.world.setGravity(btVector3(0, 0, -spec.physics.gravity));
  s.world.getSolverInfo().m_numIterations = spec.physics.solver_iterations;
  s.world.getDispatchInfo().m_deterministicOverlappingPairs = true;
  // Static objects never move: only active bodies need their AABBs recomputed each step.
  s.world.setForceUpdateAllAabbs(false);
  s.contact_wheels = spec.physics.wheels == WheelModel::kContacts;
  static std::once_flag filter_installed;
  std::call_once(filter_installed,
                 [] { gCompoundChildShapePairCallback = &collide_compound_child; });
  if (s.contact_wheels) {
    s.world.getSolverInfo().m_solverMode |= SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;
    s.world.before_solve = [&s] { s.drive_treads(); };
    s.solver.after_iteration = [&s](int iteration) { return s.solve_tyres(iteration); };
  }
  s.add_arena(spec.arena);
  // The robot: the chassis and one body per wheel joint, left side first; fixed links carry
  // no body.
  const Eigen::Isometry3d X_WBase =
      at(spec.start.x, spec.start.y, spec.params.base_height + 0.001, spec.start.yaw);
  s.add_chassis(spec, X_WBase);
  if (s.contact_wheels) {
    auto anchor = std::make_unique<TyreAnchor>(*s.chassis);
    s.world.addConstraint(anchor.get());
    s.constraints.push_back(std::move(anchor));
  }
  const robots::DriveParams& drive = spec.params.drive;
  for (const auto& [joints, left] :
       {std::pair{&drive.left_joints, true}, std::pair{&drive.right_joints, false}}) {
    for (const std::string& joint : *joints) {
      const int count = static_cast<int>(joints->size());
      wheels_.push_back(s.contact_wheels
                            ? s.add_contact_wheel(spec.robot, drive, joint, left, count)
                            : s.add_wheel(spec.robot, drive, joint, left, count, X_WBase));
    }
  }
  read_state();
}

BulletScene::~BulletScene() = default;

void BulletScene::set_drive(double left, double right, double max_torque_per_side) {
  for (std::size_t i = 0; i < impl_->wheels.size(); ++i) {
    Impl::Wheel& w = *impl_->wheels[i];
    const double target = wheels_[i].left ? left : right;
    if (impl_->contact_wheels) {
      SolverWheel& spin = impl_->tyre_spins[i];
      spin.motor_target = target;
      spin.max_motor_impulse = max_torque_per_side / w.side_wheel_count * dt_;
      continue;
    }
    // btHingeConstraint's motor drives body A relative to body B; the wheel is body B.
    w.hinge->enableAngularMotor(true, -target, max_torque_per_side / w.side_wheel_count * dt_);
  }
}

void BulletScene::set_wheel_radius_scale(std::size_t i, double scale) {
  Impl::Wheel& w = *impl_->wheels.at(i);
  // Called every step by a deflation fault: rebuild the shape's bounds only when it changes.
  if (w.cylinder->getLocalScaling().x() == scale) return;
  w.cylinder->setLocalScaling(btVector3(scale, scale, 1.0));
  w.compound->recalculateLocalAabb();
  impl_->world.updateSingleAabb(w.body != nullptr ? w.body : impl_->chassis);
  wheels_[i].radius = w.urdf_radius * scale;
}

void BulletScene::set_rolling_resistance(std::size_t i, double coefficient) {
  impl_->wheels.at(i)->rolling_resistance = coefficient;
}

void BulletScene::drop_box(const DroppedBox& box) {
  auto shape = std::make_unique<btBoxShape>(to_bt(Eigen::Vector3d(box.size / 2.0)));
  shape->setMargin(kShapeMargin);
  const Eigen::Matrix3d I = box_inertia(box.mass, box.size);
  btRigidBody* body = impl_->add_body(box.mass, I.diagonal(), impl_->own(std::move(shape)),
                                      box.X_WO, box.friction, kGroupEnvironment);
  impl_->dropped.push_back(body);
  dropped_touching_.push_back(false);
}

std::size_t BulletScene::dropped_box_count() const { return impl_->dropped.size(); }

bool BulletScene::dropped_box_touches_robot(std::size_t i) const { return dropped_touching_.at(i); }

Eigen::Isometry3d BulletScene::dropped_box_pose(std::size_t i) const {
  return to_eigen(impl_->dropped.at(i)->getWorldTransform());
}

void BulletScene::step() {
  Impl& s = *impl_;
  if (s.contact_wheels) {
    s.prepare_tyres(dt_, wheels_);
    s.world.stepSimulation(dt_, 0);
    s.finish_tyres();
    read_state();
    return;
  }
  const btMatrix3x3& R_WC = s.chassis->getWorldTransform().getBasis();
  for (std::size_t i = 0; i < s.wheels.size(); ++i) {
    Impl::Wheel& w = *s.wheels[i];
    // Rolling resistance: the ground's torque against the wheel's spin, proportional to load.
    const double tau = -w.rolling_resistance * wheels_[i].normal_force * wheels_[i].radius *
                       std::tanh(wheels_[i].angular_velocity / kRollingResistanceSpeedScale);
    w.body->applyTorque(R_WC * to_bt(w.axis_C) * tau);
  }
  s.world.stepSimulation(dt_, 0);
  read_state();
}

void BulletScene::read_state() {
  Impl& s = *impl_;
  const btTransform& T_WC = s.chassis->getWorldTransform();
  const Eigen::Isometry3d X_WC = to_eigen(T_WC);
  base_.X_WB = X_WC * s.X_LC.inverse();
  const Eigen::Vector3d w = to_eigen(s.chassis->getAngularVelocity());
  base_.w_WB = w;
  base_.v_WB = to_eigen(s.chassis->getLinearVelocity()) +
               w.cross(base_.X_WB.translation() - X_WC.translation());

  for (auto& state : wheels_) state.normal_force = 0.0;
  std::fill(dropped_touching_.begin(), dropped_touching_.end(), false);
  auto is_robot = [&s](const btCollisionObject* o) {
    return o == s.chassis || std::any_of(s.wheels.begin(), s.wheels.end(),
                                         [o](const auto& w) { return o == w->body; });
  };
  // A dropped box touches the robot when a contact between them carried an impulse.
  auto mark_dropped_contact = [&](const btPersistentManifold& manifold) {
    const btCollisionObject* a = manifold.getBody0();
    const btCollisionObject* b = manifold.getBody1();
    for (std::size_t i = 0; i < s.dropped.size(); ++i) {
      const btCollisionObject* box = s.dropped[i];
      if ((a == box && is_robot(b)) || (b == box && is_robot(a))) dropped_touching_[i] = true;
    }
  };
  const int manifolds = s.dispatcher.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = s.dispatcher.getManifoldByIndexInternal(m);
    double impulse = 0.0;
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      impulse += manifold->getContactPoint(p).getAppliedImpulse();
    }
    for (const btCollisionObject* o : {manifold->getBody0(), manifold->getBody1()}) {
      const int i = o->getUserIndex();
      if (i >= 0 && i < static_cast<int>(wheels_.size()) && o == s.wheels[i]->body) {
        wheels_[i].normal_force += impulse / dt_;
      }
    }
    if (impulse > 0.0 && !s.dropped.empty()) mark_dropped_contact(*manifold);
  }

  for (std::size_t i = 0; i < s.wheels.size(); ++i) {
    const Impl::Wheel& wheel = *s.wheels[i];
    const btVector3 axis = T_WC.getBasis() * to_bt(wheel.axis_C);
    WheelTruth& state = wheels_[i];
    if (s.contact_wheels) {
      const SolverWheel& spin = s.tyre_spins[i];
      state.angular_velocity = spin.spin - axis.dot(s.chassis->getAngularVelocity());
      state.travel += state.angular_velocity * dt_;
      state.motor_torque = spin.motor_impulse / dt_;
      state.normal_force = i < s.tyre_load.size() ? s.tyre_load[i] : 0.0;
      continue;
    }
    state.angular_velocity =
        (wheel.body->getAngularVelocity() - s.chassis->getAngularVelocity()).dot(axis);
    state.travel += state.angular_velocity * dt_;
    state.motor_torque = wheel.feedback.m_appliedTorqueBodyB.dot(axis);
  }
}

double BulletScene::cast_ray(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  std::vector<double> distance;
  cast_rays(from, {to}, distance);
  return distance[0];
}

void BulletScene::cast_rays(const Eigen::Vector3d& from, const std::vector<Eigen::Vector3d>& to,
                            std::vector<double>& distances) const {
  // The scene holds a handful of objects, nearly all boxes: testing each one is cheaper than
  // the broadphase's ray walk, and a box's slab test in its own frame is exact where Bullet's
  // iterative convex cast (btSubsimplexConvexCast) is not. The origin's per-object work is done
  // once for all the rays.
  struct Target {
    const btCollisionObject* object;
    btVector3 bounds_W[2];  // AABB (min, max) of the shape with its margin, padded
    bool box;
    btVector3 half_extents;  // box only
    btVector3 from_O;        // box only: the rays' origin in the box's frame
  };
  std::vector<Target> targets;
  const btVector3 a = to_bt(from);
  const btCollisionObjectArray& objects = impl_->world.getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    const btCollisionObject* object = objects[i];
    const btBroadphaseProxy* proxy = object->getBroadphaseHandle();
    // The filter a ray test applies: rays (kGroupRay) see everything but the robot.
    if ((proxy->m_collisionFilterGroup & kRayMask) == 0 ||
        (kGroupRay & proxy->m_collisionFilterMask) == 0) {
      continue;
    }
    const btCollisionShape* shape = object->getCollisionShape();
    Target target{object, {}, false, {}, {}};
    // Padded so that no rounding can cull a ray that the exact test below would find.
    const btVector3 pad(kShapeMargin, kShapeMargin, kShapeMargin);
    shape->getAabb(object->getWorldTransform(), target.bounds_W[0], target.bounds_W[1]);
    target.bounds_W[0] -= pad;
    target.bounds_W[1] += pad;
    if (shape->getShapeType() == BOX_SHAPE_PROXYTYPE) {
      target.box = true;
      target.half_extents = static_cast<const btBoxShape*>(shape)->getHalfExtentsWithMargin();
      target.from_O = object->getWorldTransform().invXform(a);
    }
    targets.push_back(target);
  }

  distances.resize(to.size());
  for (std::size_t r = 0; r < to.size(); ++r) {
    const btVector3 b = to_bt(to[r]);
    const btVector3 direction = b - a;
    btVector3 inverse_direction;
    unsigned int sign[3];
    for (int k = 0; k < 3; ++k) {
      inverse_direction[k] = direction[k] == 0.0 ? BT_LARGE_FLOAT : 1.0 / direction[k];
      sign[k] = inverse_direction[k] < 0.0;
    }
    btScalar closest = 1.0;  // fraction of the ray
    bool hit = false;
    for (const Target& target : targets) {
      // Only a ray through the object's AABB before the closest hit so far can hit it there.
      btScalar aabb_entry;
      if (!btRayAabb2(a, inverse_direction, sign, target.bounds_W, aabb_entry, 0.0, closest)) {
        continue;
      }
      const btTransform& T_WO = target.object->getWorldTransform();
      if (target.box) {
        btScalar fraction = closest;
        btVector3 normal;
        if (btRayAabb(target.from_O, T_WO.invXform(b), -target.half_extents, target.half_extents,
                      fraction, normal)) {
          closest = fraction;
          hit = true;
        }
      } else {
        btCollisionWorld::ClosestRayResultCallback result(a, b);
        result.m_closestHitFraction = closest;
        btTransform T_from = btTransform::getIdentity(), T_to = btTransform::getIdentity();
        T_from.setOrigin(a);
        T_to.setOrigin(b);
        btCollisionWorld::rayTestSingle(T_from, T_to, const_cast<btCollisionObject*>(target.object),
                                        target.object->getCollisionShape(), T_WO, result);
        if (result.hasHit()) {
          closest = result.m_closestHitFraction;
          hit = true;
        }
      }
    }
    distances[r] = hit ? closest * (to[r] - from).norm() : std::numeric_limits<double>::infinity();
  }
}

}  // namespace faultbench::sim::internal
