#pragma once
// The replay's generalized forces from the generated model alone (no MuJoCo in
// the loop): the coupled full_ss torques at the measured state for the desired
// acceleration (in double support with the rear sole's share 1 - kappa of the
// ground reaction, kappa from the ZMP of that motion, so that each sole's
// centre of pressure sits at its centre), of the physical legs. It equals the
// floating-base inverse dynamics in MuJoCo's model (a test).
#include "biped/mujoco/controller.hpp"
#include "biped/planning/joint_torques.hpp"

namespace biped {

class GeneratedController final : public Controller {
 public:
  GeneratedController(const ParameterSet& robot, const GaitSpec& gait);
  // the paper's coordinates of the physical legs: measured, their rates, the desired accelerations
  [[nodiscard]] Q torques(const PlanState& plan, const Q& measured, const Q& rate, const Q& acceleration) const;
  [[nodiscard]] ActuatedForces forces(const ControlInput& in) override {
    return torques(in.plan, joints_of(in.measured.q), joints_of(in.measured.qd), joints_of(in.acceleration));
  }

 private:
  TorqueModels models_;
  double step_length_;
};

}  // namespace biped
