#include "biped/planning/lower_body.hpp"

#include <fmt/format.h>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "biped/planning/smooth_profile.hpp"

namespace biped {
namespace fs = bipedgen::paper_biped::full_ss;

namespace {

constexpr int kNewtonIterations = 30;
constexpr double kTolerance = 1e-12;
// Beyond this lean of a straight leg the rolling foot (|theta1| ~ lean) leaves any plausible rack travel.
constexpr double kMaxLegLean = 0.6;

double straight_thigh(const RobotGeometry& g, double d1) { return g.beta + d1 / g.R; }

// Set the thigh angles from the knee rule: stance straight, rear flexed by `flex`.
void apply_knees(const RobotGeometry& g, Q& q, double flex) {
  q(th2L) = straight_thigh(g, q(d1L));
  q(th2R) = straight_thigh(g, q(d1R)) - flex;
}

struct DoubleSupportState {
  Q q, qd, qdd;
};

// Solve the rear-sole constraint for (d1L, d1R) at knee flexion alpha*s, then
// the rates and accelerations from J q' = 0 and J q'' + J' q' = 0.
class DoubleSupportSolver {
 public:
  DoubleSupportSolver(const FullConstants& k, const RobotGeometry& g, double rear_x) : k_(k), g_(g), rear_x_(rear_x) {}

  [[nodiscard]] DoubleSupportState solve(const Q& guess, const Profile& flex, double t) const {
    Q q = guess;
    q(th3) = 0;
    Eigen::Vector2d residual;
    // each Newton step evaluates the position and the Jacobian on one set of sines and cosines
    bool converged = false;
    fs::Trig<double> tr{};
    for (int it = 0; it < kNewtonIterations; ++it) {
      apply_knees(g_, q, flex.value);
      tr = fs::trig(k_, q);
      residual = fs::soleR_position(k_, tr, q) - Eigen::Vector2d(rear_x_, 0);
      if ((converged = residual.norm() < kTolerance)) break;
      const Eigen::Matrix2d A = reduced_jacobian(tr, q);
      const Eigen::Vector2d step = A.partialPivLu().solve(residual);
      q(d1L) -= step(0);
      q(d1R) -= step(1);
    }
    if (!converged) {
      apply_knees(g_, q, flex.value);
      tr = fs::trig(k_, q);
      residual = fs::soleR_position(k_, tr, q) - Eigen::Vector2d(rear_x_, 0);
    }
    if (!(residual.norm() < 1e-9)) {
      throw UnreachableError(
          fmt::format("double support at t = {:.4f} s: the rear foot cannot stay on the ground "
                      "(constraint residual {:.3g} m)",
                      t, residual.norm()));
    }
    // rates: q' = A u' + b s', with b = d q / d s = -alpha e_th2R (the flexion is alpha * s)
    const fs::PointJacobian<double> J = fs::soleR_jacobian(k_, tr, q);
    const Eigen::Matrix2d A = reduced(J);
    Q qd = Q::Zero();
    const Eigen::Vector2d u_rate = A.partialPivLu().solve(J.col(th2R) * flex.rate);
    qd(d1L) = u_rate(0);
    qd(d1R) = u_rate(1);
    qd(th2L) = qd(d1L) / g_.R;
    qd(th2R) = qd(d1R) / g_.R - flex.rate;
    Q qdd = Q::Zero();
    const Eigen::Vector2d rhs = J.col(th2R) * flex.acceleration - fs::soleR_jacobian_dot_qd(k_, tr, q, qd);
    const Eigen::Vector2d u_acc = A.partialPivLu().solve(rhs);
    qdd(d1L) = u_acc(0);
    qdd(d1R) = u_acc(1);
    qdd(th2L) = qdd(d1L) / g_.R;
    qdd(th2R) = qdd(d1R) / g_.R - flex.acceleration;
    return {q, qd, qdd};
  }

 private:
  [[nodiscard]] Eigen::Matrix2d reduced_jacobian(const fs::Trig<double>& tr, const Q& q) const {
    return reduced(fs::soleR_jacobian(k_, tr, q));
  }
  // d(sole)/d(d1L, d1R) with the thighs following the knee rule
  [[nodiscard]] Eigen::Matrix2d reduced(const fs::PointJacobian<double>& J) const {
    Eigen::Matrix2d A;
    A.col(0) = J.col(d1L) + J.col(th2L) / g_.R;
    A.col(1) = J.col(d1R) + J.col(th2R) / g_.R;
    return A;
  }

  const FullConstants& k_;
  RobotGeometry g_;
  double rear_x_;
};

// The swing leg (d1R, th2R) that puts the sole at a target, given the stance leg.
class SwingSolver {
 public:
  SwingSolver(const FullConstants& k) : k_(k) {}

  void solve(Q& q, Q& qd, Q& qdd, const Eigen::Vector2d& p, const Eigen::Vector2d& v, const Eigen::Vector2d& a, double t) const {
    // each Newton step evaluates the position and the Jacobian on one set of sines and cosines
    Eigen::Vector2d residual;
    bool converged = false;
    fs::Trig<double> tr{};
    for (int it = 0; it < kNewtonIterations; ++it) {
      tr = fs::trig(k_, q);
      residual = fs::soleR_position(k_, tr, q) - p;
      if ((converged = residual.norm() < kTolerance)) break;
      const fs::PointJacobian<double> J = fs::soleR_jacobian(k_, tr, q);
      Eigen::Matrix2d A;
      A << J.col(d1R), J.col(th2R);
      const Eigen::Vector2d step = A.partialPivLu().solve(residual);
      q(d1R) -= step(0);
      q(th2R) -= step(1);
    }
    if (!converged) {
      tr = fs::trig(k_, q);
      residual = fs::soleR_position(k_, tr, q) - p;
    }
    if (!(residual.norm() < 1e-9)) {
      throw UnreachableError(
          fmt::format("single support at t = {:.4f} s: the swing foot cannot reach ({:.4f}, {:.4f}) m "
                      "(residual {:.3g} m)",
                      t, p.x(), p.y(), residual.norm()));
    }
    const fs::PointJacobian<double> J = fs::soleR_jacobian(k_, tr, q);
    Eigen::Matrix2d A;
    A << J.col(d1R), J.col(th2R);
    const auto lu = A.partialPivLu();
    // J_st q_st' + A u' = v
    const Eigen::Vector2d stance_rate = J.col(d1L) * qd(d1L) + J.col(th2L) * qd(th2L);
    const Eigen::Vector2d u_rate = lu.solve(v - stance_rate);
    qd(d1R) = u_rate(0);
    qd(th2R) = u_rate(1);
    // J q'' + J' q' = a
    const Eigen::Vector2d stance_acc = J.col(d1L) * qdd(d1L) + J.col(th2L) * qdd(th2L);
    const Eigen::Vector2d u_acc = lu.solve(a - stance_acc - fs::soleR_jacobian_dot_qd(k_, tr, q, qd));
    qdd(d1R) = u_acc(0);
    qdd(th2R) = u_acc(1);
  }

 private:
  const FullConstants& k_;
};

}  // namespace

double touchdown_front_d1(const RobotGeometry& robot, double step_length) {
  // both legs straight, hips meeting: front d0, rear d_r = -d0 - 2 beta R, and
  // 2 d0 + 2 L sin(beta + d0/R) = -step - 2 beta R
  const double L = robot.l1 + robot.l2;
  double d = -step_length / 4;
  for (int it = 0; it < 60; ++it) {
    const double f = 2 * d + 2 * L * std::sin(robot.beta + d / robot.R) + step_length + 2 * robot.beta * robot.R;
    const double df = 2 + 2 * L / robot.R * std::cos(robot.beta + d / robot.R);
    if (std::abs(df) < 1e-12) break;
    d -= f / df;
    if (std::abs(f) < 1e-14) break;
  }
  const double f = 2 * d + 2 * L * std::sin(robot.beta + d / robot.R) + step_length + 2 * robot.beta * robot.R;
  const double lean = std::abs(robot.beta + d / robot.R);
  if (!(std::abs(f) < 1e-9) || lean > kMaxLegLean) {
    throw UnreachableError(
        fmt::format("touch-down at t = 0 s: the step of {:.3f} m is out of reach: with both knees straight "
                    "the legs would lean {:.2f} rad from the vertical (at most {:.2f}; residual {:.3g} m)",
                    step_length, lean, kMaxLegLean, std::abs(f)));
  }
  return d;
}

LowerBodyPlan plan_lower_body(const FullConstants& k, const RobotGeometry& robot, const GaitSpec& gait) {
  LowerBodyPlan plan;
  plan_lower_body(k, robot, gait, plan);
  return plan;
}

void plan_lower_body(const FullConstants& k, const RobotGeometry& robot, const GaitSpec& gait, LowerBodyPlan& plan) {
  const double S = gait.step_length, T = gait.step_period, Tds = gait.double_support_time(), dt = gait.sample_period;
  const int n = gait.samples_per_step();
  const double d0 = touchdown_front_d1(robot, S);
  const double dr = -d0 - 2 * robot.beta * robot.R;
  const DoubleSupportSolver ds(k, robot, -S);
  const auto flex_at = [&](double t) {  // alpha * s(t), s a minimum-jerk step: at rest at both ends
    const Profile s = min_jerk(t / Tds, Tds);
    return Profile{gait.alpha * s.value, gait.alpha * s.rate, gait.alpha * s.acceleration};
  };

  std::vector<LowerBodySample>& out = plan.samples;
  out.clear();
  out.reserve(static_cast<size_t>(n));
  plan.q_jump_max = plan.qd_jump_max = 0;
  Q touchdown = Q::Zero();
  touchdown(d1L) = d0;
  touchdown(d1R) = dr;
  Q guess = touchdown;
  int i = 0;
  for (; i < n && i * dt < Tds - 1e-12; ++i) {
    const double t = i * dt;
    const DoubleSupportState s = ds.solve(guess, flex_at(t), t);
    guess = s.q + s.qd * dt + s.qdd * (dt * dt / 2);  // warm start the next sample by Taylor extrapolation
    const Eigen::Vector2d sole = fs::soleR_position(k, s.q);
    out.push_back({t, Phase::double_support, s.q, s.qd, s.qdd, sole.x(), sole.y()});
  }
  // lift-off state (exactly at Tds) and the next touch-down (rear leg of the next step at its t = 0)
  const DoubleSupportState lift = ds.solve(guess, flex_at(Tds), Tds);
  const DoubleSupportState next = ds.solve(touchdown, flex_at(0), 0);
  const Quintic stance({lift.q(d1L), lift.qd(d1L), lift.qdd(d1L)}, {next.q(d1R), next.qd(d1R), next.qdd(d1R)}, T - Tds);
  const SwingSolver swing(k);
  Q q = lift.q, qd = lift.qd, qdd = lift.qdd;
  const auto single_support_state = [&](double t, Q& q, Q& qd, Q& qdd) {
    const double ts = t - Tds, duration = T - Tds, tau = ts / duration;
    const Profile d = stance.at(ts);
    q(d1L) = d.value;
    qd(d1L) = d.rate;
    qdd(d1L) = d.acceleration;
    q(th2L) = straight_thigh(robot, d.value);
    qd(th2L) = d.rate / robot.R;
    qdd(th2L) = d.acceleration / robot.R;
    const Profile x = min_jerk(tau, duration), y = bump(tau, duration);
    Eigen::Vector2d p(-S + 2 * S * x.value, gait.swing_clearance * y.value);
    const Eigen::Vector2d v(2 * S * x.rate, gait.swing_clearance * y.rate);
    const Eigen::Vector2d a(2 * S * x.acceleration, gait.swing_clearance * y.acceleration);
    swing.solve(q, qd, qdd, p, v, a, t);
    return p;
  };
  // continuity at lift-off: the double-support state there against the single-support one
  {
    Q q1 = lift.q, qd1 = lift.qd, qdd1 = lift.qdd;
    single_support_state(Tds, q1, qd1, qdd1);
    plan.q_jump_max = std::max(plan.q_jump_max, (q1 - lift.q).cwiseAbs().maxCoeff());
    plan.qd_jump_max = std::max(plan.qd_jump_max, (qd1 - lift.qd).cwiseAbs().maxCoeff());
  }
  for (; i < n; ++i) {
    const double t = i * dt;
    // warm start the swing leg by Taylor extrapolation from the last sample
    q(d1R) += qd(d1R) * dt + qdd(d1R) * dt * dt / 2;
    q(th2R) += qd(th2R) * dt + qdd(th2R) * dt * dt / 2;
    const Eigen::Vector2d p = single_support_state(t, q, qd, qdd);
    plan.samples.push_back({t, Phase::single_support, q, qd, qdd, p.x(), p.y()});
  }
  // continuity at touch-down: the end of this step against the start of the next, legs swapped
  {
    Q qT = q, qdT = qd, qddT = qdd;
    single_support_state(T, qT, qdT, qddT);
    plan.q_jump_max = std::max(plan.q_jump_max, (swap_legs(qT) - next.q).cwiseAbs().maxCoeff());
    plan.qd_jump_max = std::max(plan.qd_jump_max, (swap_legs(qdT) - next.qd).cwiseAbs().maxCoeff());
  }
}

}  // namespace biped
