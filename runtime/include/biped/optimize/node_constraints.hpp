#pragma once
// The path constraints of single support at one node, with their Jacobian
// with respect to the node's (q, q', q''), from the generated full_ss model's
// emitted derivatives (inverse_dynamics_jacobians, ground_reaction_jacobian,
// soleR_jacobian). Every row is written so that it is smooth and holds as
// lower <= row <= upper.
#include <Eigen/Dense>
#include <array>

#include "biped/optimize/problem_spec.hpp"
#include "biped/optimize/transcription.hpp"

namespace biped {

// The robot as the constraints need it: the generated constants and what the
// model leaves out (the fixed stance foot's weight).
struct StanceModel {
  FullConstants k{};
  double foot_weight = 0;  // m0 g, N, carried by the stance sole at its centre (the origin)
  double R = 0, beta = 0;
  double weight = 0;  // m g of the whole robot (both legs), N
};
StanceModel stance_model_of(const ParameterSet& robot);

enum NodeRow : int {
  torque_d1L,  // ... torque_th2R: rows 0..4, the inverse dynamics
  normal_force = 5,
  cop_rear,           // moment - x_rear N >= 0: the centre of pressure ahead of the rear margin
  cop_front,          // x_front N - moment >= 0
  friction_forward,   // mu N - Fx >= 0
  friction_backward,  // mu N + Fx >= 0
  swing_height,
  stance_knee,  // flexion beta + d1/R - th2 >= 0
  swing_knee,
  kNodeRows
};
// Names of the rows, for messages.
extern const std::array<const char*, kNodeRows> kNodeRowNames;

using TorqueJacobian = Eigen::Matrix<double, Transcription::kDof, Transcription::kNodeVariables>;

// The full_ss inverse dynamics at a node and its Jacobian over (q, q', q'') (d tau / d q'' = H).
struct NodeTorque {
  Q tau;
  TorqueJacobian jacobian;
};
NodeTorque node_torque(const FullConstants& k, const NodeState& s);

// The stance sole's centre of pressure ahead of the sole's centre, x = moment / normal force (m),
// and its gradient over the node's (q, q', q'').
struct CopOffset {
  double x = 0;
  Eigen::Matrix<double, 1, Transcription::kNodeVariables> gradient = Eigen::Matrix<double, 1, Transcription::kNodeVariables>::Zero();
};
CopOffset stance_cop_offset(const StanceModel& m, const NodeState& s);
// x alone, without its gradient: for the objective's value and the solved step's report.
double stance_cop_x(const StanceModel& m, const NodeState& s);

// Knee flexion beta + d1/R - th2 of the stance (L) and the other (R) leg, each >= 0 on the
// walk, and its Jacobian over q (constant).
struct KneeFlexion {
  Eigen::Vector2d value;
  Eigen::Matrix<double, 2, Transcription::kDof> jacobian;
};
KneeFlexion knee_flexion(const StanceModel& m, const Q& q);

struct NodeConstraints {
  Eigen::Matrix<double, kNodeRows, 1> value;
  Eigen::Matrix<double, kNodeRows, Transcription::kNodeVariables> jacobian;
  Q tau;
  TorqueJacobian tau_jacobian;
  CopOffset cop;
};

NodeConstraints node_constraints(const StanceModel& m, const ProblemSpec& p, const NodeState& s);

struct Bounds {
  Eigen::Matrix<double, kNodeRows, 1> lower, upper;
};
// Node k's bounds (a single-support node): the swing height is free at lift-off and touch-down
// (their rows fix it), >= the clearance inside the window (centred in single support), >= 0 elsewhere.
Bounds node_bounds(const ProblemSpec& p, int k, const Transcription& t);

// IPOPT's infinity.
inline constexpr double kInfinity = 1e19;

}  // namespace biped
