#include "biped/mujoco/floating_inverse_dynamics.hpp"

#include "bipedgen/common/input_error.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <array>
#include <stdexcept>

#include "biped/mujoco/mujoco_calls.hpp"
#include "biped/mujoco/walker_mjcf.hpp"

namespace biped {
namespace {

constexpr int kNv = kWalkerJoints;
constexpr int kUnknownsMax = 6 + 2 + 2 * 3;  // motors, equalities, two sole wrenches
// Square in both phases (single support nv x nv, double support nv + 3 x nv + 3);
// fixed capacity so that a timestep allocates nothing.
using System = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kUnknownsMax, kUnknownsMax>;
using SystemVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kUnknownsMax, 1>;
using JointVector = Eigen::Matrix<double, kNv, 1>;

}  // namespace

namespace {
// checked before anything is allocated: a throwing constructor runs no destructor
const mjModel* walker_checked(const mjModel* m) {
  if (m->nv != kNv || mj_name2id(m, mjOBJ_BODY, "footL") < 0 || mj_name2id(m, mjOBJ_BODY, "footR") < 0)
    throw bipedgen::InternalError("FloatingInverseDynamics: the model is not the walker (nv != 11 or no feet)");
  return m;
}
}  // namespace

SoleContacts carrying_soles(bool double_support, bool left_stance, double kappa) {
  const bool front = !double_support || kappa > 0, rear = double_support && kappa < 1;  // the left sole is the front one when it stands
  return {left_stance ? front : rear, left_stance ? rear : front, !left_stance, 1 - kappa};
}

FloatingInverseDynamics::FloatingInverseDynamics(const mjModel* m, double R) : m_(walker_checked(m)), d_(make_data(m)), R_(R) {
  foot_[0] = mj_name2id(m, mjOBJ_BODY, "footL");
  foot_[1] = mj_name2id(m, mjOBJ_BODY, "footR");
}

InverseDynamicsSolution FloatingInverseDynamics::solve(std::span<const double> qpos, std::span<const double> qvel, const WalkerVector& qacc,
                                                       const SoleContacts& soles) {
  if (qpos.size() != static_cast<size_t>(kNv) || qvel.size() != static_cast<size_t>(kNv))
    throw bipedgen::InternalError("FloatingInverseDynamics: qpos and qvel need 11 entries each");
  for (int j = 0; j < kNv; ++j) d_->qpos[j] = qpos[static_cast<size_t>(j)], d_->qvel[j] = qvel[static_cast<size_t>(j)];
  Eigen::Matrix<double, kNv, kNv, Eigen::RowMajor> M;
  JointVector bias;
  mass_and_bias(m_, d_.get(), {M.data(), static_cast<size_t>(kNv) * kNv}, {bias.data(), kNv});
  const std::array<bool, 2> on_ground = {soles.left, soles.right};
  const bool both = soles.left && soles.right;
  const int n = 6 + 2 + 3 * (int(soles.left) + int(soles.right)), rows = kNv + (both ? 3 : 0);
  System B = System::Zero(rows, n);
  SystemVector rhs = SystemVector::Zero(rows);
  rhs.head(kNv) = M * Eigen::Map<const JointVector>(qacc.data()) + bias;
  int column = 0;
  for (int j : kWalkerActuated) B(j, column++) = 1;
  for (const auto& [rack, level] : {std::pair{rackL, levelL}, std::pair{rackR, levelR}}) {  // rack - R level = R beta
    B(rack, column) = 1;
    B(level, column++) = -R_;
  }
  std::array<int, 2> first_wrench_column = {-1, -1};
  for (int side = 0; side < 2; ++side) {
    if (!on_ground[side]) continue;
    const int body = foot_[static_cast<size_t>(side)];
    const std::array<double, 3> centre = sole_centre(d_.get(), body, R_);
    Eigen::Matrix<double, 3, kNv, Eigen::RowMajor> jacp, jacr;
    mj_jac(m_, d_.get(), jacp.data(), jacr.data(), centre.data(), body);
    first_wrench_column[side] = column;
    B.block<kNv, 1>(0, column++) = jacp.row(0).transpose();  // Fx
    B.block<kNv, 1>(0, column++) = jacp.row(2).transpose();  // Fz
    B.block<kNv, 1>(0, column++) = jacr.row(1).transpose();  // My
  }
  if (both) {
    const int L = first_wrench_column[0], R = first_wrench_column[1];
    B(kNv, L + 2) = 1;      // My left = 0
    B(kNv + 1, R + 2) = 1;  // My right = 0
    const int rear = soles.left_is_rear ? L : R, front = soles.left_is_rear ? R : L;
    B(kNv + 2, rear) = 1 - soles.rear_share;  // Fx_rear = share (Fx_rear + Fx_front)
    B(kNv + 2, front) = -soles.rear_share;
  }
  const SystemVector u = B.partialPivLu().solve(rhs);
  InverseDynamicsSolution out{u.head<6>(), {}, {}, u.segment<2>(6)};
  const std::array<SoleWrench*, 2> wrench = {&out.left, &out.right};
  for (size_t side = 0; side < 2; ++side)
    if (first_wrench_column[side] >= 0) {
      const int c = first_wrench_column[side];
      *wrench[side] = {u(c), u(c + 1), u(c + 2)};
    }
  return out;
}

}  // namespace biped
