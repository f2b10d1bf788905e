#include "biped/mujoco/inverse_dynamics_controller.hpp"

#include "biped/mujoco/generated_controller.hpp"
#include "biped/mujoco/walker_mjcf.hpp"
#include "biped/planning/generated_models.hpp"
#include "bipedgen/common/input_error.hpp"

namespace biped {

InverseDynamicsController::InverseDynamicsController(const mjModel_* model, const ParameterSet& robot, const GaitSpec& gait,
                                                     DoubleSupportSplit split)
    : inverse_(model, params_of(robot).R),
      k_(constants_of<FullSingleSupport>(robot)),
      geometry_(geometry_of(robot)),
      models_(torque_models(robot)),
      step_length_(gait.step_length),
      split_(split) {}

MotorForces InverseDynamicsController::motor_forces(const ControlInput& in) {
  const bool left = in.plan.left_stance;
  const WalkerVector qacc = walker_acceleration(k_, geometry_, in.measured, in.rate, in.acceleration, {left, in.stance_x});
  const bool by_motion = in.plan.double_support && split_ == DoubleSupportSplit::commanded_motion;
  const double kappa = by_motion                ? motion_kappa(models_, stance_first(in.measured.q, left), stance_first(in.rate.q, left),
                                                               stance_first(in.acceleration.q, left), step_length_)
                       : in.plan.double_support ? in.plan.kappa
                                                : 1.0;
  return inverse_.solve(in.qpos, in.qvel, qacc, carrying_soles(in.plan.double_support, left, kappa)).tau;
}

std::unique_ptr<Controller> make_controller(ControllerKind kind, const mjModel_* model, const ParameterSet& robot, const GaitSpec& gait,
                                            DoubleSupportSplit split) {
  switch (kind) {
    case ControllerKind::mujoco_inverse_dynamics:
      return std::make_unique<InverseDynamicsController>(model, robot, gait, split);
    case ControllerKind::generated:
      // its rear sole's force acts at the sole centre: the split follows from the motion's ZMP
      if (split == DoubleSupportSplit::plan)
        throw bipedgen::InputError(
            "the generated controller splits double support by the ZMP of the motion only: use --split motion, or the mujoco controller");
      return std::make_unique<GeneratedController>(robot, gait, sole_inertia(robot, gait));
  }
  throw bipedgen::InternalError("make_controller: unknown controller kind");
}

}  // namespace biped
