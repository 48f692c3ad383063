#pragma once
// The wheels as parts of the chassis that spin: each wheel is fixed to the chassis but for its
// spin, one scalar degree of freedom with the wheel's inertia about the axle. Per step the
// solver finds the impulses of the tyres' floor contacts (a spring-damper normal, Coulomb
// friction) and of the motors (a velocity target within a torque limit) by projected
// Gauss-Seidel over the rows, as a sequential-impulse solver does (Catto, "Iterative Dynamics
// with Temporal Coherence", GDC 2005; the soft normal after Catto, "Soft Constraints", GDC
// 2011), with Bullet's choices: one friction row along the slip, warm starting. The physics is
// that of hinged wheel bodies, without the five hinge rows per wheel that held them on.
//
// Plain Eigen: the scene turns Bullet's state into the chassis and contacts and back.

#include <Eigen/Core>
#include <vector>

namespace faultbench::sim::internal {

// The chassis the tyres act on, velocities at the start of the solve (gravity included).
struct SolverBody {
  double inverse_mass = 0.0;                                  // 1/kg
  Eigen::Matrix3d inverse_inertia = Eigen::Matrix3d::Zero();  // world frame, about the CoM
  Eigen::Vector3d com = Eigen::Vector3d::Zero();              // world frame
  Eigen::Vector3d v = Eigen::Vector3d::Zero();                // m/s, of the CoM
  Eigen::Vector3d w = Eigen::Vector3d::Zero();                // rad/s
};

// One wheel, world frame, as the step starts.
struct SolverWheel {
  Eigen::Vector3d hub = Eigen::Vector3d::Zero();
  Eigen::Vector3d axle = Eigen::Vector3d::UnitY();  // unit, fixed in the chassis
  double spin_inertia = 0.0;                        // kg m^2 about the axle
  double spin = 0.0;               // rad/s, absolute angular velocity about the axle
  double motor_target = 0.0;       // rad/s, spin relative to the chassis
  double max_motor_impulse = 0.0;  // N m s per step
  double motor_impulse = 0.0;      // N m s: the warm start in, this step's out
};

// A point where a tyre touches the floor: the wheel pushed along +normal.
struct SolverContact {
  int wheel = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, from the floor to the tyre
  double depth = 0.0;                                 // m, penetration (> 0 when pressed in)
  double friction = 1.0;                              // Coulomb coefficient
  double stiffness = 0.0;                             // N/m
  double damping = 0.0;                               // N s/m
  double slip_damping = 0.0;  // N s/m: friction per m/s of slip below its limit (0: rigid)
  // Impulses (N s): the warm start in, this step's out.
  double normal_impulse = 0.0;
  double friction_impulse = 0.0;
};

// The tyre and motor rows of one step. Bullet's solver runs them inside its own iterations, so
// the tyres and everything the chassis touches are solved together.
class TyreSolver {
 public:
  // Builds this step's rows from the chassis as the solve starts and applies the warm start
  // (the impulses the wheels and contacts hold). The three are used until the next begin.
  void begin(double dt, SolverBody& chassis, std::vector<SolverWheel>& wheels,
             std::vector<SolverContact>& contacts);
  // One projected Gauss-Seidel sweep: changes the chassis' velocities and the wheels' spins,
  // and leaves every row's impulse in its wheel or contact. Returns the sum of the squared
  // impulse changes, the residual by which Bullet's solver decides to stop.
  double iterate();

 private:
  // One scalar row: J V = target, J over the chassis and one wheel's spin.
  struct Row {
    int wheel = -1;
    Eigen::Vector3d jv = Eigen::Vector3d::Zero(), jw = Eigen::Vector3d::Zero();
    double js = 0.0;
    // M^-1 J^T, the velocity change per unit impulse.
    Eigen::Vector3d dv = Eigen::Vector3d::Zero(), dw = Eigen::Vector3d::Zero();
    double ds = 0.0;
    double inverse_mass = 0.0;  // 1 / (J M^-1 J^T + softness)
    double target = 0.0;        // the row's velocity target (bias for a soft row)
    double softness = 0.0;      // gamma of a soft row, 0 for a rigid one
  };
  Row make(int wheel, const Eigen::Vector3d& jv, const Eigen::Vector3d& jw, double js,
           double softness) const;
  double velocity(const Row& r) const;
  void apply(const Row& r, double impulse);
  // Changes the row's total impulse towards its target, kept within [lo, hi]; returns the change.
  double solve(const Row& r, double& total, double lo, double hi);

  SolverBody* chassis_ = nullptr;
  std::vector<SolverWheel>* wheels_ = nullptr;
  std::vector<SolverContact>* contacts_ = nullptr;
  std::vector<Row> motors_, normals_, frictions_;
};

}  // namespace faultbench::sim::internal
