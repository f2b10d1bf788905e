#pragma once
// The scripted gait's own constraints on the step (paper_constraints: true), which make
// `biped gait`'s motion one point of the optimiser's space (section 2, 3.2, 4 of the paper):
//   - the stance knee straight all step: its flexion's bounds are [0, 0] at every node (the
//     knee rows of node_constraints.hpp and double_support_constraints.hpp) and its rate is 0
//     here at the first and the last node: the flexion is a cubic spline with continuous
//     second derivative, zero at every node, which leaves it two degrees of freedom (an
//     oscillation growing from node to node); the two rates take them, so it is zero throughout
//     (the rate row at every node would repeat the same condition 39 times more);
//   - the rear knee's flexion alpha at lift-off (a bound of its knee row there);
//   - the whole ground reaction's centre of pressure on the paper's ZMP reference at every node
//     (zmp_reference.hpp on the step's own double-support time): M - x_ref N = 0, M and N the
//     whole reaction's moment about the stance sole's centre and its normal force, which do not
//     depend on how double support splits them between the soles.
// Not the ZMP at the last node: with the legs swapped it is the first node's (the same state by
// periodicity, the load all on the sole behind), and the row twice made IPOPT's multipliers
// diverge (measured: 21 iterations, stopped with the search direction too small).
// One row per node (the ZMP; the knee's rate alone at the last node, both at the first), over
// the node's (q, q', q''), from the emitted ground_reaction_jacobian.
#include <array>

#include "biped/optimize/node_constraints.hpp"

namespace biped {

enum PaperRow : int { zmp_on_reference, stance_knee_rate, kPaperRows };
extern const std::array<const char*, kPaperRows> kPaperRowNames;

struct PaperRows {
  Eigen::Matrix<double, kPaperRows, 1> value;
  Eigen::Matrix<double, kPaperRows, Transcription::kNodeVariables> jacobian;
};
PaperRows paper_rows(const StanceModel& m, const NodeState& s, double zmp_reference);
// Which of paper_rows node k has: from first_paper_row, paper_row_count of them.
int first_paper_row(const Transcription& t, int k);
int paper_row_count(const Transcription& t, int k);

// The paper's ZMP reference at node k (m, from the stance sole's centre).
double paper_zmp_reference(const ProblemSpec& p, const Transcription& t, int k);

}  // namespace biped
