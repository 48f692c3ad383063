#pragma once
// The inside of BulletScene, shared by its two sources: bullet_scene.cc (the world, the arena,
// the chassis, the hinged wheels, rays) and contact_wheels.cc (the wheels of
// WheelModel::kContacts). Nothing else includes it.

#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "robots/robot_model.h"
#include "sim/internal/bullet_scene.h"
#include "sim/internal/wheel_solver.h"

namespace faultbench::sim::internal {

// Collision groups: rays ignore the robot's own bodies.
constexpr int kGroupRobot = 1 << 6;
constexpr int kGroupEnvironment = 1 << 7;
constexpr int kGroupRay = 1 << 8;
constexpr int kGroupFloorPlane = 1 << 9;
constexpr int kMaskAll = -1;
constexpr int kRayMask = ~kGroupRobot;

// Shape tags for the compound filter (bullet_scene.cc).
constexpr int kTreadShape = 1;
constexpr int kFloorShape = 2;

// Speed scale below which rolling resistance fades out, so it never drives a wheel backwards.
constexpr double kRollingResistanceSpeedScale = 0.5;  // rad/s

inline btVector3 to_bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d to_eigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

inline btTransform to_bt(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  const btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                          R(2, 2));
  return btTransform(basis, to_bt(Eigen::Vector3d(X.translation())));
}

inline Eigen::Isometry3d to_eigen(const btTransform& T) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const btMatrix3x3& B = T.getBasis();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = B[r][c];
  }
  X.translation() = to_eigen(T.getOrigin());
  return X;
}

// A mass carried by a link: its centre and its inertia about that centre, link frame.
struct MassPart {
  double m;
  Eigen::Vector3d c;
  Eigen::Matrix3d I;
};

// The joint of a wheel, checked to be a continuous joint of the root link.
const robots::Joint& wheel_joint(const robots::RobotModel& model, const std::string& joint_name);

// A dynamics world that lets the scene adjust this step's contacts between collision detection
// and the solver (the treads' surface motion, below).
class TreadWorld : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
  std::function<void()> before_solve;
  void solveConstraints(btContactSolverInfo& info) override {
    if (before_solve) before_solve();
    btDiscreteDynamicsWorld::solveConstraints(info);
  }
};

// Bullet's solver with one more set of rows: after Bullet's own rows in each iteration it calls
// `after_iteration`, where the scene solves the tyres against the same bodies; their residual
// joins Bullet's, so the iterations stop for neither set alone.
class TyreConstraintSolver : public btSequentialImpulseConstraintSolver {
 public:
  std::function<double(int iteration)> after_iteration;
  // The solver's working copy of a body in the group being solved, or nullptr.
  btSolverBody* working_body(const btCollisionObject* o) {
    const int id = o->getCompanionId();
    if (id < 0 || id >= m_tmpSolverBodyPool.size() || m_tmpSolverBodyPool[id].m_originalBody != o) {
      return nullptr;
    }
    return &m_tmpSolverBodyPool[id];
  }

 protected:
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                btPersistentManifold** manifolds, int num_manifolds,
                                btTypedConstraint** constraints, int num_constraints,
                                const btContactSolverInfo& info, btIDebugDraw* draw) override {
    btScalar residual = btSequentialImpulseConstraintSolver::solveSingleIteration(
        iteration, bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints, info,
        draw);
    if (after_iteration) residual += after_iteration(iteration);
    return residual;
  }
};

// A constraint of no rows on the chassis: Bullet solves only islands that hold a contact or a
// constraint, and the tyres' rows must run every step, touching anything or not.
class TyreAnchor : public btTypedConstraint {
 public:
  explicit TyreAnchor(btRigidBody& chassis) : btTypedConstraint(CONTACT_CONSTRAINT_TYPE, chassis) {}
  void getInfo1(btConstraintInfo1* info) override {
    info->m_numConstraintRows = 0;
    info->nub = 0;
  }
  void getInfo2(btConstraintInfo2*) override {}
  void setParam(int, btScalar, int) override {}
  btScalar getParam(int, int) const override { return 0.0; }
};

struct BulletScene::Impl {
  // Bullet objects are destroyed in ~Impl in an order Bullet accepts.
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  TyreConstraintSolver solver;
  TreadWorld world{&dispatcher, &broadphase, &solver, &config};

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints;

  struct Wheel {
    // WheelModel::kBodies: the wheel's body on its hinge.
    btRigidBody* body = nullptr;
    btHingeConstraint* hinge = nullptr;
    btJointFeedback feedback;
    btCompoundShape* compound = nullptr;
    btCylinderShape* cylinder = nullptr;                // the tread, in either model
    Eigen::Vector3d axis_C = Eigen::Vector3d::UnitY();  // axle in the chassis body frame
    double urdf_radius = 0.0;
    double rolling_resistance = 0.0;
    int side_wheel_count = 1;
    // WheelModel::kContacts: the wheel fixed to the chassis but for its spin.
    Eigen::Vector3d hub_C = Eigen::Vector3d::Zero();  // chassis body frame
    double half_width = 0.0;
    double stiffness = 0.0, damping = 0.0, friction = 1.0, slip_damping = 0.0;
    // N m s about the axle that Bullet's tread contacts gave the chassis in the last step and
    // that belongs to the spin.
    double tread_spin_impulse = 0.0;
  };
  std::vector<std::unique_ptr<Wheel>> wheels;
  btRigidBody* chassis = nullptr;
  Eigen::Isometry3d X_LC = Eigen::Isometry3d::Identity();  // chassis body frame in base_link
  std::vector<btRigidBody*> dropped;
  bool contact_wheels = false;  // WheelModel::kContacts
  double floor_friction = 0.8;
  std::vector<SolverContact> contacts;  // the last step's floor contacts, for warm starting
  std::vector<double> tyre_load;        // N per wheel, the last step's normal force
  std::vector<int> tread_wheel;         // chassis compound child index -> wheel index, or -1
  // This step's tyre rows, run inside Bullet's solver.
  TyreSolver tyres;
  SolverBody tyre_chassis;
  // WheelModel::kContacts: each wheel's spin and motor, by wheel index, kept from step to step
  // (prepare_tyres sets the hub and axle where the chassis has them).
  std::vector<SolverWheel> tyre_spins;
  double tyre_dt = 0.0;
  bool tyres_solved = false;

  ~Impl() {
    for (auto& c : constraints) world.removeConstraint(c.get());
    for (auto& b : bodies) world.removeRigidBody(b.get());
  }

  btCollisionShape* own(std::unique_ptr<btCollisionShape> shape) {
    shapes.push_back(std::move(shape));
    return shapes.back().get();
  }

  btRigidBody* add_body(double mass, const Eigen::Vector3d& inertia, btCollisionShape* shape,
                        const Eigen::Isometry3d& X_W, double friction, int group,
                        int mask = kMaskAll);
  btRigidBody* add_static_box(const Eigen::Isometry3d& X_W, const Eigen::Vector3d& size,
                              double friction, int mask = kMaskAll);
  // A URDF link as a rigid body: body frame at the CoM on the principal axes (as Bullet needs),
  // collision shapes placed in a compound relative to it.
  btRigidBody* add_link(const robots::Link& link, const Eigen::Isometry3d& X_WL,
                        const std::vector<Payload>& payloads, const std::vector<MassPart>& carried,
                        double friction, Eigen::Isometry3d* X_LB_out,
                        btCylinderShape** first_cylinder);

  void add_arena(const ArenaSpec& arena);
  void add_chassis(const WorldSpec& spec, const Eigen::Isometry3d& X_WBase);
  // Returns the wheel's truth as it starts.
  WheelTruth add_wheel(const robots::RobotModel& model, const robots::DriveParams& drive,
                       const std::string& joint_name, bool left, int side_wheel_count,
                       const Eigen::Isometry3d& X_WBase);
  // Keeps a new wheel; returns its truth as it starts.
  WheelTruth keep_wheel(std::unique_ptr<Wheel> w, const std::string& joint_name, bool left) {
    WheelTruth state;
    state.joint = joint_name;
    state.left = left;
    state.radius = w->urdf_radius;
    wheels.push_back(std::move(w));
    return state;
  }
  WheelTruth add_contact_wheel(const robots::RobotModel& model, const robots::DriveParams& drive,
                               const std::string& joint_name, bool left, int side_wheel_count);
  // The wheel whose tread is child `index` of the chassis' compound, or -1.
  int tread_of(int index) const {
    return index < 0 || index >= static_cast<int>(tread_wheel.size()) ? -1 : tread_wheel[index];
  }
  // Before Bullet solves: each tread contact moves with its wheel's spin.
  void drive_treads();
  // After: the spin's share of the treads' friction goes from the chassis to the wheels.
  void collect_tread_friction();
  // Before Bullet steps: this step's wheels and floor contacts.
  void prepare_tyres(double dt, const std::vector<WheelTruth>& truth);
  // Inside Bullet's solver, after its rows of each iteration: one sweep of the tyre rows;
  // returns its residual.
  double solve_tyres(int iteration);
  // After: the wheels' new spins and loads.
  void finish_tyres();
  void find_floor_contact(int i, const btTransform& T_WC, std::vector<SolverContact>& out) const;
};

}  // namespace faultbench::sim::internal
