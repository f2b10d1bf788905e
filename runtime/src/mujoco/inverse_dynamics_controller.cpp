#include "biped/mujoco/inverse_dynamics_controller.hpp"

#include "biped/mujoco/generated_controller.hpp"
#include "biped/planning/generated_models.hpp"
#include "bipedgen/common/input_error.hpp"

namespace biped {

InverseDynamicsController::InverseDynamicsController(const FloatingWalker& walker, const ParameterSet& robot, const GaitSpec& gait,
                                                     DoubleSupportSplit split)
    : inverse_(walker), models_(torque_models(robot)), step_length_(gait.step_length), split_(split) {}

WalkerForces InverseDynamicsController::forces(const ControlInput& in) {
  const bool left = in.plan.left_stance;
  const bool by_motion = in.plan.double_support && split_ == DoubleSupportSplit::commanded_motion;
  const auto local = [left](const Q& v) { return stance_first(v, left); };
  const double kappa = by_motion ? motion_kappa(models_, local(in.joints), local(in.joint_rates), local(in.wanted), step_length_)
                       : in.plan.double_support ? in.plan.kappa
                                                : 1.0;
  return inverse_.solve(in.qpos, in.qvel, in.acceleration, carrying_soles(in.plan.double_support, left, kappa)).tau;
}

std::unique_ptr<Controller> make_controller(ControllerKind kind, const FloatingWalker& walker, const ParameterSet& robot,
                                            const GaitSpec& gait, DoubleSupportSplit split) {
  switch (kind) {
    case ControllerKind::mujoco_inverse_dynamics:
      return std::make_unique<InverseDynamicsController>(walker, robot, gait, split);
    case ControllerKind::generated:
      // its rear sole's force acts at the sole centre: the split follows from the motion's ZMP
      if (split == DoubleSupportSplit::plan)
        throw bipedgen::InputError(
            "the generated controller splits double support by the ZMP of the motion only: use --split motion, or the mujoco controller");
      return std::make_unique<GeneratedController>(robot, gait, std::array<double, 2>{walker.sole_inertia(0), walker.sole_inertia(1)});
  }
  throw bipedgen::InternalError("make_controller: unknown controller kind");
}

}  // namespace biped
