#pragma once
// The zero-moment point from first principles: the point (x, 0) on the ground
// about which the moment of the gravity-plus-inertia forces of all bodies,
// F_i = m_i (g_vec - r_i''), M_i = -I_i w_i', vanishes. Solved for x by
// GiNaC from the moment balance, not from a remembered formula.
#include "bipedgen/kinematics.hpp"

namespace bipedgen {

struct ZmpExpression {
  GiNaC::ex numerator;    // ring polynomial: sum m x (y'' + g) - m y x'' + I w' (moment of the ground reaction)
  GiNaC::ex denominator;  // ring polynomial: sum m (y'' + g) (the vertical ground reaction)
  GiNaC::ex value() const { return numerator / denominator; }
};

ZmpExpression zmp_first_principles(const ModelKinematics& k);

}  // namespace bipedgen
