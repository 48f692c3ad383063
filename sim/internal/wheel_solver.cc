#include "sim/internal/wheel_solver.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace faultbench::sim::internal {

TyreSolver::Row TyreSolver::make(int wheel, const Eigen::Vector3d& jv, const Eigen::Vector3d& jw,
                                 double js, double softness) const {
  Row r;
  r.wheel = wheel;
  r.jv = jv;
  r.jw = jw;
  r.js = js;
  r.softness = softness;
  r.dv = chassis_->inverse_mass * jv;
  r.dw = chassis_->inverse_inertia * jw;
  r.ds = js / (*wheels_)[wheel].spin_inertia;
  r.inverse_mass = 1.0 / (jv.dot(r.dv) + jw.dot(r.dw) + js * r.ds + softness);
  return r;
}

double TyreSolver::velocity(const Row& r) const {
  return r.jv.dot(chassis_->v) + r.jw.dot(chassis_->w) + r.js * (*wheels_)[r.wheel].spin;
}

void TyreSolver::apply(const Row& r, double impulse) {
  chassis_->v += r.dv * impulse;
  chassis_->w += r.dw * impulse;
  (*wheels_)[r.wheel].spin += r.ds * impulse;
}

double TyreSolver::solve(const Row& r, double& total, double lo, double hi) {
  const double delta = -(velocity(r) - r.target + r.softness * total) * r.inverse_mass;
  const double next = std::clamp(total + delta, lo, hi);
  const double change = next - total;
  apply(r, change);
  total = next;
  return change;
}

void TyreSolver::begin(double dt, SolverBody& chassis, std::vector<SolverWheel>& wheels,
                       std::vector<SolverContact>& contacts) {
  chassis_ = &chassis;
  wheels_ = &wheels;
  contacts_ = &contacts;
  motors_.clear();
  normals_.clear();
  frictions_.clear();
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  // A motor turns its wheel against the chassis: the relative spin is its velocity.
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    Row r = make(static_cast<int>(i), zero, -wheels[i].axle, 1.0, 0.0);
    r.target = wheels[i].motor_target;
    motors_.push_back(r);
  }
  for (const SolverContact& c : contacts) {
    const SolverWheel& wheel = wheels[c.wheel];
    const Eigen::Vector3d& a = wheel.axle;
    // Hub to the tread's lowest point, pressed into the floor: Bullet's contact point on a wheel
    // body. Its length is the tyre's radius whatever the load, so equal spins roll equally; to the
    // floor under it the lever would shrink with each wheel's load and a side's wheels fight.
    const Eigen::Vector3d r = c.point - c.depth * c.normal - wheel.hub;
    const Eigen::Vector3d arm = wheel.hub - chassis.com;
    const Eigen::Matrix3d across_axle = Eigen::Matrix3d::Identity() - a * a.transpose();
    // The tyre's material at the contact moves with the chassis and the wheel's spin:
    // u = v + w x arm + (P w + spin a) x r, P removing the axle component the spin replaces.
    auto row = [&](const Eigen::Vector3d& t, double softness) {
      const Eigen::Vector3d r_x_t = r.cross(t);
      return make(c.wheel, t, arm.cross(t) + across_axle * r_x_t, a.dot(r_x_t), softness);
    };
    // The tyre as a spring and damper along the normal, implicit in the step.
    const double spring = c.damping + dt * c.stiffness;
    Row normal = row(c.normal, 1.0 / (dt * spring));
    normal.target = dt * c.stiffness / spring * c.depth / dt;
    normals_.push_back(normal);
    // Friction as Bullet's solver has it: one row along the contact's slip as the step starts
    // (along the rolling direction when there is none), within friction x normal impulse. It is
    // soft: a damper of slip_damping on the slip speed (softness 1 / (c dt)) until the limit, so
    // a tyre at a small slip, a gentle turn's scrub, takes a force that grows with the slip, as
    // a compliant tyre's does, not the limit at once.
    Eigen::Vector3d rolling = a.cross(c.normal);
    if (rolling.squaredNorm() < 1e-12) rolling = c.normal.unitOrthogonal();
    rolling.normalize();
    const Eigen::Vector3d lateral = c.normal.cross(rolling);
    const double slip_rolling = velocity(row(rolling, 0.0));
    const double slip_lateral = velocity(row(lateral, 0.0));
    Eigen::Vector3d slip = rolling;
    if (std::hypot(slip_rolling, slip_lateral) > 0.0) {
      slip = (slip_rolling * rolling + slip_lateral * lateral).normalized();
    }
    frictions_.push_back(row(slip, c.slip_damping > 0.0 ? 1.0 / (c.slip_damping * dt) : 0.0));
  }
  // Warm start from the last step's impulses.
  for (std::size_t i = 0; i < wheels.size(); ++i) apply(motors_[i], wheels[i].motor_impulse);
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    apply(normals_[k], contacts[k].normal_impulse);
    apply(frictions_[k], contacts[k].friction_impulse);
  }
}

double TyreSolver::iterate() {
  double residual = 0.0;
  const auto add = [&residual](double change) { residual += change * change; };
  std::vector<SolverWheel>& wheels = *wheels_;
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    const double limit = wheels[i].max_motor_impulse;
    add(solve(motors_[i], wheels[i].motor_impulse, -limit, limit));
  }
  std::vector<SolverContact>& contacts = *contacts_;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    SolverContact& c = contacts[k];
    add(solve(normals_[k], c.normal_impulse, 0.0, INFINITY));
    const double limit = c.friction * c.normal_impulse;
    add(solve(frictions_[k], c.friction_impulse, -limit, limit));
  }
  return residual;
}

}  // namespace faultbench::sim::internal
