#pragma once
// Section 4: the torso angle theta3(t) that puts the ZMP on its reference,
// with the lower body fixed. The ZMP equation at sample i, with the finite
// differences (23)-(24), is
//   r_i = M(q_i, q'_i, q''_i) - x_ref,i (F(q_i, q'_i, q''_i) + m0 g) = 0
// (M, F: moment and vertical force of the full_ss bodies; the stance foot
// adds its weight at x = 0). The paper marches it forward from a guessed start
// angle; solve_periodic_torso instead solves the periodic boundary-value
// problem theta3(0) = theta3(T), theta3'(0) = theta3'(T) by Newton on the
// whole step: the differences are taken cyclically, so the system is cyclic
// tridiagonal (solved in O(n), cyclic_tridiagonal.hpp); damped by halving the step. r comes
// from the generated zmp_split (the ZMP as a polynomial in the torso's sin,
// cos, rate and acceleration, coefficients per sample), so each evaluation and
// its derivatives cost a few flops.
#include <memory>
#include <optional>
#include <vector>

#include "biped/planning/lower_body.hpp"

namespace biped {

// No torso motion balances the step: the gait asks for more than the robot can do (exit 2).
class BalanceError : public bipedgen::InputError {
 public:
  explicit BalanceError(const std::string& message) : InputError(message) {}
};

struct TorsoBalanceProblem {
  const FullConstants* k;
  const std::vector<LowerBodySample>* lower_body;
  std::vector<double> zmp_ref;  // per sample
  double dt;
  double fixed_foot_weight;  // m0 g of the stance foot
};

struct TorsoTrajectory {
  std::vector<double> theta, rate, acceleration;  // per sample; the periodic solution adds t = T at the end
  std::vector<double> zmp;                        // the ZMP it achieves, per sample (periodic solution)
  double periodicity_residual = 0;                // |th(T) - th(0)| + T |th'(T) - th'(0)|
  int iterations = 0;
  bool diverged = false;  // (marching only)
  double diverged_at = 0;
};

TorsoTrajectory solve_periodic_torso(const TorsoBalanceProblem& p);

// The same, again and again: keeps its per-sample equations and Newton storage between
// solves, so a planner re-planning every step allocates nothing after the first.
class PeriodicTorsoSolver {
 public:
  PeriodicTorsoSolver();
  ~PeriodicTorsoSolver();
  PeriodicTorsoSolver(const PeriodicTorsoSolver&) = delete;
  PeriodicTorsoSolver& operator=(const PeriodicTorsoSolver&) = delete;
  void solve(const TorsoBalanceProblem& p, TorsoTrajectory& out);  // out's storage is reused too

 private:
  struct Storage;
  std::unique_ptr<Storage> storage_;
};
// The paper's procedure: start from theta3(0) = start, theta3'(0) = 0, march.
TorsoTrajectory march_torso(const TorsoBalanceProblem& p, double start);

}  // namespace biped
