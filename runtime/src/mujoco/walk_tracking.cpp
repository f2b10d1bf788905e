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

WalkerCoordinates desired_acceleration(const FullConstants& k, const PlanState& plan, const WalkerCoordinates& measured,
                                       const WalkerCoordinates& rate, const TrackingGains& gains) {
  const double kp = gains.omega * gains.omega, kd = 2 * gains.zeta * gains.omega;
  WalkerCoordinates a;
  a.q = plan.qdd + kp * (plan.q - measured.q) + kd * (plan.qd - rate.q);
  a.psiL = -kp * measured.psiL - kd * rate.psiL;
  a.psiR = -kp * measured.psiR - kd * rate.psiR;
  if (plan.double_support) {
    const bool left = plan.left_stance;
    a.q = stance_first(on_closed_chain(k, stance_first(measured.q, left), stance_first(rate.q, left), stance_first(a.q, left)), left);
  }
  return a;
}

}  // namespace biped
