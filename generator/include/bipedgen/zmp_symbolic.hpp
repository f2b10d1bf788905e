#pragma once
// The zero-moment point from first principles: the point (x, 0) on the ground
// about which the moment of the gravity-plus-inertia forces of all bodies,
// F_i = m_i (g_vec - r_i''), M_i = -I_i w_i', vanishes. Solved for x by
// GiNaC from the moment balance, not from a remembered formula.
#include <array>
#include <vector>

#include "bipedgen/kinematics.hpp"

namespace bipedgen {

struct ZmpExpression {
  GiNaC::ex numerator;    // ring polynomial: sum m x (y'' + g) - m y x'' + I w' (moment of the ground reaction)
  GiNaC::ex denominator;  // ring polynomial: sum m (y'' + g) (the vertical ground reaction)
  GiNaC::ex value() const { return numerator / denominator; }
};

ZmpExpression zmp_first_principles(const ModelKinematics& k);

// The ZMP's moment and vertical force as polynomials in the balance
// coordinate's sin, cos, rate and acceleration, with coefficients in the rest
// of the state: the torso solve then costs a few flops per sample.
//   moment = sum_i terms[i].moment * s^e0 c^e1 rate^e2 acceleration^e3, e = terms[i].exponents
struct ZmpSplitTerm {
  std::array<int, 4> exponents{};  // of (sin, cos, rate, acceleration) of the balance coordinate
  GiNaC::ex moment, force;         // ring polynomials free of those four
};
struct ZmpSplit {
  size_t balance;                   // index of the balance coordinate in k.q
  std::vector<ZmpSplitTerm> terms;  // ordered by exponents (deterministic)
};

// Needs a model with a balance coordinate (k.balance not empty).
ZmpSplit zmp_split(const ZmpExpression& z, const ModelKinematics& k);

}  // namespace bipedgen
