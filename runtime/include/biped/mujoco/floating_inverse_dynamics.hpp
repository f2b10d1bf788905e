#pragma once
// Floating-base inverse dynamics of the MuJoCo walker in MuJoCo's own model:
//   M qacc + bias = S^T tau + J_eq^T lambda + sum_feet J_foot^T f_foot
// for the six actuator forces tau (hips, knees, gears; kWalkerActuated), the two rolling
// equality forces lambda and, per sole on the ground, a wrench
// f = (Fx, Fz, My) at the sole centre. In single support this is square.
// In double support three conditions close it: each sole's centre of
// pressure at its centre (My = 0, which leaves the vertical split to the
// motion: kappa (19) of its ZMP, while that lies between the sole centres) and
// the rear sole's share of the horizontal force. (The caller leaves a sole out
// when the ZMP is beyond the other one: it would have to pull on the floor.)
#include <Eigen/Core>

#include <array>
#include <span>

#include "biped/mujoco/mujoco_calls.hpp"
#include "biped/mujoco/walker_pose.hpp"

struct mjModel_;
struct mjData_;

namespace biped {

struct SoleContacts {
  bool left = false, right = false;  // soles carrying
  bool left_is_rear = false;
  double rear_share = 0;  // of the horizontal force, double support only
};

struct SoleWrench {
  double fx = 0, fz = 0, my = 0;  // on the sole from the floor, at its centre, world axes
};

struct InverseDynamicsSolution {
  Eigen::Matrix<double, 6, 1> tau;  // kWalkerActuated order
  SoleWrench left, right;           // zero for a sole off the floor
  Eigen::Vector2d equality;         // rolling-equality forces, left and right
};

// Which soles carry, and the rear one's share of the horizontal force. In double support by
// kappa of the commanded motion (motion_kappa in joint_torques.hpp, as the generated controller
// splits it): a sole that would have to pull on the floor (kappa clamped to 0 or 1) carries nothing.
SoleContacts carrying_soles(bool double_support, bool left_stance, double kappa);

class FloatingInverseDynamics {
 public:
  FloatingInverseDynamics(const mjModel_* model, double R);

  // qpos, qvel: MuJoCo's state (nq = nv = 11 entries each)
  [[nodiscard]] InverseDynamicsSolution solve(std::span<const double> qpos, std::span<const double> qvel, const WalkerVector& qacc,
                                              const SoleContacts& soles);

 private:
  const mjModel_* m_;
  DataHandle d_;
  double R_;
  std::array<int, 2> foot_{};
};

}  // namespace biped
