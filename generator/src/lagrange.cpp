#include "bipedgen/lagrange.hpp"

#include "bipedgen/monomial_split.hpp"

namespace bipedgen {
using GiNaC::ex;
using GiNaC::lst;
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
// H from T = q'^T H q' / 2 by reading off the coefficients of q'_i q'_j
// (one pass over T instead of n^2 second derivatives of it).
matrix mass_matrix(const ModelKinematics& k, const ex& T) {
  const size_t n = k.q.size();
  lst rates;
  for (const Coordinate& c : k.q) rates.append(c.qd);
  const MonomialMap parts = split_monomials(T, rates);
  const auto coefficient = [&](const ex& monomial) {
    const auto hit = parts.find(monomial);
    return hit == parts.end() ? ex(0) : hit->second;
  };
  matrix H(n, n);
  for (size_t i = 0; i < n; ++i) {
    H(i, i) = k.ring->reduce(2 * coefficient(GiNaC::pow(k.q[i].qd, 2)));
    for (size_t j = i + 1; j < n; ++j) H(i, j) = H(j, i) = k.ring->reduce(coefficient(k.q[i].qd * k.q[j].qd));
  }
  return H;
}

// Christoffel matrix C_ij = sum_m (dH_ij/dq_m + dH_im/dq_j - dH_jm/dq_i) q'_m / 2.
matrix christoffel(const ModelKinematics& k, const matrix& H) {
  const size_t n = k.q.size();
  std::vector<matrix> dH(n, matrix(n, n));  // dH[m](i,j) = dH_ij / dq_m, computed once
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i; j < n; ++j) {
      const std::vector<ex> d = k.partials(H(i, j));
      for (size_t m = 0; m < n; ++m) dH[m](i, j) = dH[m](j, i) = d[m];
    }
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
    const std::vector<ex> row = k.partials(p.position[a]);
    for (size_t j = 0; j < n; ++j) {
      c.J(a, j) = row[j];
      jdot_qd += k.time_derivative(c.J(a, j)) * k.q[j].qd;
    }
    c.Jdot_qd(a, 0) = k.ring->reduce(jdot_qd);
  }
  return c;
}
}  // namespace

Mechanics derive_mechanics(const ModelKinematics& k) {
  const size_t n = k.q.size();
  Mechanics m{k, kinetic_energy(k), potential_energy(k), matrix(n, n), matrix(n, 1), matrix(n, n), matrix(n, 1), {}, {}};
  m.H = mass_matrix(k, m.T);
  m.C = christoffel(k, m.H);
  // c = C q' (equal to H' q' - dT/dq, eq. 11; the tests check that route)
  const std::vector<ex> G = k.partials(m.P);
  for (size_t i = 0; i < n; ++i) {
    ex ci = 0;
    for (size_t j = 0; j < n; ++j) ci += m.C(i, j) * k.q[j].qd;
    m.c(i, 0) = k.ring->reduce(ci);
    m.G(i, 0) = G[i];
  }
  for (const PointKinematics& p : k.constraints) m.constraints.push_back(constraint(k, p));
  for (const PointKinematics& p : k.contacts) m.contacts.push_back(constraint(k, p));
  return m;
}

}  // namespace bipedgen
