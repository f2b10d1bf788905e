#include "biped/optimize/node_constraints.hpp"

#include <cmath>

namespace biped {

namespace fs = bipedgen::paper_biped::full_ss;

const std::array<const char*, kNodeRows> kNodeRowNames = {"torque d1L",
                                                          "torque th2L",
                                                          "torque th3",
                                                          "torque d1R",
                                                          "torque th2R",
                                                          "stance sole normal force >= normal_force_min",
                                                          "centre of pressure inside the sole's rear margin",
                                                          "centre of pressure inside the sole's front margin",
                                                          "friction cone (forward)",
                                                          "friction cone (backward)",
                                                          "swing sole height (swing_clearance)",
                                                          "stance knee flexion >= 0",
                                                          "swing knee flexion >= 0"};

StanceModel stance_model_of(const ParameterSet& robot) {
  const robot_model::Params<double> p = params_of(robot);
  const double mass = p.m + p.m3 + 2 * (p.m0 + p.m1 + p.m2);  // hip and torso, then the two legs
  return {fs::constants(p), p.m0 * p.g, p.R, p.beta, mass * p.g};
}

NodeTorque node_torque(const FullConstants& k, const NodeState& s) {
  NodeTorque out;
  fs::Matrix<double> tau_q, tau_qd;
  fs::inverse_dynamics_jacobians(k, s.q, s.qd, s.qdd, out.tau, tau_q, tau_qd);
  out.jacobian << tau_q, tau_qd, fs::H(k, s.q);
  return out;
}

namespace {
using GroundReactionJacobian = Eigen::Matrix<double, 3, Transcription::kNodeVariables>;

// x = M / N with N = Fy + m0 g (the fixed foot's weight acts at the sole centre)
double cop_x_of(const Eigen::Vector3d& r, double foot_weight) { return r(2) / (r(1) + foot_weight); }

CopOffset cop_offset_of(const Eigen::Vector3d& r, const GroundReactionJacobian& dr, double foot_weight) {
  CopOffset cop;
  cop.x = cop_x_of(r, foot_weight);
  cop.gradient = (dr.row(2) - cop.x * dr.row(1)) / (r(1) + foot_weight);
  return cop;
}
}  // namespace

CopOffset stance_cop_offset(const StanceModel& m, const NodeState& s) {
  return cop_offset_of(fs::ground_reaction(m.k, s.q, s.qd, s.qdd), fs::ground_reaction_jacobian(m.k, s.q, s.qd, s.qdd), m.foot_weight);
}

double stance_cop_x(const StanceModel& m, const NodeState& s) {
  return cop_x_of(fs::ground_reaction(m.k, s.q, s.qd, s.qdd), m.foot_weight);
}

KneeFlexion knee_flexion(const StanceModel& m, const Q& q) {
  KneeFlexion out;
  out.value << m.beta + q(d1L) / m.R - q(th2L), m.beta + q(d1R) / m.R - q(th2R);
  out.jacobian.setZero();
  out.jacobian(0, d1L) = out.jacobian(1, d1R) = 1 / m.R;
  out.jacobian(0, th2L) = out.jacobian(1, th2R) = -1;
  return out;
}

NodeConstraints node_constraints(const StanceModel& m, const ProblemSpec& p, const NodeState& s) {
  constexpr int n = Transcription::kDof;
  NodeConstraints out;
  out.value.setZero();
  out.jacobian.setZero();
  const NodeTorque torque = node_torque(m.k, s);
  out.tau = torque.tau;
  out.tau_jacobian = torque.jacobian;
  out.value.head<n>() = torque.tau;
  out.jacobian.topRows<n>() = out.tau_jacobian;

  // ground reaction (Fx, Fy, moment about the sole centre) and its Jacobian; the fixed foot adds its weight at x = 0
  const Eigen::Vector3d r = fs::ground_reaction(m.k, s.q, s.qd, s.qdd);
  const GroundReactionJacobian dr = fs::ground_reaction_jacobian(m.k, s.q, s.qd, s.qdd);
  out.cop = cop_offset_of(r, dr, m.foot_weight);
  const double normal = r(1) + m.foot_weight, rear = -p.sole_length / 2 + p.cop_margin, front = p.sole_length / 2 - p.cop_margin;
  out.value(normal_force) = normal;
  out.jacobian.row(normal_force) = dr.row(1);
  out.value(cop_rear) = r(2) - rear * normal;
  out.jacobian.row(cop_rear) = dr.row(2) - rear * dr.row(1);
  out.value(cop_front) = front * normal - r(2);
  out.jacobian.row(cop_front) = front * dr.row(1) - dr.row(2);
  out.value(friction_forward) = p.friction * normal - r(0);
  out.jacobian.row(friction_forward) = p.friction * dr.row(1) - dr.row(0);
  out.value(friction_backward) = p.friction * normal + r(0);
  out.jacobian.row(friction_backward) = p.friction * dr.row(1) + dr.row(0);

  out.value(swing_height) = fs::soleR_position(m.k, s.q)(1);
  out.jacobian.block<1, n>(swing_height, 0) = fs::soleR_jacobian(m.k, s.q).row(1);

  const KneeFlexion knees = knee_flexion(m, s.q);
  out.value.segment<2>(stance_knee) = knees.value;
  out.jacobian.block<2, n>(stance_knee, 0) = knees.jacobian;
  return out;
}

Bounds node_bounds(const ProblemSpec& p, int k, const Transcription& t) {
  Bounds b;
  b.upper.setConstant(kInfinity);
  b.lower.setZero();
  for (int i = 0; i < Transcription::kDof; ++i) {
    b.lower(i) = -p.torque_limit[static_cast<size_t>(i)];
    b.upper(i) = p.torque_limit[static_cast<size_t>(i)];
  }
  b.lower(normal_force) = p.normal_force_min;
  if (p.paper.on) b.upper(stance_knee) = 0;  // straight
  const int lift_off = t.lift_off(), touchdown = t.intervals();
  const double phase = static_cast<double>(k - lift_off) / (touchdown - lift_off);  // of single support
  if (k == lift_off || k == touchdown)
    b.lower(swing_height) = -kInfinity;
  else if (std::abs(phase - 0.5) <= p.clearance_window / 2)
    b.lower(swing_height) = p.swing_clearance;
  return b;
}

}  // namespace biped
