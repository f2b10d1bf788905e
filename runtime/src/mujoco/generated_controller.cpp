#include "biped/mujoco/generated_controller.hpp"

#include "biped/mujoco/motor_map.hpp"
#include "bipedgen/paper_biped/full_ss.hpp"

namespace biped {

GeneratedController::GeneratedController(const ParameterSet& robot, const GaitSpec& gait, double sole_inertia)
    : models_(torque_models(robot)),
      geometry_(geometry_of(robot)),
      step_length_(gait.step_length),
      m0_(params_of(robot).m0),
      sole_inertia_(sole_inertia) {}

MotorForces GeneratedController::torques(const PlanState& plan, const WalkerCoordinates& measured, const WalkerCoordinates& rate,
                                         const WalkerCoordinates& acceleration) const {
  namespace fs = bipedgen::paper_biped::full_ss;
  const Q q = stance_first(measured.q, plan.left_stance), qd = stance_first(rate.q, plan.left_stance),
          qdd = stance_first(acceleration.q, plan.left_stance);
  // one set of sines and cosines and one of accelerations for the ZMP, the split and the torques
  const fs::Trig<double> tr = fs::trig(models_.full, q);
  const fs::BodyPoints<double> com_acc = fs::com_accelerations(models_.full, tr, q, qd, qdd);
  Eigen::Vector2d floor_on_other = Eigen::Vector2d::Zero();  // on the other sole (model's R): the rear one in double support
  if (plan.double_support) floor_on_other = rear_sole_force(models_, com_acc, motion_kappa(models_, tr, q, qd, qdd, step_length_));
  const Q generalized = coupled_torques_for(models_, tr, q, qd, qdd, floor_on_other);
  const double sole_vertical = com_acc(1, fs::kBodies - 1);  // footR: the other sole
  const double psi_acceleration = plan.left_stance ? acceleration.psiR : acceleration.psiL;
  const double psi_force = level_keeping_force(m0_, models_.g, sole_vertical, floor_on_other.y(), q(d1R), sole_inertia_, psi_acceleration);
  return motor_torques(geometry_, stance_first(generalized, plan.left_stance), psi_force, plan.left_stance);
}

}  // namespace biped
