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
#include <vector>

#include "biped/planning/state.hpp"

namespace biped {

class Transcription {
 public:
  static constexpr int kDof = 5;
  static constexpr int kNodeVariables = 3 * kDof;  // q, q', q''

  Transcription(int intervals, double period) : intervals_(intervals), h_(period / intervals) {}
  [[nodiscard]] int intervals() const { return intervals_; }
  [[nodiscard]] int nodes() const { return intervals_ + 1; }
  [[nodiscard]] double h() const { return h_; }
  [[nodiscard]] int variables() const { return nodes() * kNodeVariables; }
  // Index of node k's q_i, q'_i, q''_i.
  [[nodiscard]] static int q(int k, int i) { return k * kNodeVariables + i; }
  [[nodiscard]] static int qd(int k, int i) { return k * kNodeVariables + kDof + i; }
  [[nodiscard]] static int qdd(int k, int i) { return k * kNodeVariables + 2 * kDof + i; }
  // The trapezoidal quadrature weight of node k (for integrals over the step).
  [[nodiscard]] double weight(int k) const { return (k == 0 || k == intervals_) ? h_ / 2 : h_; }

 private:
  int intervals_;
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
