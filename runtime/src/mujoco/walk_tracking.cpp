#include "biped/mujoco/walk_tracking.hpp"

#include <Eigen/Dense>

#include "bipedgen/paper_biped/full_ss.hpp"

namespace biped {
namespace {

// qdd with J qdd + J' qd = 0 for the rear sole's position, nearest to the given one.
Q on_closed_chain(const FullConstants& k, const Q& local_q, const Q& local_qd, const Q& local_qdd) {
  const bipedgen::paper_biped::full_ss::PointJacobian<double> J = bipedgen::paper_biped::full_ss::soleR_jacobian(k, local_q);
  const Eigen::Vector2d drift = bipedgen::paper_biped::full_ss::soleR_jacobian_dot_qd(k, local_q, local_qd);
  const Eigen::Vector2d residual = J * local_qdd + drift;
  return local_qdd - J.transpose() * (J * J.transpose()).ldlt().solve(residual);
}

}  // namespace

double level_tie(const WalkerState& measured, bool left_stance, const TrackingGains& gains) {
  const double kp = gains.omega * gains.omega, kd = 2 * gains.zeta * gains.omega;
  if (left_stance) return -kp * (measured.q(2) + measured.q(kTie)) - kd * (measured.qd(2) + measured.qd(kTie));
  return kp * measured.q(2) + kd * measured.qd(2);  // = -(the base's level-keeping acceleration)
}

Q desired_acceleration(const FullConstants& k, const PlanState& plan, const Q& measured, const Q& rate, const TrackingGains& gains) {
  const double kp = gains.omega * gains.omega, kd = 2 * gains.zeta * gains.omega;
  const Q a = plan.qdd + kp * (plan.q - measured) + kd * (plan.qd - rate);
  if (!plan.double_support) return a;
  const bool left = plan.left_stance;
  return stance_first(on_closed_chain(k, stance_first(measured, left), stance_first(rate, left), stance_first(a, left)), left);
}

}  // namespace biped
