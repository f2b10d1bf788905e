#include "biped/mujoco/walker_pose.hpp"

#include <Eigen/LU>

namespace biped {
namespace fl = bipedgen::paper_biped::floating;

namespace {

// The stance contact's rows of the floating view's contact Jacobian (world x, y).
Eigen::Matrix<double, 2, Floating::dof> stance_rows(const FloatingConstants& k, const FloatingQ& q, bool left_stance) {
  return fl::contact_jacobians(k, q).middleRows<2>(2 * stance_contact(left_stance));
}

FloatingQ on_still_base(const Q& joints) {
  FloatingQ v = FloatingQ::Zero();
  v.segment<Q::RowsAtCompileTime>(kBaseCoordinates) = joints;
  return v;
}

}  // namespace

Q base_turn(double R) {
  Q turn;
  turn << -R, -1, -1, -R, -1;  // d1L th2L th3 d1R th2R
  return turn;
}

WalkerState walker_state(const FloatingConstants& k, const Q& q, const Q& qd, const WalkerFrame& frame) {
  FloatingQ position = on_still_base(q), rate = on_still_base(qd);
  const Eigen::Vector2d sole = fl::contact_positions(k, position).col(stance_contact(frame.left_stance));
  position.head<2>() = Eigen::Vector2d(frame.sole_x, 0) - sole;  // the base translates the whole chain
  const Eigen::Matrix<double, 2, Floating::dof> J = stance_rows(k, position, frame.left_stance);
  rate.head<2>() = -J.leftCols<2>().partialPivLu().solve(J * rate);
  WalkerState s;
  s.q.head<Floating::dof>() = position;
  s.qd.head<Floating::dof>() = rate;
  return s;
}

// The tie turns the right sole (on its gear, the rack following) by t against the base; its point
// then rises by d1R t. In right stance the base turns back by the tie (the right sole stays flat).
WalkerQ walker_acceleration(const FloatingConstants& k, double R, const WalkerState& s, const Q& qdd, double tie_acceleration,
                            bool left_stance) {
  const FloatingQ q = s.floating_q(), qd = s.floating_qd();
  const double base_pitch = left_stance ? 0 : -tie_acceleration;
  FloatingQ a = on_still_base(qdd + base_pitch * base_turn(R));
  a(2) = base_pitch;
  const Eigen::Matrix<double, 2, Floating::dof> J = stance_rows(k, q, left_stance);
  Eigen::Vector2d drift = fl::contact_jacobians_dot_qd(k, q, qd).segment<2>(2 * stance_contact(left_stance));
  if (!left_stance) {
    const int d1R = kBaseCoordinates + biped::d1R;
    drift.y() += q(d1R) * tie_acceleration + 2 * qd(d1R) * s.qd(kTie);
  }
  a.head<2>() = -J.leftCols<2>().partialPivLu().solve(J * a + drift);
  WalkerQ out;
  out << a, tie_acceleration;
  return out;
}

}  // namespace biped
