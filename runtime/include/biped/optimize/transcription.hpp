#pragma once
// The direct transcription of one step: the decision variables are the joint
// state z_k = (q, q', q'') at nodes k = 0..N, and q'' is piecewise linear in
// time between nodes. Then q' and q are its exact integrals (q a cubic spline),
// so the "collocation" constraints are linear and exact:
//   q'_{k+1} = q'_k + h/2 (q''_k + q''_{k+1}),
//   q_{k+1}  = q_k + h q'_k + h^2/6 (2 q''_k + q''_{k+1}),
// and q, q', q'' are continuous. Why this and not Hermite-Simpson: the robot is
// fully actuated in single support, so the dynamics is an algebraic map
// (torques = inverse dynamics of the motion) and there is no ODE defect to
// approximate; only the kinematic chain q -> q' -> q'' needs integrating,
// which this does exactly. Path constraints are imposed at the nodes.
// A step that starts in double support has its first D intervals there (nodes 0..D, node D the
// lift-off); each of those nodes has three more variables, the floor's force on the rear sole
// (double_support_constraints.hpp), after all the nodes' joint states.
// With a free double-support fraction the double-support time T_ds is the last variable: double
// support's D intervals are T_ds / D long, single support's (T - T_ds) / (N - D), so the
// collocation rows and the quadrature weights depend on it (StepTiming); the nodes stay D and N - D.
#include <algorithm>
#include <vector>

#include "biped/optimize/problem_spec.hpp"
#include "biped/planning/state.hpp"

namespace biped {

// The intervals' lengths at one point of the NLP, and their derivatives with respect to the
// double-support time (0 when the fraction is fixed).
struct StepTiming {
  int lift_off = 0, intervals = 0;
  double h_ds = 0, h_ss = 0, dh_ds = 0, dh_ss = 0;
  [[nodiscard]] double h(int interval) const { return interval < lift_off ? h_ds : h_ss; }
  [[nodiscard]] double dh(int interval) const { return interval < lift_off ? dh_ds : dh_ss; }
  // Node k's time from the step's start.
  [[nodiscard]] double time(int k) const { return std::min(k, lift_off) * h_ds + std::max(0, k - lift_off) * h_ss; }
  // The trapezoidal quadrature weight of node k, and its derivative.
  [[nodiscard]] double weight(int k) const { return ((k > 0 ? h(k - 1) : 0) + (k < intervals ? h(k) : 0)) / 2; }
  [[nodiscard]] double weight_derivative(int k) const { return ((k > 0 ? dh(k - 1) : 0) + (k < intervals ? dh(k) : 0)) / 2; }
};

class Transcription {
 public:
  static constexpr int kDof = 5;
  static constexpr int kNodeVariables = 3 * kDof;  // q, q', q''
  static constexpr int kForceVariables = 3;        // Fx, Fy, M on the rear sole, double support

  Transcription(int intervals, double period, int double_support_intervals = 0, bool free_double_support = false)
      : intervals_(intervals), double_support_(double_support_intervals), free_(free_double_support), h_(period / intervals) {}
  explicit Transcription(const ProblemSpec& p)
      : Transcription(p.nodes, p.step_period(), p.double_support_intervals(), p.double_support_free()) {}
  [[nodiscard]] int intervals() const { return intervals_; }
  [[nodiscard]] int nodes() const { return intervals_ + 1; }
  // The even spacing T / N: with a free double-support time only the start's; a point's own is timing(x).
  [[nodiscard]] double h() const { return h_; }
  // The node where single support starts (0 when there is no double support).
  [[nodiscard]] int lift_off() const { return double_support_; }
  [[nodiscard]] int double_support_nodes() const { return double_support_ > 0 ? double_support_ + 1 : 0; }
  [[nodiscard]] bool double_support(int k) const { return k < double_support_nodes(); }
  [[nodiscard]] int variables() const { return nodes() * kNodeVariables + double_support_nodes() * kForceVariables + (free_ ? 1 : 0); }
  [[nodiscard]] bool free_double_support() const { return free_; }
  // Index of the double-support time (free fraction only).
  [[nodiscard]] int double_support_time() const { return nodes() * kNodeVariables + double_support_nodes() * kForceVariables; }
  // The intervals at x: evenly spaced (h()) unless the double-support time is free.
  [[nodiscard]] StepTiming timing(const double* x) const {
    if (!free_) return {double_support_, intervals_, h_, h_, 0, 0};
    const double T = h_ * intervals_, t_ds = x[double_support_time()];
    const int ss = intervals_ - double_support_;
    return {double_support_, intervals_, t_ds / double_support_, (T - t_ds) / ss, 1.0 / double_support_, -1.0 / ss};
  }
  // Index of the rear sole's force component a (Fx, Fy, M) at double-support node k.
  [[nodiscard]] int force(int k, int a) const { return nodes() * kNodeVariables + k * kForceVariables + a; }
  // Index of node k's q_i, q'_i, q''_i.
  [[nodiscard]] static int q(int k, int i) { return k * kNodeVariables + i; }
  [[nodiscard]] static int qd(int k, int i) { return k * kNodeVariables + kDof + i; }
  [[nodiscard]] static int qdd(int k, int i) { return k * kNodeVariables + 2 * kDof + i; }
  // The trapezoidal quadrature weight of node k at even spacing (for integrals over the step; timing(x).weight(k) in general).
  [[nodiscard]] double weight(int k) const { return (k == 0 || k == intervals_) ? h_ / 2 : h_; }

 private:
  int intervals_, double_support_;
  bool free_;
  double h_;
};

// The node state from the decision vector.
struct NodeState {
  Q q, qd, qdd;
};
// A point of the NLP: the variables, and the bound and constraint multipliers when known
// (IPOPT's solution; a warm start with them skips the barrier's restart).
struct NlpPoint {
  std::vector<double> x, z_L, z_U, lambda;
  [[nodiscard]] bool has_multipliers() const { return !lambda.empty(); }
};

// Node k's (q, q', q'') written into the decision vector: node_state's inverse.
inline void set_node_state(std::vector<double>& x, int k, const NodeState& s) {
  for (int i = 0; i < Transcription::kDof; ++i) {
    x[static_cast<size_t>(Transcription::q(k, i))] = s.q(i);
    x[static_cast<size_t>(Transcription::qd(k, i))] = s.qd(i);
    x[static_cast<size_t>(Transcription::qdd(k, i))] = s.qdd(i);
  }
}

inline NodeState node_state(const double* x, int k) {
  NodeState s;
  for (int i = 0; i < Transcription::kDof; ++i) {
    s.q(i) = x[Transcription::q(k, i)];
    s.qd(i) = x[Transcription::qd(k, i)];
    s.qdd(i) = x[Transcription::qdd(k, i)];
  }
  return s;
}

}  // namespace biped
