#pragma once
// Solves one step's NLP (gait_nlp.hpp) with IPOPT and measures the result.
// IPOPT's own output goes to a log file, never to stdout.
#include <array>
#include <string>
#include <vector>

#include "biped/optimize/ipopt_solve.hpp"
#include "biped/optimize/node_constraints.hpp"

namespace biped {

struct OptimisedGait {
  ProblemSpec problem;
  std::vector<double> time;
  std::vector<NodeState> nodes;
  std::vector<Q> tau;                       // full_ss inverse dynamics at each node
  std::vector<double> cop;                  // the whole ground reaction's centre of pressure (m, from the stance sole's centre)
  std::vector<double> zmp_reference;        // the paper's with paper_constraints, else cop (the optimiser has no other)
  std::vector<double> front_share;          // of the normal force on the front (stance) sole: 1 in single support
  std::vector<Eigen::Vector3d> rear_force;  // Fx, Fy, M about its centre on the rear sole, at the double-support nodes
  std::vector<Eigen::Vector2d> swing_sole;
  int lift_off = 0;                // the first single-support node (0: no double support)
  double double_support_time = 0;  // s, from touch-down to lift-off (the optimiser's with a free fraction)
  double cost = 0;                 // the objective (step_objective.hpp) at the optimum
  double cost_of_transport = 0;    // positive mechanical work / (weight * step length)
  std::array<double, 5> torque_peak{};
  double cop_margin_min = 0;  // m, least distance of a loaded sole's centre of pressure to its edge
  double max_constraint_violation = 0;
  double solve_time_s = 0;
  int iterations = 0;
  NlpPoint solution;  // the NLP's variables (q, q', q'' per node) and multipliers: a neighbour's warm start
};

// From the cold-start guess (initial_guess.hpp), or from `start_point` when given (with its
// multipliers, if it has them: IPOPT's warm start). With no start and an objective other than
// torque_squared, the least-effort step is solved first (its log beside log_file, named
// *_least_effort.log) and the objective from there; solve_time_s and iterations count both.
// An empty log_file: IPOPT writes no log.
OptimisedGait optimise_gait(const ParameterSet& robot, const ProblemSpec& problem, const std::string& log_file,
                            const NlpPoint& start_point = {}, KktOrdering ordering = KktOrdering::amd);

// A start for `problem` from a gait solved at another speed with the same nodes and step length:
// the same path in the new time, q' and q'' scaled by the ratio of the speeds and its square; the
// neighbour's multipliers as they are.
NlpPoint warm_start(const OptimisedGait& neighbour, const ProblemSpec& problem);

}  // namespace biped
