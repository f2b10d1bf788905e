#pragma once
// The replay's motor forces from the generated model alone (no MuJoCo in the
// loop): the coupled full_ss torques at the measured state for the desired
// acceleration (in double support with the rear sole's share 1 - kappa of the
// ground reaction, kappa from the ZMP of that motion, so that each sole's
// centre of pressure sits at its centre), the sole's level-keeping force, and
// the power-balance map onto the motors. It equals the floating-base inverse
// dynamics in MuJoCo's model (a test) at 1/30 of the cost.
#include "biped/mujoco/controller.hpp"
#include "biped/planning/joint_torques.hpp"

namespace biped {

class GeneratedController final : public Controller {
 public:
  GeneratedController(const ParameterSet& robot, const GaitSpec& gait, double sole_inertia);
  // measured: coordinates and rates; acceleration: desired (walk_tracking.hpp); kWalkerActuated order
  [[nodiscard]] MotorForces torques(const PlanState& plan, const WalkerCoordinates& measured, const WalkerCoordinates& rate,
                                    const WalkerCoordinates& acceleration) const;
  [[nodiscard]] MotorForces motor_forces(const ControlInput& in) override {
    return torques(in.plan, in.measured, in.rate, in.acceleration);
  }

 private:
  TorqueModels models_;
  RobotGeometry geometry_;
  double step_length_, m0_, sole_inertia_;
};

}  // namespace biped
