#pragma once
// Joint torques (8) along the gait. Single support: by the paper's decoupled
// models (stance_torso for [d1L, th2L, th3], swing for [d1R, th2R] with the
// hip held fixed) and by the coupled full_ss model. Double support: the
// kappa-blend of 3.2, stance_torso evaluated for the front and for the rear leg.
#include "biped/lower_body.hpp"
#include "biped/models.hpp"

namespace biped {

struct TorqueModels {
  StanceTorso::Constants stance;
  Swing::Constants swing;
  FullConstants full;
};

// [F1L, T2L, T3, F1R, T2R] (full_ss order), the decoupled / blended torques.
Q decoupled_torques(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd, bool double_support, double kappa);
// The coupled single-support torques of full_ss.
Q coupled_torques(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd);

}  // namespace biped
