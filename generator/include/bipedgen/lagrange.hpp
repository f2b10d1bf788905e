#pragma once
// Lagrangian mechanics of one model view, eqs. (8)-(12):
//   T by (9) from the COM velocities, P = sum m g y,
//   H = d2T/dq'2 (read off T), C the Christoffel matrix (H' - 2C skew-symmetric),
//   c = C q' = H' q' - dT/dq (the Coriolis/centrifugal vector), G = dP/dq,
// and for constrained points r(q), its Jacobian J and J' q'.
#include "bipedgen/kinematics.hpp"

namespace bipedgen {

struct ConstraintMechanics {
  std::string name;
  GiNaC::matrix r;        // 2x1
  GiNaC::matrix J;        // 2xn, dr/dq
  GiNaC::matrix Jdot_qd;  // 2x1, d/dt(J) q'
};

struct Mechanics {
  ModelKinematics kinematics;
  GiNaC::ex T, P;
  GiNaC::matrix H;  // n x n
  GiNaC::matrix c;  // n x 1
  GiNaC::matrix C;  // n x n
  GiNaC::matrix G;  // n x 1
  std::vector<ConstraintMechanics> constraints;
  std::vector<ConstraintMechanics> contacts;  // every contact of the model, by index (kinematics.contacts)
  size_t dof() const { return kinematics.q.size(); }
};

Mechanics derive_mechanics(const ModelKinematics& kinematics);

// The same T from the COM velocities alone, as a ring polynomial.
GiNaC::ex kinetic_energy(const ModelKinematics& k);
GiNaC::ex potential_energy(const ModelKinematics& k);

}  // namespace bipedgen
