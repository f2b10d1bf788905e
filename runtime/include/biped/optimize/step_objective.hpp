#pragma once
// The step's objective as a sum over its nodes, J = sum_k w_k c(z_k) (w_k the trapezoidal
// weights of transcription.hpp), with the node cost c and its gradient over the node's
// (q, q', q''), tau being the full_ss inverse dynamics of the node:
//   torque_squared:    c = |tau|^2 (N^2 m^2, the racks N^2): the least-effort walk;
//   cost_of_transport: c = sum_j pos(tau_j q'_j) / (m g L) + r |tau|^2: the first term's integral
//                      is the joints' positive mechanical work over the step per weight and
//                      step length, the dimensionless cost of transport;
//   zmp_margin:        c = (x / (l / 2))^2 + r_z |tau|^2, x the stance sole's centre of pressure
//                      ahead of its centre, l the sole length: the walk that keeps the centre of
//                      pressure nearest the middle of the sole (the widest margin to its edges,
//                      in the mean square: a smooth stand-in for the least margin), r_z =
//                      kZmpTorqueRegularisation choosing the least effort among such walks.
//                      In double support x^2 is sum over the soles of (M_sole / N)^2, each sole's
//                      moment about its centre over the whole normal force (x^2 when one carries all).
// pos(p) = (p + sqrt(p^2 + e^2)) / 2 is max(0, p) made smooth, as IPOPT's Newton steps need a
// twice-differentiable objective; it exceeds max(0, p) by at most e / 2, e = kPowerSmoothing.
// r = kTorqueRegularisation keeps the torques of joints that do no work from drifting. Measured
// on the bundled problem (from the least-effort step): e = 0.1 W or 0.5 W with r up to 1e-4 did
// not converge in 500 iterations; e = 1 W with r = 1e-5 did in 135 (cost of transport 0.0117),
// e = 2 W in 83 (0.0150), e = 5 W in 96 (0.0230).
#include <Eigen/Dense>

#include "biped/optimize/node_constraints.hpp"

namespace biped {

inline constexpr double kPowerSmoothing = 1.0;            // W
inline constexpr double kTorqueRegularisation = 1e-5;     // 1 / (N^2 m^2 s)
inline constexpr double kZmpTorqueRegularisation = 1e-4;  // 1 / (N^2 m^2)

using NodeGradient = Eigen::Matrix<double, Transcription::kNodeVariables, 1>;
// Over a node's variables: (q, q', q'') in single support, with the rear sole's force in double.
template <int Columns>
using CostGradient = Eigen::Matrix<double, Columns, 1>;

// As the problem file spells it.
const char* objective_name(Objective objective);
// What the cost measures, for a figure's axis.
const char* objective_description(Objective objective);

// max(0, p), smooth: (p + sqrt(p^2 + e^2)) / 2.
double smooth_positive(double power);

// cop_square: x^2 above, the centre of pressure's offset from the loaded sole's centre squared
// (m^2; zmp_margin only).
double node_cost(const ProblemSpec& problem, const StanceModel& model, const Q& qd, const Q& tau, double cop_square);
// d c / d (the node's variables) from tau's and cop_square's over the same (the node's constraints);
// q' is the node's columns kDof..2 kDof - 1. Instantiated for single (15) and double support (18).
template <int Columns>
CostGradient<Columns> node_cost_gradient(const ProblemSpec& problem, const StanceModel& model, const Q& qd, const Q& tau,
                                         const Eigen::Matrix<double, Transcription::kDof, Columns>& tau_jacobian,
                                         const Eigen::Matrix<double, 1, Columns>& cop_square_gradient);
// Single support: cop_square = x^2 of the stance sole.
NodeGradient node_cost_gradient(const ProblemSpec& problem, const StanceModel& model, const Q& qd, const Q& tau,
                                const TorqueJacobian& tau_jacobian, const CopOffset& cop);

}  // namespace biped
