#pragma once
// The replay's generalized forces by floating-base inverse dynamics in MuJoCo's own
// model of the robot the controller knows (floating_inverse_dynamics.hpp): the
// desired acceleration mapped onto MuJoCo's joints at the measured state, the
// soles' wrenches split by kappa of the commanded motion or the plan's.
#include "biped/mujoco/controller.hpp"
#include "biped/mujoco/floating_inverse_dynamics.hpp"
#include "biped/planning/joint_torques.hpp"

namespace biped {

class InverseDynamicsController final : public Controller {
 public:
  InverseDynamicsController(const FloatingWalker& walker, const ParameterSet& robot, const GaitSpec& gait, DoubleSupportSplit split);
  [[nodiscard]] WalkerForces forces(const ControlInput& in) override;

 private:
  FloatingInverseDynamics inverse_;
  TorqueModels models_;
  double step_length_;
  DoubleSupportSplit split_;
};

}  // namespace biped
