#include "biped/generated_control.hpp"

#include "biped/motor_map.hpp"
#include "full_ss.hpp"

namespace biped {

GeneratedControl::GeneratedControl(const ParameterSet& robot, const GaitSpec& gait, double sole_inertia)
    : models_(torque_models(robot)),
      geometry_(geometry_of(robot)),
      step_length_(gait.step_length),
      m0_(robot("m0")),
      sole_inertia_(sole_inertia) {}

Eigen::Matrix<double, 6, 1> GeneratedControl::torques(const PlanState& plan, const WalkerCoordinates& measured, const WalkerCoordinates& rate,
                                                     const WalkerCoordinates& acceleration) const {
  namespace fs = bipedgen::full_ss;
  const Q q = stance_first(measured.q, plan.left_stance), qd = stance_first(rate.q, plan.left_stance),
          qdd = stance_first(acceleration.q, plan.left_stance);
  double kappa_now = 1;
  Eigen::Vector2d floor_on_other = Eigen::Vector2d::Zero();  // on the other sole (model's R): the rear one in double support
  if (plan.double_support) {
    kappa_now = motion_kappa(models_, q, qd, qdd, step_length_);
    floor_on_other = rear_sole_force(models_, q, qd, qdd, kappa_now);
  }
  const Q generalized = coupled_torques(models_, q, qd, qdd, plan.double_support, kappa_now);
  const double sole_vertical = fs::com_accelerations(models_.full, q, qd, qdd)(1, fs::kBodies - 1);  // footR: the other sole
  const double psi_acceleration = plan.left_stance ? acceleration.psiR : acceleration.psiL;
  const double psi_force =
      level_keeping_force(m0_, models_.g, sole_vertical, floor_on_other.y(), q(d1R), sole_inertia_, psi_acceleration);
  return motor_torques(geometry_, stance_first(generalized, plan.left_stance), psi_force, plan.left_stance);
}

}  // namespace biped
