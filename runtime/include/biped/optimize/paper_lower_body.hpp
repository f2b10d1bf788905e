#pragma once
// paper_lower_body: true: the scripted gait's lower body held at the nodes, so that what is left
// to the optimiser is what the paper's balance decides: the torso (through the ZMP rows of
// paper_constraints) and double support's split of the load. Pinned: in single support the
// stance leg's roll d1L and the swing leg's d1R, th2R (th2L follows from the straight knee);
// in double support the rear thigh th2R (with the rear sole held and the stance knee straight,
// the closed chain has no other freedom but the torso). The scripted gait plans its phases
// apart and its accelerations jump where they meet, which this transcription's continuous q''
// cannot follow: the nodes within kPhaseChangeMargin of lift-off and touch-down stay free
// (with one node free IPOPT did not converge in 500 iterations; with two it takes 12).
#include <vector>

#include "biped/optimize/transcription.hpp"

namespace biped {

inline constexpr int kPhaseChangeMargin = 2;

// The pins from a start on the scripted gait (scripted_start.hpp) of the same problem.
std::vector<VariablePin> paper_lower_body_pins(const NlpPoint& scripted, const Transcription& t);

}  // namespace biped
