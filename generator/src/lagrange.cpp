#include "bipedgen/lagrange.hpp"

namespace bipedgen {
using GiNaC::ex;
using GiNaC::matrix;

ex kinetic_energy(const ModelKinematics& k) {
  ex T = 0;
  for (const BodyKinematics& b : k.bodies) {
    T += b.mass * (GiNaC::pow(b.velocity[0], 2) + GiNaC::pow(b.velocity[1], 2)) / 2;
    if (b.rotates) T += b.inertia * GiNaC::pow(b.omega, 2) / 2;
  }
  return k.ring->reduce(T);
}

ex potential_energy(const ModelKinematics& k) {
  ex P = 0;
  for (const BodyKinematics& b : k.bodies) P += b.mass * k.gravity * b.position[1];
  return k.ring->reduce(P);
}

namespace {
matrix christoffel(const ModelKinematics& k, const matrix& H) {
  const size_t n = k.q.size();
  // dH[m](i,j) = dH_ij / dq_m, computed once
  std::vector<matrix> dH(n, matrix(n, n));
  for (size_t m = 0; m < n; ++m)
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i; j < n; ++j) dH[m](i, j) = dH[m](j, i) = k.partial(H(i, j), m);
  matrix C(n, n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      ex cij = 0;
      for (size_t m = 0; m < n; ++m) {
        cij += (dH[m](i, j) + dH[j](i, m) - dH[i](j, m)) * k.q[m].qd / 2;
      }
      C(i, j) = k.ring->reduce(cij);
    }
  return C;
}

ConstraintMechanics constraint(const ModelKinematics& k, const PointKinematics& p) {
  const size_t n = k.q.size();
  ConstraintMechanics c{p.name, matrix(2, 1), matrix(2, n), matrix(2, 1)};
  for (int a = 0; a < 2; ++a) {
    c.r(a, 0) = p.position[a];
    ex jdot_qd = 0;
    for (size_t j = 0; j < n; ++j) {
      c.J(a, j) = k.partial(p.position[a], j);
      jdot_qd += k.time_derivative(c.J(a, j)) * k.q[j].qd;
    }
    c.Jdot_qd(a, 0) = k.ring->reduce(jdot_qd);
  }
  return c;
}
}  // namespace

Mechanics derive_mechanics(const ModelKinematics& k) {
  const size_t n = k.q.size();
  Mechanics m{k, kinetic_energy(k), potential_energy(k), matrix(n, n), matrix(n, 1),
              matrix(n, n), matrix(n, 1), {}};
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i; j < n; ++j)
      m.H(i, j) = m.H(j, i) = m.T.diff(k.q[i].qd).diff(k.q[j].qd);
  for (size_t i = 0; i < n; ++i) {
    // c_i = d/dt(dT/dq'_i) - H q'' - dT/dq_i = sum_j (dH_ij/dt) q'_j - dT/dq_i
    ex hdot_qd = 0;
    for (size_t j = 0; j < n; ++j) {
      ex hdot = 0;
      for (size_t l = 0; l < n; ++l) hdot += k.partial(m.H(i, j), l) * k.q[l].qd;
      hdot_qd += hdot * k.q[j].qd;
    }
    m.c(i, 0) = k.ring->reduce(hdot_qd - k.partial(m.T, i));
    m.G(i, 0) = k.partial(m.P, i);
  }
  m.C = christoffel(k, m.H);
  for (const PointKinematics& p : k.constraints) m.constraints.push_back(constraint(k, p));
  return m;
}

}  // namespace bipedgen
