#include "biped/mujoco/generated_controller.hpp"

#include "bipedgen/paper_biped/full_ss.hpp"

namespace biped {

static_assert(bipedgen::paper_biped::floating::kActuatedCoordinates[0] == kBaseCoordinates && Floating::actuated == Q::RowsAtCompileTime,
              "the walker's actuated coordinates are the paper's five, in order");

GeneratedController::GeneratedController(const ParameterSet& robot, const GaitSpec& gait)
    : models_(torque_models(robot)), step_length_(gait.step_length) {}

Q GeneratedController::torques(const PlanState& plan, const Q& measured, const Q& rate, const Q& acceleration) const {
  namespace fs = bipedgen::paper_biped::full_ss;
  const Q q = stance_first(measured, plan.left_stance), qd = stance_first(rate, plan.left_stance),
          qdd = stance_first(acceleration, plan.left_stance);
  // one set of sines and cosines and one of accelerations for the split and the torques
  const fs::Trig<double> tr = fs::trig(models_.full, q);
  Eigen::Vector2d floor_on_other = Eigen::Vector2d::Zero();  // on the other sole (model's R): the rear one in double support
  if (plan.double_support) {
    const fs::BodyPoints<double> com_acc = fs::com_accelerations(models_.full, tr, q, qd, qdd);
    floor_on_other = rear_sole_force(models_, com_acc, motion_kappa(models_, tr, q, qd, qdd, step_length_));
  }
  return stance_first(coupled_torques_for(models_, tr, q, qd, qdd, floor_on_other), plan.left_stance);
}

}  // namespace biped
