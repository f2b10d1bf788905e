#include "biped/floating_inverse_dynamics.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <vector>

namespace biped {

FloatingInverseDynamics::FloatingInverseDynamics(const mjModel* m, double R) : m_(m), d_(mj_makeData(m)), R_(R) {
  foot_[0] = mj_name2id(m, mjOBJ_BODY, "footL");
  foot_[1] = mj_name2id(m, mjOBJ_BODY, "footR");
}

FloatingInverseDynamics::~FloatingInverseDynamics() { mj_deleteData(d_); }

InverseDynamicsSolution FloatingInverseDynamics::solve(const double* qpos, const double* qvel, const WalkerVector& qacc,
                                                       const SoleContacts& soles) {
  const int nv = m_->nv;
  for (int j = 0; j < nv; ++j) d_->qpos[j] = qpos[j], d_->qvel[j] = qvel[j];
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
  mj_crb(m_, d_);
  mj_comVel(m_, d_);
  Eigen::MatrixXd M(nv, nv);
  Eigen::VectorXd bias(nv), a = Eigen::Map<const Eigen::VectorXd>(qacc.data(), nv);
  mj_fullM(m_, M.data(), d_->qM);
  mj_rne(m_, d_, 0, bias.data());
  std::vector<Eigen::VectorXd> columns;
  for (int j : kWalkerActuated) columns.push_back(Eigen::VectorXd::Unit(nv, j));
  for (const auto& [rack, level] : {std::pair{rackL, levelL}, std::pair{rackR, levelR}}) {  // rack - R level = R beta
    Eigen::VectorXd g = Eigen::VectorXd::Zero(nv);
    g(rack) = 1;
    g(level) = -R_;
    columns.push_back(g);
  }
  int first_wrench_column[2] = {-1, -1};
  const bool on_ground[2] = {soles.left, soles.right};
  for (int side = 0; side < 2; ++side) {
    if (!on_ground[side]) continue;
    const int body = foot_[side];
    mjtNum centre[3];  // of the sole: R below the foot frame, along its own z
    for (int i = 0; i < 3; ++i) centre[i] = d_->xpos[3 * body + i] - R_ * d_->xmat[9 * body + 3 * i + 2];
    Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp(3, nv), jacr(3, nv);
    mj_jac(m_, d_, jacp.data(), jacr.data(), centre, body);
    first_wrench_column[side] = static_cast<int>(columns.size());
    columns.push_back(jacp.row(0).transpose());  // Fx
    columns.push_back(jacp.row(2).transpose());  // Fz
    columns.push_back(jacr.row(1).transpose());  // My
  }
  const bool both = soles.left && soles.right;
  const int n = static_cast<int>(columns.size()), extra = both ? 3 : 0;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(nv + extra, n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nv + extra);
  for (int c = 0; c < n; ++c) B.block(0, c, nv, 1) = columns[static_cast<size_t>(c)];
  rhs.head(nv) = M * a + bias;
  if (both) {
    const int L = first_wrench_column[0], R = first_wrench_column[1];
    B(nv, L + 2) = 1;      // My left = 0
    B(nv + 1, R + 2) = 1;  // My right = 0
    const int rear = soles.left_is_rear ? L : R, front = soles.left_is_rear ? R : L;
    B(nv + 2, rear) = 1 - soles.rear_share;  // Fx_rear = share (Fx_rear + Fx_front)
    B(nv + 2, front) = -soles.rear_share;
  }
  const Eigen::VectorXd u = B.completeOrthogonalDecomposition().solve(rhs);
  InverseDynamicsSolution out{u.head<6>(), {}, {}, u.segment<2>(6)};
  SoleWrench* wrench[2] = {&out.left, &out.right};
  for (int side = 0; side < 2; ++side)
    if (first_wrench_column[side] >= 0) {
      const int c = first_wrench_column[side];
      *wrench[side] = {u(c), u(c + 1), u(c + 2)};
    }
  return out;
}

}  // namespace biped
