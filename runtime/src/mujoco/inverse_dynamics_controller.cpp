#include "biped/mujoco/inverse_dynamics_controller.hpp"

#include "biped/mujoco/generated_controller.hpp"
#include "biped/mujoco/walker_mjcf.hpp"
#include "biped/planning/generated_models.hpp"
#include "bipedgen/common/input_error.hpp"

namespace biped {

InverseDynamicsController::InverseDynamicsController(const mjModel_* model, const ParameterSet& robot, const GaitSpec& gait)
    : inverse_(model, robot("R")),
      k_(constants_of<FullSingleSupport>(robot)),
      geometry_(geometry_of(robot)),
      models_(torque_models(robot)),
      step_length_(gait.step_length) {}

MotorForces InverseDynamicsController::motor_forces(const ControlInput& in) {
  const bool left = in.plan.left_stance;
  const double kappa = in.plan.double_support ? motion_kappa(models_, stance_first(in.measured.q, left), stance_first(in.rate.q, left),
                                                             stance_first(in.acceleration.q, left), step_length_)
                                              : 1.0;
  const WalkerVector qacc = walker_acceleration(k_, geometry_, in.measured, in.rate, in.acceleration, {left, in.stance_x});
  return inverse_.solve(in.qpos, in.qvel, qacc, carrying_soles(in.plan.double_support, left, kappa)).tau;
}

std::unique_ptr<Controller> make_controller(ControllerKind kind, const mjModel_* model, const ParameterSet& robot, const GaitSpec& gait) {
  switch (kind) {
    case ControllerKind::mujoco_inverse_dynamics:
      return std::make_unique<InverseDynamicsController>(model, robot, gait);
    case ControllerKind::generated:
      return std::make_unique<GeneratedController>(robot, gait, sole_inertia(robot, gait));
  }
  throw bipedgen::InternalError("make_controller: unknown controller kind");
}

}  // namespace biped
