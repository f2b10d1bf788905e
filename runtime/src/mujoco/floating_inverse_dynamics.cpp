#include "biped/mujoco/floating_inverse_dynamics.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <array>

#include "biped/mujoco/walker_pose.hpp"
#include "bipedgen/common/input_error.hpp"

namespace biped {
namespace {

constexpr int kNv = Floating::qpos, kDof = kWalkerDof, kTau = Floating::actuated + kTies;
constexpr int kUnknownsMax = kTau + 2 * 3;  // the generalized forces, two sole wrenches
// Square in both phases (single support dof x dof, double support dof + 3 x dof + 3);
// fixed capacity so that a timestep allocates nothing.
using System = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kUnknownsMax, kUnknownsMax>;
using SystemVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kUnknownsMax, 1>;
using MjMatrix = Eigen::Matrix<double, kNv, kNv, Eigen::RowMajor>;
static_assert(kTau + 3 == kDof, "single support is square: the base's three rows meet one sole wrench");

}  // namespace

SoleContacts carrying_soles(bool double_support, bool left_stance, double kappa) {
  const bool front = !double_support || kappa > 0, rear = double_support && kappa < 1;  // the left sole is the front one when it stands
  return {left_stance ? front : rear, left_stance ? rear : front, !left_stance, 1 - kappa};
}

FloatingInverseDynamics::FloatingInverseDynamics(const FloatingWalker& walker) : walker_(walker), d_(make_data(walker.model())) {}

InverseDynamicsSolution FloatingInverseDynamics::solve(std::span<const double> qpos, std::span<const double> qvel, const WalkerQ& qdd,
                                                       const SoleContacts& soles) {
  if (qpos.size() != static_cast<size_t>(kNv) || qvel.size() != static_cast<size_t>(kNv))
    throw bipedgen::InternalError("FloatingInverseDynamics: qpos and qvel need one entry per MuJoCo dof of the walker");
  const mjModel* m = walker_.model();
  mjData* d = d_.get();
  for (int j = 0; j < kNv; ++j) d->qpos[j] = qpos[static_cast<size_t>(j)], d->qvel[j] = qvel[static_cast<size_t>(j)];
  MjMatrix M;
  QposVector bias;
  mass_and_bias(m, d, {M.data(), static_cast<size_t>(kNv) * kNv}, {bias.data(), kNv});
  const WalkerMap& A = walker_.map();
  const std::array<bool, 2> on_ground = {soles.left, soles.right};
  const bool both = soles.left && soles.right;
  const int n = kTau + 3 * (int(soles.left) + int(soles.right)), rows = kDof + (both ? 3 : 0);
  System B = System::Zero(rows, n);
  SystemVector rhs = SystemVector::Zero(rows);
  rhs.head(kDof) = A.transpose() * (M * walker_.qacc(qdd) + bias);
  B.block(0, 0, kDof, kTau) = FloatingWalker::selection();
  int column = kTau;
  std::array<int, 2> first_wrench_column = {-1, -1};
  for (int side = 0; side < 2; ++side) {
    if (!on_ground[static_cast<size_t>(side)]) continue;
    const int body = m->geom_bodyid[walker_.contact_geom(side)];
    const Eigen::Vector2d point = walker_.contact_point(d, side);
    const std::array<mjtNum, 3> at = {point.x(), 0, point.y()};
    Eigen::Matrix<double, 3, kNv, Eigen::RowMajor> jacp, jacr;
    mj_jac(m, d, jacp.data(), jacr.data(), at.data(), body);
    first_wrench_column[static_cast<size_t>(side)] = column;
    B.block<kDof, 1>(0, column++) = (jacp.row(0) * A).transpose();  // Fx
    B.block<kDof, 1>(0, column++) = (jacp.row(2) * A).transpose();  // Fz
    B.block<kDof, 1>(0, column++) = (jacr.row(1) * A).transpose();  // My
  }
  if (both) {
    const int L = first_wrench_column[0], R = first_wrench_column[1];
    B(kDof, L + 2) = 1;      // My left = 0
    B(kDof + 1, R + 2) = 1;  // My right = 0
    const int rear = soles.left_is_rear ? L : R, front = soles.left_is_rear ? R : L;
    B(kDof + 2, rear) = 1 - soles.rear_share;  // Fx_rear = share (Fx_rear + Fx_front)
    B(kDof + 2, front) = -soles.rear_share;
  }
  const SystemVector u = B.partialPivLu().solve(rhs);
  InverseDynamicsSolution out{u.head<kTau>(), {}, {}};
  const std::array<SoleWrench*, 2> wrench = {&out.left, &out.right};
  for (size_t side = 0; side < 2; ++side)
    if (first_wrench_column[side] >= 0) {
      const int c = first_wrench_column[side];
      *wrench[side] = {u(c), u(c + 1), u(c + 2)};
    }
  return out;
}

}  // namespace biped
