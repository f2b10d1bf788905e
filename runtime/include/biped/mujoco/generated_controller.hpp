#pragma once
// The replay's generalized forces from the generated model alone (no MuJoCo in
// the loop): the coupled full_ss torques at the measured state for the desired
// acceleration (in double support with the rear sole's share 1 - kappa of the
// ground reaction, kappa from the ZMP of that motion, so that each sole's
// centre of pressure sits at its centre), of the physical legs; and the force on
// the walker's tie, which the paper's model leaves implicit (it keeps its soles
// level by fiat): turning the right sole by t on its gear (the rack following)
// lifts its point and its mass by d1R t, so
//   f_tie = m0 (y'' + g) d1R + I a - Fz d1R - My
// with y'' and a the right sole's vertical and angular accelerations, I its
// inertia in the walker, (Fz, My) the floor's push and moment on it. It equals
// the floating-base inverse dynamics in MuJoCo's model (a test).
#include <array>

#include "biped/mujoco/controller.hpp"
#include "biped/planning/joint_torques.hpp"

namespace biped {

class GeneratedController final : public Controller {
 public:
  // sole_inertia: the left and the right sole's in the walker (FloatingWalker::sole_inertia)
  GeneratedController(const ParameterSet& robot, const GaitSpec& gait, std::array<double, 2> sole_inertia);
  // the paper's coordinates of the physical legs: measured, their rates, the desired accelerations;
  // tie_acceleration: the desired one of the walker's tie
  [[nodiscard]] WalkerForces torques(const PlanState& plan, const Q& measured, const Q& rate, const Q& acceleration,
                                     double tie_acceleration = 0) const;
  [[nodiscard]] WalkerForces forces(const ControlInput& in) override {
    return torques(in.plan, in.joints, in.joint_rates, in.wanted, in.acceleration(kTie));
  }

 private:
  TorqueModels models_;
  double step_length_, m0_;
  std::array<double, 2> sole_inertia_;
};

}  // namespace biped
