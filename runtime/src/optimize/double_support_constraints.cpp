#include "biped/optimize/double_support_constraints.hpp"

namespace biped {

namespace fs = bipedgen::paper_biped::full_ss;

const std::array<const char*, kDoubleSupportRows> kDoubleSupportRowNames = {"torque d1L (double support)",
                                                                            "torque th2L (double support)",
                                                                            "torque th3 (double support)",
                                                                            "torque d1R (double support)",
                                                                            "torque th2R (double support)",
                                                                            "front sole normal force >= 0",
                                                                            "front sole centre of pressure inside its rear margin",
                                                                            "front sole centre of pressure inside its front margin",
                                                                            "front sole friction cone (forward)",
                                                                            "front sole friction cone (backward)",
                                                                            "rear sole centre of pressure inside its rear margin",
                                                                            "rear sole centre of pressure inside its front margin",
                                                                            "rear sole friction cone (forward)",
                                                                            "rear sole friction cone (backward)",
                                                                            "rear sole held on the floor (x)",
                                                                            "rear sole held on the floor (y)",
                                                                            "stance knee flexion >= 0 (double support)",
                                                                            "rear knee flexion >= 0 (double support)"};

namespace {
constexpr int n = Transcription::kDof;
constexpr int kFx = Transcription::kNodeVariables, kFy = kFx + 1, kM = kFx + 2;  // the force's columns

// sum_a f_a d^2 p_a / dq dq (symmetric): d(J^T f)/dq, the rear force's share of d tau / dq.
// soleR_velocity_jacobian(q, e_i) is d(J e_i)/dq, whose row a is column i of the Hessian of p_a.
fs::Matrix<double> force_jacobian(const FullConstants& k, const Q& q, const Eigen::Vector2d& f) {
  fs::Matrix<double> out;
  for (int i = 0; i < n; ++i) out.row(i) = f.transpose() * fs::soleR_velocity_jacobian<double>(k, q, Q::Unit(i));
  return out;
}

// The front sole's reaction (Fx, normal force with its foot's weight, moment about its centre, the
// origin) from the whole reaction r (the bodies' needs) less the rear sole's force f at p.
Eigen::Vector3d front_values(const Eigen::Vector3d& r, const fs::Point<double>& p, const Eigen::Vector3d& f, double foot_weight) {
  // the rear force's moment about the origin: x Fy - y Fx at the rear sole, and its own M
  return {r(0) - f(0), r(1) + foot_weight - f(1), r(2) - (p(0) * f(1) - p(1) * f(0)) - f(2)};
}

// sum over the soles of (moment about its centre / N)^2, N the whole normal force r_y + m0 g
double cop_square_of(double front_moment, double rear_moment, double total) {
  return (front_moment * front_moment + rear_moment * rear_moment) / (total * total);
}

// front_values with its gradient over the node's variables.
struct FrontReaction {
  double fx = 0, normal = 0, moment = 0;  // moment about the front sole's centre (the origin)
  DoubleSupportGradient dfx, dnormal, dmoment;
};
FrontReaction front_reaction(const Eigen::Vector3d& r, const Eigen::Matrix<double, 3, Transcription::kNodeVariables>& dr,
                             const fs::Point<double>& p, const fs::PointJacobian<double>& J, const Eigen::Vector3d& f, double foot_weight) {
  FrontReaction out;
  const Eigen::Vector3d value = front_values(r, p, f, foot_weight);
  out.fx = value(0);
  out.normal = value(1);
  out.moment = value(2);
  out.dfx.setZero();
  out.dnormal.setZero();
  out.dmoment.setZero();
  out.dfx.head<Transcription::kNodeVariables>() = dr.row(0);
  out.dfx(kFx) = -1;
  out.dnormal.head<Transcription::kNodeVariables>() = dr.row(1);
  out.dnormal(kFy) = -1;
  out.dmoment.head<Transcription::kNodeVariables>() = dr.row(2);
  out.dmoment.head<n>() -= f(1) * J.row(0) - f(0) * J.row(1);
  out.dmoment(kFx) = p(1);
  out.dmoment(kFy) = -p(0);
  out.dmoment(kM) = -1;
  return out;
}

// lower <= x / N <= upper as two rows linear in (moment, N): value and gradient.
void cop_rows(double moment, double normal, const DoubleSupportGradient& dmoment, const DoubleSupportGradient& dnormal, double rear,
              double front, DoubleSupportConstraints& out, int row) {
  out.value(row) = moment - rear * normal;
  out.jacobian.row(row) = dmoment - rear * dnormal;
  out.value(row + 1) = front * normal - moment;
  out.jacobian.row(row + 1) = front * dnormal - dmoment;
}
void friction_rows(double fx, double normal, const DoubleSupportGradient& dfx, const DoubleSupportGradient& dnormal, double mu,
                   DoubleSupportConstraints& out, int row) {
  out.value(row) = mu * normal - fx;
  out.jacobian.row(row) = mu * dnormal - dfx;
  out.value(row + 1) = mu * normal + fx;
  out.jacobian.row(row + 1) = mu * dnormal + dfx;
}
DoubleSupportGradient unit(int column) {
  DoubleSupportGradient g = DoubleSupportGradient::Zero();
  g(column) = 1;
  return g;
}
}  // namespace

DoubleSupportConstraints double_support_constraints(const StanceModel& m, const ProblemSpec& p, const DoubleSupportState& x) {
  const NodeState& s = x.s;
  const Eigen::Vector3d& f = x.rear_force;
  DoubleSupportConstraints out;
  out.value.setZero();
  out.jacobian.setZero();

  const NodeTorque torque = node_torque(m.k, s);
  const fs::PointJacobian<double> J = fs::soleR_jacobian(m.k, s.q);
  out.tau = torque.tau - J.transpose() * f.head<2>();
  out.tau_jacobian.setZero();
  out.tau_jacobian.leftCols<Transcription::kNodeVariables>() = torque.jacobian;
  out.tau_jacobian.leftCols<n>() -= force_jacobian(m.k, s.q, f.head<2>());
  out.tau_jacobian.col(kFx) = -J.row(0).transpose();
  out.tau_jacobian.col(kFy) = -J.row(1).transpose();
  out.value.head<n>() = out.tau;
  out.jacobian.topRows<n>() = out.tau_jacobian;

  const Eigen::Vector3d r = fs::ground_reaction(m.k, s.q, s.qd, s.qdd);
  const Eigen::Matrix<double, 3, Transcription::kNodeVariables> dr = fs::ground_reaction_jacobian(m.k, s.q, s.qd, s.qdd);
  const FrontReaction front = front_reaction(r, dr, fs::soleR_position(m.k, s.q), J, f, m.foot_weight);
  const double rear = -p.sole_length / 2 + p.cop_margin, ahead = p.sole_length / 2 - p.cop_margin;
  out.value(front_normal_force) = front.normal;
  out.jacobian.row(front_normal_force) = front.dnormal;
  cop_rows(front.moment, front.normal, front.dmoment, front.dnormal, rear, ahead, out, front_cop_rear);
  friction_rows(front.fx, front.normal, front.dfx, front.dnormal, p.friction, out, front_friction_forward);
  cop_rows(f(2), f(1), unit(kM), unit(kFy), rear, ahead, out, rear_cop_rear);
  friction_rows(f(0), f(1), unit(kFx), unit(kFy), p.friction, out, rear_friction_forward);

  // e'' + 2 w e' + w^2 e = 0 for the rear sole's miss e = p - (-L, 0)
  const double w = x.stabilisation;
  const fs::PointJacobian<double> Jv = fs::soleR_velocity_jacobian(m.k, s.q, s.qd);
  const fs::Point<double> miss = fs::soleR_position(m.k, s.q) - fs::Point<double>(-p.step_length, 0);
  out.value.segment<2>(rear_sole_held_x) = J * s.qdd + fs::soleR_jacobian_dot_qd(m.k, s.q, s.qd) + 2 * w * J * s.qd + w * w * miss;
  Eigen::Matrix<double, 2, Transcription::kNodeVariables> da = fs::soleR_acceleration_jacobian(m.k, s.q, s.qd, s.qdd);
  da.leftCols<n>() += 2 * w * Jv + w * w * J;
  da.middleCols<n>(n) += 2 * w * J;
  out.jacobian.block<2, Transcription::kNodeVariables>(rear_sole_held_x, 0) = da;

  const KneeFlexion knees = knee_flexion(m, s.q);
  out.value.segment<2>(ds_stance_knee) = knees.value;
  out.jacobian.block<2, n>(ds_stance_knee, 0) = knees.jacobian;

  out.front.value << front.fx, front.normal - m.foot_weight, front.moment;
  out.front.jacobian << front.dfx, front.dnormal, front.dmoment;

  const double total = r(1) + m.foot_weight;
  DoubleSupportGradient dtotal = DoubleSupportGradient::Zero();
  dtotal.head<Transcription::kNodeVariables>() = dr.row(1);
  out.cop_square = cop_square_of(front.moment, f(2), total);
  out.cop_square_gradient = 2 * (front.moment * front.dmoment + f(2) * unit(kM)) / (total * total) - 2 * out.cop_square / total * dtotal;
  return out;
}

DoubleSupportValues double_support_values(const StanceModel& m, const DoubleSupportState& x) {
  const NodeState& s = x.s;
  const Eigen::Vector3d& f = x.rear_force;
  const Eigen::Vector3d r = fs::ground_reaction(m.k, s.q, s.qd, s.qdd);
  DoubleSupportValues out;
  out.tau = fs::inverse_dynamics(m.k, s.q, s.qd, s.qdd) - fs::soleR_jacobian(m.k, s.q).transpose() * f.head<2>();
  out.front = front_values(r, fs::soleR_position(m.k, s.q), f, m.foot_weight);
  out.cop_square = cop_square_of(out.front(2), f(2), r(1) + m.foot_weight);
  return out;
}

DoubleSupportBounds double_support_bounds(const ProblemSpec& p, int k, const Transcription& t) {
  DoubleSupportBounds b;
  b.upper.setConstant(kInfinity);
  b.lower.setZero();
  for (int i = 0; i < n; ++i) {
    b.lower(i) = -p.torque_limit[static_cast<size_t>(i)];
    b.upper(i) = p.torque_limit[static_cast<size_t>(i)];
  }
  b.upper(rear_sole_held_x) = 0;
  b.upper(rear_sole_held_y) = 0;
  if (p.paper.on) {
    b.upper(ds_stance_knee) = 0;  // straight
    if (k == t.lift_off()) b.lower(ds_swing_knee) = b.upper(ds_swing_knee) = p.paper.alpha;
  }
  return b;
}

}  // namespace biped
