#pragma once
// The path constraints of double support at one node, on the closed chain: the step starts
// with both soles flat on the floor, the front (left, the stance frame's origin) and the rear
// (right, soleR) that lifts off when double support ends. The floor's force on the rear sole,
// f = (Fx, Fy, M about the sole's centre), is three more variables of the node: the split of
// the ground reaction between the feet. The dynamics is exact: tau = ID(q, q', q'') - J^T (Fx, Fy),
// J = d soleR / dq; the moment M does no work on the model's coordinates (the feet do not
// rotate), it places the rear sole's centre of pressure. The front sole carries the rest.
// The rear sole is held on the floor by one row pair per node, at the acceleration level where
// the dynamics needs it, with Baumgarte's feedback on its velocity and its miss e = soleR - (-L, 0):
//   e'' + 2 w e' + w^2 e = 0,   w = kSoleStabilisation / h.
// With the joint accelerations piecewise linear, e'' = 0 alone at the nodes let the sole creep
// off the floor between them (measured on the bundled problem with 20 % double support: 1.7 mm
// by lift-off, 0.74 mm with twice the nodes); w h = 1 holds it within 0.03 mm (w h = 0.25: 0.14 mm,
// 2: 0.017 mm, 4: 0.065 mm). Holding e, e' and e'' all at every node would leave the chain one
// degree of freedom per interval instead of three.
// Jacobians over the node's (q, q', q'', Fx, Fy, M), from the emitted derivatives
// (inverse_dynamics_jacobians, ground_reaction_jacobian, soleR_velocity_jacobian, also for J's
// derivative, soleR_acceleration_jacobian).
#include <Eigen/Dense>
#include <array>

#include "biped/optimize/node_constraints.hpp"

namespace biped {

inline constexpr double kSoleStabilisation = 1.0;  // w h
inline constexpr int kDoubleSupportColumns = Transcription::kNodeVariables + Transcription::kForceVariables;

enum DoubleSupportRow : int {
  ds_torque_d1L,  // ... rows 0..4, the closed chain's inverse dynamics
  front_normal_force = 5,
  front_cop_rear,  // front sole: moment - x_rear N >= 0
  front_cop_front,
  front_friction_forward,
  front_friction_backward,
  rear_cop_rear,  // rear sole, its normal force Fy >= 0 a bound of its variable
  rear_cop_front,
  rear_friction_forward,
  rear_friction_backward,
  rear_sole_held_x,  // e'' + 2 w e' + w^2 e = 0
  rear_sole_held_y,
  ds_stance_knee,
  ds_swing_knee,
  kDoubleSupportRows
};
extern const std::array<const char*, kDoubleSupportRows> kDoubleSupportRowNames;

using DoubleSupportGradient = Eigen::Matrix<double, 1, kDoubleSupportColumns>;

// The node's variables: the joint state and the rear sole's force.
struct DoubleSupportState {
  NodeState s;
  Eigen::Vector3d rear_force = Eigen::Vector3d::Zero();  // Fx, Fy, M about the rear sole's centre
  double stabilisation = 0;                              // w, 1/s
};

// The front sole's reaction, its own foot's weight aside: (Fx, Fy, M about its centre). Zero at
// touch-down, where the load has all been on the rear sole (the load-transfer rows).
struct FrontLoad {
  Eigen::Vector3d value;
  Eigen::Matrix<double, 3, kDoubleSupportColumns> jacobian;
};

struct DoubleSupportConstraints {
  Eigen::Matrix<double, kDoubleSupportRows, 1> value;
  Eigen::Matrix<double, kDoubleSupportRows, kDoubleSupportColumns> jacobian;
  Q tau;
  Eigen::Matrix<double, Transcription::kDof, kDoubleSupportColumns> tau_jacobian;
  FrontLoad front;
  // sum over the soles of (moment about its centre / total normal force)^2, and its gradient:
  // the zmp_margin objective's term (in single support (M / N)^2).
  double cop_square = 0;
  DoubleSupportGradient cop_square_gradient;
};

DoubleSupportConstraints double_support_constraints(const StanceModel& m, const ProblemSpec& p, const DoubleSupportState& x);

// The node's values without derivatives, for the objective's value and the solved step's report:
// the closed chain's torques, the front sole's reaction (Fx, normal force with its foot's weight,
// moment about its centre) and cop_square.
struct DoubleSupportValues {
  Q tau;
  Eigen::Vector3d front;
  double cop_square = 0;
};
DoubleSupportValues double_support_values(const StanceModel& m, const DoubleSupportState& x);

struct DoubleSupportBounds {
  Eigen::Matrix<double, kDoubleSupportRows, 1> lower, upper;
};
// Node k's bounds (a double-support node); with paper_constraints the stance knee straight and,
// at lift-off, the rear knee's flexion alpha.
DoubleSupportBounds double_support_bounds(const ProblemSpec& p, int k, const Transcription& t);

}  // namespace biped
