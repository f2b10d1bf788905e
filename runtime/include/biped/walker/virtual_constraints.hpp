#pragma once
// The feedback that walks an optimised step of an underactuated robot (a point foot has no
// ankle motor, so the robot's lean about its foot cannot be driven in time): hybrid zero
// dynamics' virtual constraints (Westervelt, Grizzle and Koditschek 2003). The motors' coordinates
// follow the plan as functions of a phase s(q), the stance foot to the centre of mass along the
// floor over the step's (0 at the plan's first node, 1 at its last), not of time; the robot's
// lean then moves along the plan's own path at whatever pace the dynamics gives it. Outputs
// y = q_a - h(s), with h the cubic Hermite interpolant of the plan's nodes in s; the motors
// make y'' = -Kp y - Kd y' exactly (input-output linearization on the pinned view's H, c, G).
// Generic over the pinned view (its Traits); the centre of mass from the emitted com_positions,
// its derivatives by central differences.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "biped/model/robot.hpp"
#include "biped/walker/walk_solution.hpp"

namespace biped {

template <class View>
class VirtualConstraints {
 public:
  static constexpr int kDof = View::dof;
  static constexpr int kMotors = View::actuated;
  using Vector = typename View::template Vector<double>;
  using Motors = Eigen::Matrix<double, kMotors, 1>;

  // omega: the outputs' natural frequency (rad/s), critically damped. landing_depth: the plan
  // lands its swing foot on the floor with zero velocity, which on a soft floor (MuJoCo's) can
  // leave it hovering; over the last fifth of the step the outputs aim it that much lower.
  VirtualConstraints(const Robot<View>& r, const WalkSolution& plan, double omega, double landing_depth)
      : r_(r), kp_(omega * omega), kd_(2 * omega) {
    const size_t n = plan.q.size();
    if (n < 3) throw std::invalid_argument("VirtualConstraints: the plan has fewer than three nodes");
    x0_ = com_x(plan.q.front());
    span_ = com_x(plan.q.back()) - x0_;
    for (size_t k = 0; k < n; ++k) {
      const Vector q = plan.q[k], qd = plan.qd[k];
      const double s = (com_x(q) - x0_) / span_, sd = com_x_rate(q, qd) / span_;
      if (k > 0 && !(s > s_.back()))
        throw std::invalid_argument("VirtualConstraints: the centre of mass does not move forward at every node");
      if (!(sd > 0)) throw std::invalid_argument("VirtualConstraints: the centre of mass stops during the step");
      s_.push_back(s);
      Motors a, da;
      for (int j = 0; j < kMotors; ++j) a(j) = q(View::actuated_coordinates[j]), da(j) = qd(View::actuated_coordinates[j]) / sd;
      h_.push_back(a);
      dh_.push_back(da);
    }
    const Eigen::Matrix<double, 2, kDof> J = contact_jacobians(r_.k, Vector(plan.q.back())).template middleRows<2>(2 * View::swing_contact);
    Eigen::Matrix<double, 2, kMotors> Ja;
    for (int j = 0; j < kMotors; ++j) Ja.col(j) = J.col(View::actuated_coordinates[j]);
    landing_ = Ja.completeOrthogonalDecomposition().solve(Eigen::Vector2d(0, -landing_depth));
  }

  [[nodiscard]] double phase(const Vector& q) const { return (com_x(q) - x0_) / span_; }
  // The centre of mass from the stance foot.
  [[nodiscard]] Eigen::Vector2d com(const Vector& q) const {
    const auto at = com_positions(r_.k, q);
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (int b = 0; b < View::bodies; ++b) c += masses_(b) * at.col(b);
    return c / masses_.sum();
  }

  struct Command {
    Motors u;
    Motors y;  // the outputs' error
    double s = 0;
  };
  // The motors' torques at the pinned view's state (q, q').
  [[nodiscard]] Command command(const Vector& q, const Vector& qd) const {
    const Eigen::Matrix<double, 1, kDof> J = com_x_jacobian(q);
    const double s = (com_x(q) - x0_) / span_, sd = J.dot(qd) / span_;
    const double jdot_qd = com_x_curvature(q, qd) / span_;  // d/dt of s' at q'' = 0
    Motors h, dh, ddh;
    interpolate(s, h, dh, ddh);
    Motors qa, qda;
    Eigen::Matrix<double, kMotors, kDof> S = Eigen::Matrix<double, kMotors, kDof>::Zero();
    for (int j = 0; j < kMotors; ++j) {
      const int i = View::actuated_coordinates[j];
      qa(j) = q(i), qda(j) = qd(i), S(j, i) = 1;
    }
    const Motors y = qa - h, yd = qda - dh * sd;
    // y'' = Y q'' + b, with Y = S - h'(s) J / span and b = -h''(s) s'^2 - h'(s) (J' q') / span
    const Eigen::Matrix<double, kMotors, kDof> Y = S - dh * J / span_;
    const Motors b = -ddh * sd * sd - dh * jdot_qd;
    typename View::template Matrix<double> H;
    Vector c, G;
    dynamics(r_.k, q, qd, H, c, G);
    const auto lu = H.partialPivLu();
    const Eigen::Matrix<double, kMotors, kMotors> YHB = Y * lu.solve(r_.B);
    const Motors v = -kp_ * y - kd_ * yd;
    Command out;
    out.u = YHB.partialPivLu().solve(v - b + Y * lu.solve(c + G));
    out.y = y;
    out.s = s;
    return out;
  }

 private:
  [[nodiscard]] double com_x(const Vector& q) const { return com(q)(0); }
  [[nodiscard]] double com_x_rate(const Vector& q, const Vector& qd) const { return com_x_jacobian(q).dot(qd); }
  [[nodiscard]] Eigen::Matrix<double, 1, kDof> com_x_jacobian(const Vector& q) const {
    Eigen::Matrix<double, 1, kDof> J;
    for (int i = 0; i < kDof; ++i) {
      Vector up = q, down = q;
      up(i) += kStep, down(i) -= kStep;
      J(i) = (com_x(up) - com_x(down)) / (2 * kStep);
    }
    return J;
  }
  // q'^T (d2 x_com / dq2) q': the second difference along q'.
  [[nodiscard]] double com_x_curvature(const Vector& q, const Vector& qd) const {
    const double e = 1e-4 / std::max(1.0, qd.norm());
    return (com_x(q + e * qd) - 2 * com_x(q) + com_x(q - e * qd)) / (e * e);
  }
  // h, h', h'' at s: cubic Hermite between nodes, linear beyond the ends, plus the landing offset.
  void interpolate(double s, Motors& h, Motors& dh, Motors& ddh) const {
    plan(s, h, dh, ddh);
    // smoothstep from kLandingFrom to 1 (then held): sigma, sigma', sigma''
    const double t = std::clamp((s - kLandingFrom) / (1 - kLandingFrom), 0.0, 1.0), w = 1 - kLandingFrom;
    const bool inside = s > kLandingFrom && s < 1;
    h += (3 * t * t - 2 * t * t * t) * landing_;
    if (inside) {
      dh += (6 * t - 6 * t * t) / w * landing_;
      ddh += (6 - 12 * t) / (w * w) * landing_;
    }
  }
  void plan(double s, Motors& h, Motors& dh, Motors& ddh) const {
    const size_t last = s_.size() - 1;
    if (s <= s_.front() || s >= s_.back()) {
      const size_t k = s <= s_.front() ? 0 : last;
      h = h_[k] + dh_[k] * (s - s_[k]);
      dh = dh_[k];
      ddh.setZero();
      return;
    }
    const size_t k = static_cast<size_t>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin()) - 1;
    const double w = s_[k + 1] - s_[k], t = (s - s_[k]) / w;
    const double h00 = 2 * t * t * t - 3 * t * t + 1, h10 = t * t * t - 2 * t * t + t, h01 = -2 * t * t * t + 3 * t * t,
                 h11 = t * t * t - t * t;
    const double d00 = 6 * t * t - 6 * t, d10 = 3 * t * t - 4 * t + 1, d01 = -6 * t * t + 6 * t, d11 = 3 * t * t - 2 * t;
    const double e00 = 12 * t - 6, e10 = 6 * t - 4, e01 = -12 * t + 6, e11 = 6 * t - 2;
    h = h00 * h_[k] + h10 * w * dh_[k] + h01 * h_[k + 1] + h11 * w * dh_[k + 1];
    dh = (d00 * h_[k] + d10 * w * dh_[k] + d01 * h_[k + 1] + d11 * w * dh_[k + 1]) / w;
    ddh = (e00 * h_[k] + e10 * w * dh_[k] + e01 * h_[k + 1] + e11 * w * dh_[k + 1]) / (w * w);
  }

  static constexpr double kStep = 1e-6;
  static constexpr double kLandingFrom = 0.8;  // the phase from which the swing foot aims below the floor
  Robot<View> r_;
  double kp_, kd_;
  Eigen::Matrix<double, 1, View::bodies> masses_ = View::body_masses(r_.p);
  double x0_ = 0, span_ = 1;
  std::vector<double> s_;
  std::vector<Motors> h_, dh_;
  Motors landing_ = Motors::Zero();  // the motors' move that puts the planned touch-down pose's swing foot landing_depth lower
};

}  // namespace biped
