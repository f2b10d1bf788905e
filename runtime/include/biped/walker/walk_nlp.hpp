#pragma once
// One periodic step of a point-foot walker as an IPOPT nonlinear program, for any robot of the
// generic core (Robot<View>: a view pinned at its stance foot, with contacts, motors, limits and
// the leg swap). The transcription is the paper optimiser's (optimize/transcription.hpp): nodes
// k = 0..N carry (q, q', q''), q'' piecewise linear in time, so q' and q follow from it by exact
// linear collocation rows. The dynamics is algebraic: the generalised forces of the motion,
// tau = H q'' + c + G, must lie in the motors' range (the rows of tau no motor reaches vanish at
// every node: a point foot has no ankle torque), and the motors' torques u = (B^T B)^-1 B^T tau
// stay within +-torque_limit. At each node the floor's force on the stance foot
// (ground_reaction) pushes, inside the friction cone; the swing foot stays above the floor, by
// swing_clearance at mid-step; the model's limits hold. The step ends with the swing foot on the
// floor at the step length with zero velocity (no impact), and the next starts from there with
// the legs swapped (swap_legs): periodicity in q and q'. Objective: the integral of |u|^2 over the
// step (trapezoid). Gradients and the constraint Jacobian are exact (the emitted derivatives);
// the Hessian of the Lagrangian is block diagonal, one block per node, each the central
// difference of the exact gradient of that node's part.
#include <fmt/format.h>
#include <IpTNLP.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "biped/model/robot.hpp"
#include "biped/walker/walk_problem.hpp"

namespace biped {

template <class View>
class WalkNlp : public Ipopt::TNLP {
 public:
  static constexpr int kDof = View::dof;
  static constexpr int kMotors = View::actuated;
  static constexpr int kPassive = kDof - kMotors;
  static constexpr int kLimits = View::limits;
  static constexpr int kNodeVariables = 3 * kDof;  // q, q', q''
  // A node's rows: passive generalised forces, motor torques, the stance foot's force (normal,
  // the two sides of the friction cone), the swing foot's height, the limits.
  static constexpr int kNodeRows = kPassive + kMotors + 3 + 1 + kLimits;
  static constexpr int kTouchdownRows = 4;
  using Vector = typename View::template Vector<double>;
  using NodeVector = Eigen::Matrix<double, kNodeVariables, 1>;
  using NodeRows = Eigen::Matrix<double, kNodeRows, 1>;
  using NodeJacobian = Eigen::Matrix<double, kNodeRows, kNodeVariables>;
  using NodeHessian = Eigen::Matrix<double, kNodeVariables, kNodeVariables>;

  struct State {
    Vector q, qd, qdd;
  };
  // One node's rows, their Jacobian over its own variables, and its objective term (unweighted).
  struct Node {
    NodeRows value;
    NodeJacobian jacobian;
    Eigen::Matrix<double, kMotors, 1> u;
    Eigen::Vector3d reaction;  // the floor's force on the stance foot (Fx, Fy) and its moment about it
    double cost = 0;
    NodeVector cost_gradient;
  };

  WalkNlp(const Robot<View>& robot, const WalkProblem& problem, std::vector<double> initial)
      : r_(robot),
        problem_(problem),
        intervals_(problem.intervals),
        h_(problem.step_period() / problem.intervals),
        initial_(std::move(initial)) {
    static_assert(View::stance_contact >= 0 && View::swing_contact >= 0, "the view must carry both legs' contacts");
    // the generalised forces no motor reaches: the left null space of B
    const Eigen::FullPivLU<Eigen::Matrix<double, kMotors, kDof>> lu(r_.B.transpose());
    const Eigen::MatrixXd kernel = lu.kernel();
    passive_.setZero();
    if constexpr (kPassive > 0) {
      for (int j = 0; j < kPassive; ++j) passive_.row(j) = kernel.col(j).normalized().transpose();
    }
    torque_of_ = (r_.B.transpose() * r_.B).inverse() * r_.B.transpose();
    Vector zero = Vector::Zero(), offsets, unused;
    View::swap_legs(r_.p, zero, zero, offsets, unused);
    swap_offsets_ = offsets;
  }

  [[nodiscard]] int nodes() const { return intervals_ + 1; }
  [[nodiscard]] int variables() const { return nodes() * kNodeVariables; }
  [[nodiscard]] int periodicity_row() const { return 2 * kDof * intervals_; }
  [[nodiscard]] int touchdown_row() const { return periodicity_row() + 2 * kDof; }
  [[nodiscard]] int node_row(int k) const { return touchdown_row() + kTouchdownRows + k * kNodeRows; }
  [[nodiscard]] int constraints_count() const { return node_row(nodes()); }
  [[nodiscard]] double h() const { return h_; }
  [[nodiscard]] double weight(int k) const { return (k == 0 || k == intervals_) ? h_ / 2 : h_; }
  [[nodiscard]] int mid_node() const { return intervals_ / 2; }
  [[nodiscard]] const std::vector<double>& solution() const { return solution_; }

  [[nodiscard]] static State state(const double* x, int k) {
    State s;
    for (int i = 0; i < kDof; ++i) {
      s.q(i) = x[k * kNodeVariables + i];
      s.qd(i) = x[k * kNodeVariables + kDof + i];
      s.qdd(i) = x[k * kNodeVariables + 2 * kDof + i];
    }
    return s;
  }
  static void set_state(std::vector<double>& x, int k, const State& s) {
    for (int i = 0; i < kDof; ++i) {
      x[static_cast<size_t>(k * kNodeVariables + i)] = s.q(i);
      x[static_cast<size_t>(k * kNodeVariables + kDof + i)] = s.qd(i);
      x[static_cast<size_t>(k * kNodeVariables + 2 * kDof + i)] = s.qdd(i);
    }
  }

  // Node k's rows at state s (their bounds: node_bounds).
  [[nodiscard]] Node node(const State& s) const {
    Node n;
    Vector tau;
    typename View::template Matrix<double> tau_q, tau_qd;
    inverse_dynamics_jacobians(r_.k, s.q, s.qd, s.qdd, tau, tau_q, tau_qd);
    Eigen::Matrix<double, kDof, kNodeVariables> tau_jacobian;
    tau_jacobian << tau_q, tau_qd, H(r_.k, s.q);
    n.u = torque_of_ * tau;
    const Eigen::Matrix<double, kMotors, kNodeVariables> u_jacobian = torque_of_ * tau_jacobian;
    int row = 0;
    if constexpr (kPassive > 0) {
      n.value.template segment<kPassive>(row) = passive_ * tau;
      n.jacobian.template middleRows<kPassive>(row) = passive_ * tau_jacobian;
      row += kPassive;
    }
    n.value.template segment<kMotors>(row) = n.u;
    n.jacobian.template middleRows<kMotors>(row) = u_jacobian;
    row += kMotors;
    n.reaction = ground_reaction(r_.k, s.q, s.qd, s.qdd);
    const Eigen::Matrix<double, 3, kNodeVariables> reaction_jacobian = ground_reaction_jacobian(r_.k, s.q, s.qd, s.qdd);
    const double mu = problem_.friction;
    n.value(row) = n.reaction(1);
    n.jacobian.row(row) = reaction_jacobian.row(1);
    n.value(row + 1) = mu * n.reaction(1) - n.reaction(0);
    n.jacobian.row(row + 1) = mu * reaction_jacobian.row(1) - reaction_jacobian.row(0);
    n.value(row + 2) = mu * n.reaction(1) + n.reaction(0);
    n.jacobian.row(row + 2) = mu * reaction_jacobian.row(1) + reaction_jacobian.row(0);
    row += 3;
    n.value(row) = contact_positions(r_.k, s.q)(1, View::swing_contact);
    n.jacobian.row(row).setZero();
    n.jacobian.row(row).template head<kDof>() = contact_jacobians(r_.k, s.q).row(2 * View::swing_contact + 1);
    row += 1;
    if constexpr (kLimits > 0) {
      n.value.template segment<kLimits>(row) = limits(r_.k, s.q);
      n.jacobian.template middleRows<kLimits>(row).setZero();
      n.jacobian.template block<kLimits, kDof>(row, 0) = limits_jacobian(r_.k, s.q);
    }
    n.cost = n.u.squaredNorm();
    n.cost_gradient = 2 * u_jacobian.transpose() * n.u;
    return n;
  }

  // The bounds of node k's rows.
  void node_bounds(int k, double* lower, double* upper) const {
    int row = 0;
    for (int j = 0; j < kPassive; ++j, ++row) lower[row] = upper[row] = 0;
    for (int j = 0; j < kMotors; ++j, ++row) lower[row] = -problem_.torque_limit, upper[row] = problem_.torque_limit;
    lower[row] = problem_.normal_force_min, upper[row++] = kInfinity;
    for (int j = 0; j < 2; ++j, ++row) lower[row] = 0, upper[row] = kInfinity;
    // the swing foot: on the floor at the step's ends (periodicity and touch-down hold it), above it between
    lower[row] = k == mid_node() ? problem_.swing_clearance : 0, upper[row++] = kInfinity;
    for (int j = 0; j < kLimits; ++j, ++row) lower[row] = 0, upper[row] = kInfinity;
  }

  // The swing foot's velocity J(q) q' and its derivative with respect to q: the contact
  // acceleration's q' block is 2 d(J q')/dq (J' q' is quadratic in q', J q'' free of it).
  struct SwingVelocity {
    Eigen::Vector2d value;
    Eigen::Matrix<double, 2, kDof> q, qd;
  };
  [[nodiscard]] SwingVelocity swing_velocity(const State& s) const {
    const auto J = contact_jacobians(r_.k, s.q);
    const auto A = contact_acceleration_jacobians(r_.k, s.q, s.qd, s.qdd);
    SwingVelocity v;
    v.qd = J.template middleRows<2>(2 * View::swing_contact);
    v.value = v.qd * s.qd;
    v.q = A.template block<2, kDof>(2 * View::swing_contact, kDof) / 2;
    return v;
  }

  // The inverse of the emitted leg swap (swap_legs: q_next(i) = swap_sign[i] q(swap_source[i]) + offset(i)):
  // the pose at touch-down that the swap turns into q_next.
  [[nodiscard]] Vector unswapped(const Vector& q_next) const {
    Vector out;
    for (int i = 0; i < kDof; ++i) out(View::swap_source[i]) = View::swap_sign[i] * (q_next(i) - swap_offsets_(i));
    return out;
  }

  [[nodiscard]] double objective(const double* x) const {
    double f = 0;
    for (int k = 0; k < nodes(); ++k) f += weight(k) * node(state(x, k)).cost;
    return f;
  }

  void constraints(const double* x, double* g) const {
    for (int k = 0; k < intervals_; ++k) {
      const State a = state(x, k), b = state(x, k + 1);
      const Vector velocity = b.qd - a.qd - h_ / 2 * (a.qdd + b.qdd), position = b.q - a.q - h_ * a.qd - h_ * h_ / 6 * (2 * a.qdd + b.qdd);
      for (int i = 0; i < kDof; ++i) {
        g[2 * kDof * k + i] = velocity(i);
        g[2 * kDof * k + kDof + i] = position(i);
      }
    }
    const State first = state(x, 0), last = state(x, intervals_);
    Vector q_next, qd_next;
    View::swap_legs(r_.p, last.q, last.qd, q_next, qd_next);
    for (int i = 0; i < kDof; ++i) {
      g[periodicity_row() + i] = first.q(i) - q_next(i);
      g[periodicity_row() + kDof + i] = first.qd(i) - qd_next(i);
    }
    const Eigen::Vector2d foot = contact_positions(r_.k, last.q).col(View::swing_contact);
    const SwingVelocity v = swing_velocity(last);
    g[touchdown_row() + 0] = foot(0) - problem_.step_length;
    g[touchdown_row() + 1] = foot(1);
    g[touchdown_row() + 2] = v.value(0);
    g[touchdown_row() + 3] = v.value(1);
    for (int k = 0; k < nodes(); ++k) {
      const Node n = node(state(x, k));
      std::copy(n.value.data(), n.value.data() + kNodeRows, g + node_row(k));
    }
  }

  void constraint_bounds(double* g_l, double* g_u) const {
    std::fill(g_l, g_l + node_row(0), 0.0);  // collocation, periodicity and touch-down: equalities
    std::fill(g_u, g_u + node_row(0), 0.0);
    for (int k = 0; k < nodes(); ++k) node_bounds(k, g_l + node_row(k), g_u + node_row(k));
  }

  // What row r constrains, e.g. "torque of knee_sw at node 12".
  [[nodiscard]] std::string describe(int row) const {
    const auto name = [](int i) { return std::string(View::coordinate_names[i]); };
    if (row < periodicity_row())
      return fmt::format("collocation of {} {} on interval {}", row % (2 * kDof) < kDof ? "q'" : "q", name(row % kDof), row / (2 * kDof));
    if (row < touchdown_row())
      return fmt::format("periodicity of {}{} with the legs swapped", row - periodicity_row() < kDof ? "" : "the rate of ",
                         name((row - periodicity_row()) % kDof));
    if (row < node_row(0)) {
      constexpr std::array<const char*, kTouchdownRows> what = {
          "touch-down: swing foot x = step_length", "touch-down: swing foot on the floor", "touch-down: swing foot velocity x = 0",
          "touch-down: swing foot velocity y = 0"};
      return what[static_cast<size_t>(row - touchdown_row())];
    }
    const int k = (row - node_row(0)) / kNodeRows;
    int r = (row - node_row(0)) % kNodeRows;
    std::string what;
    if (r < kPassive) {
      Eigen::Index i = 0;
      const double largest = passive_.row(r).cwiseAbs().maxCoeff(&i);  // a coordinate no motor turns: its row is a unit vector
      what = largest > 1 - 1e-12 ? "no force on " + name(static_cast<int>(i)) + " (no motor)"
                                 : fmt::format("the generalised force no motor gives, {}, = 0", r);
    } else if ((r -= kPassive) < kMotors) {
      what = "torque of " + name(View::actuated_coordinates[r]);
    } else if ((r -= kMotors) < 3) {
      constexpr std::array<const char*, 3> force = {"stance foot normal force", "stance foot friction cone (forward)",
                                                    "stance foot friction cone (backward)"};
      what = force[static_cast<size_t>(r)];
    } else if ((r -= 3) < 1) {
      what = "swing foot height";
    } else {
      what = std::string("limit ") + View::limit_names[r - 1];
    }
    return fmt::format("{} at node {}", what, k);
  }

  // ---- Ipopt::TNLP ------------------------------------------------------------------
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = variables();
    m = constraints_count();
    int count = 0;
    std::vector<double> zero(static_cast<size_t>(variables()), 0.0);
    jacobian_entries(zero.data(), [&](int, int, double) { ++count; });
    nnz_jac_g = count;
    nnz_h_lag = nodes() * kNodeVariables * (kNodeVariables + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index /*n*/, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index /*m*/, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    for (int k = 0; k < nodes(); ++k) {
      for (int i = 0; i < kDof; ++i) {
        const int at = k * kNodeVariables + i;
        x_l[at] = View::coordinate_is_angle[i] ? -std::numbers::pi : -kInfinity;
        x_u[at] = View::coordinate_is_angle[i] ? std::numbers::pi : kInfinity;
        x_l[at + kDof] = -problem_.rate_limit;
        x_u[at + kDof] = problem_.rate_limit;
        x_l[at + 2 * kDof] = -kInfinity;
        x_u[at + 2 * kDof] = kInfinity;
      }
    }
    constraint_bounds(g_l, g_u);
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool /*init_x*/, Ipopt::Number* x, bool init_z, Ipopt::Number* /*z_L*/, Ipopt::Number* /*z_U*/,
                          Ipopt::Index /*m*/, bool init_lambda, Ipopt::Number* /*lambda*/) override {
    if (init_z || init_lambda) return false;
    std::copy(initial_.begin(), initial_.begin() + n, x);
    return true;
  }

  bool eval_f(Ipopt::Index /*n*/, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number& f) override {
    f = objective(x);
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number* grad) override {
    std::fill(grad, grad + n, 0.0);
    for (int k = 0; k < nodes(); ++k) {
      const NodeVector gk = weight(k) * node(state(x, k)).cost_gradient;
      std::copy(gk.data(), gk.data() + kNodeVariables, grad + k * kNodeVariables);
    }
    return true;
  }

  bool eval_g(Ipopt::Index /*n*/, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Index /*m*/, Ipopt::Number* g) override {
    constraints(x, g);
    return true;
  }

  bool eval_jac_g(Ipopt::Index /*n*/, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Index /*m*/, Ipopt::Index /*nele_jac*/,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    int e = 0;
    if (values == nullptr) {
      std::vector<double> zero(static_cast<size_t>(variables()), 0.0);
      jacobian_entries(zero.data(), [&](int row, int column, double) {
        iRow[e] = row;
        jCol[e] = column;
        ++e;
      });
    } else {
      jacobian_entries(x, [&](int, int, double value) { values[e++] = value; });
    }
    return true;
  }

  bool eval_h(Ipopt::Index /*n*/, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number obj_factor, Ipopt::Index /*m*/,
              const Ipopt::Number* lambda, bool /*new_lambda*/, Ipopt::Index /*nele_hess*/, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override {
    int e = 0;
    for (int k = 0; k < nodes(); ++k) {
      NodeHessian block;
      if (values != nullptr) {
        NodeVector at;
        for (int j = 0; j < kNodeVariables; ++j) at(j) = x[k * kNodeVariables + j];
        for (int j = 0; j < kNodeVariables; ++j) {
          NodeVector up = at, down = at;
          const double delta = 1e-6 * std::max(1.0, std::abs(at(j)));
          up(j) += delta;
          down(j) -= delta;
          block.col(j) = (lagrangian_gradient(k, up, obj_factor, lambda) - lagrangian_gradient(k, down, obj_factor, lambda)) / (2 * delta);
        }
        block = (0.5 * (block + block.transpose())).eval();
      }
      for (int r = 0; r < kNodeVariables; ++r)
        for (int c = 0; c <= r; ++c, ++e) {
          if (values == nullptr) {
            iRow[e] = k * kNodeVariables + r;
            jCol[e] = k * kNodeVariables + c;
          } else {
            values[e] = block(r, c);
          }
        }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn /*status*/, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* /*z_L*/,
                         const Ipopt::Number* /*z_U*/, Ipopt::Index /*m*/, const Ipopt::Number* /*g*/, const Ipopt::Number* /*lambda*/,
                         Ipopt::Number /*obj_value*/, const Ipopt::IpoptData* /*ip_data*/,
                         Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    solution_.assign(x, x + n);
  }

 private:
  static constexpr double kInfinity = 2e19;  // IPOPT's default nlp_upper_bound_inf is 1e19

  [[nodiscard]] static State state(const NodeVector& v) {
    return {v.template segment<kDof>(0), v.template segment<kDof>(kDof), v.template segment<kDof>(2 * kDof)};
  }

  // Calls emit(row, column, value) for every structural non-zero, in one fixed order.
  template <class Emit>
  void jacobian_entries(const double* x, Emit&& emit) const {
    const auto column = [](int k, int j) { return k * kNodeVariables + j; };
    for (int k = 0; k < intervals_; ++k) {
      for (int i = 0; i < kDof; ++i) {
        const int rv = 2 * kDof * k + i, rp = 2 * kDof * k + kDof + i;
        emit(rv, column(k, kDof + i), -1.0);
        emit(rv, column(k + 1, kDof + i), 1.0);
        emit(rv, column(k, 2 * kDof + i), -h_ / 2);
        emit(rv, column(k + 1, 2 * kDof + i), -h_ / 2);
        emit(rp, column(k, i), -1.0);
        emit(rp, column(k + 1, i), 1.0);
        emit(rp, column(k, kDof + i), -h_);
        emit(rp, column(k, 2 * kDof + i), -h_ * h_ / 3);
        emit(rp, column(k + 1, 2 * kDof + i), -h_ * h_ / 6);
      }
    }
    for (int part = 0; part < 2; ++part)
      for (int i = 0; i < kDof; ++i) {
        const int row = periodicity_row() + part * kDof + i;
        emit(row, column(0, part * kDof + i), 1.0);
        emit(row, column(intervals_, part * kDof + View::swap_source[i]), -double(View::swap_sign[i]));
      }
    const State last = state(x, intervals_);
    const auto J = contact_jacobians(r_.k, last.q);
    const SwingVelocity v = swing_velocity(last);
    for (int a = 0; a < 2; ++a)
      for (int j = 0; j < kDof; ++j) emit(touchdown_row() + a, column(intervals_, j), J(2 * View::swing_contact + a, j));
    for (int a = 0; a < 2; ++a) {
      for (int j = 0; j < kDof; ++j) emit(touchdown_row() + 2 + a, column(intervals_, j), v.q(a, j));
      for (int j = 0; j < kDof; ++j) emit(touchdown_row() + 2 + a, column(intervals_, kDof + j), v.qd(a, j));
    }
    for (int k = 0; k < nodes(); ++k) {
      const Node n = node(state(x, k));
      for (int r = 0; r < kNodeRows; ++r)
        for (int j = 0; j < kNodeVariables; ++j) emit(node_row(k) + r, column(k, j), n.jacobian(r, j));
    }
  }

  // The gradient with respect to node k's variables of node k's part of the Lagrangian.
  [[nodiscard]] NodeVector lagrangian_gradient(int k, const NodeVector& v, double obj_factor, const double* lambda) const {
    const State s = state(v);
    const Node n = node(s);
    const Eigen::Map<const NodeRows> multipliers(lambda + node_row(k));
    NodeVector g = obj_factor * weight(k) * n.cost_gradient + n.jacobian.transpose() * multipliers;
    if (k == intervals_) {  // the touch-down rows: position (q) and velocity (q, q')
      const auto J = contact_jacobians(r_.k, s.q);
      const SwingVelocity sv = swing_velocity(s);
      const Eigen::Vector2d position(lambda[touchdown_row()], lambda[touchdown_row() + 1]),
          velocity(lambda[touchdown_row() + 2], lambda[touchdown_row() + 3]);
      g.template head<kDof>() += J.template middleRows<2>(2 * View::swing_contact).transpose() * position + sv.q.transpose() * velocity;
      g.template segment<kDof>(kDof) += sv.qd.transpose() * velocity;
    }
    return g;
  }

  Robot<View> r_;
  WalkProblem problem_;
  int intervals_;
  double h_;
  Eigen::Matrix<double, kPassive, kDof> passive_;
  Eigen::Matrix<double, kMotors, kDof> torque_of_;
  Vector swap_offsets_;
  std::vector<double> initial_, solution_;
};

}  // namespace biped
