#include "biped/mujoco/walker_pose.hpp"

#include <Eigen/LU>

namespace biped {
namespace fl = bipedgen::paper_biped::floating;

namespace {

// The stance contact's rows of the floating view's contact Jacobian (world x, y).
Eigen::Matrix<double, 2, Floating::dof> stance_rows(const FloatingConstants& k, const FloatingQ& q, bool left_stance) {
  return fl::contact_jacobians(k, q).middleRows<2>(2 * stance_contact(left_stance));
}

}  // namespace

FloatingState walker_state(const FloatingConstants& k, const Q& q, const Q& qd, const WalkerFrame& frame) {
  FloatingState s{on_still_base(q), on_still_base(qd)};
  const Eigen::Vector2d sole = fl::contact_positions(k, s.q).col(stance_contact(frame.left_stance));
  s.q.head<2>() = Eigen::Vector2d(frame.sole_x, 0) - sole;  // the base translates the whole chain
  const Eigen::Matrix<double, 2, Floating::dof> J = stance_rows(k, s.q, frame.left_stance);
  s.qd.head<2>() = -J.leftCols<2>().partialPivLu().solve(J * s.qd);
  return s;
}

FloatingQ walker_acceleration(const FloatingConstants& k, const FloatingState& s, const Q& qdd, bool left_stance) {
  FloatingQ a = on_still_base(qdd);
  const Eigen::Matrix<double, 2, Floating::dof> J = stance_rows(k, s.q, left_stance);
  const Eigen::Vector2d drift = fl::contact_jacobians_dot_qd(k, s.q, s.qd).segment<2>(2 * stance_contact(left_stance));
  a.head<2>() = -J.leftCols<2>().partialPivLu().solve(J * a + drift);
  return a;
}

}  // namespace biped
