#pragma once
// Floating-base inverse dynamics of the MuJoCo walker in MuJoCo's own model:
//   M qacc + bias = B f + J_eq^T lambda + sum_soles J_sole^T w_sole
// (B = FloatingWalker::generalized_forces' matrix) for the generalized forces f on the
// actuated coordinates and the ties and, per sole on the ground, a wrench w = (Fx, Fz, My) at
// the sole's point, with qacc = W q'' on the rolling equalities' tangent space (W the walker's
// map). The equality forces J_eq^T lambda are what W^T annihilates: the problem is solved in
// the walker's coordinates, W^T (M W q'' + bias) = S f + (J_sole W)^T w (S the selection).
// In single support it is square. In double support three conditions close it: each sole's
// centre of pressure at its centre (My = 0, which leaves the vertical split to the motion:
// kappa (19) of its ZMP, while that lies between the sole centres) and the rear sole's share
// of the horizontal force. (The caller leaves a sole out when the ZMP is beyond the other
// one: it would have to pull on the floor.)
#include <Eigen/Core>

#include <array>
#include <span>

#include "biped/mujoco/floating_walker.hpp"
#include "biped/mujoco/mujoco_calls.hpp"

namespace biped {

struct SoleContacts {
  bool left = false, right = false;  // soles carrying
  bool left_is_rear = false;
  double rear_share = 0;  // of the horizontal force, double support only
};

struct SoleWrench {
  double fx = 0, fz = 0, my = 0;  // on the sole from the floor, at its point, world axes
};

struct InverseDynamicsSolution {
  WalkerForces tau;        // the emitted actuation's order, then the ties'
  SoleWrench left, right;  // zero for a sole off the floor
};

// Which soles carry, and the rear one's share of the horizontal force. In double support by
// kappa of the commanded motion (motion_kappa in joint_torques.hpp, as the generated controller
// splits it): a sole that would have to pull on the floor (kappa clamped to 0 or 1) carries nothing.
SoleContacts carrying_soles(bool double_support, bool left_stance, double kappa);

class FloatingInverseDynamics {
 public:
  explicit FloatingInverseDynamics(const FloatingWalker& walker);

  // qpos, qvel: MuJoCo's state (Floating::qpos entries each); qdd: the walker's accelerations
  [[nodiscard]] InverseDynamicsSolution solve(std::span<const double> qpos, std::span<const double> qvel, const WalkerQ& qdd,
                                              const SoleContacts& soles);

 private:
  const FloatingWalker& walker_;
  DataHandle d_;
};

}  // namespace biped
