#pragma once
// The quintic that matches position, rate and acceleration at both ends of an
// interval: how a plan's nodes (q, q', q'') are filled in between. It
// reproduces any polynomial of degree <= 5 exactly, so a plan whose q'' is
// piecewise linear (biped optimize's) or a densely sampled one (biped gait's)
// comes back as it was planned, with q, q' and q'' continuous at the nodes.
#include <array>

namespace biped {

// Position, rate and acceleration of one coordinate at one instant.
struct Motion1 {
  double q, qd, qdd;
};

// At fraction s in [0, 1] of an interval of length h from a to b.
inline Motion1 quintic_hermite(const Motion1& a, const Motion1& b, double h, double s) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  // The six basis polynomials (for a.q, a.qd, a.qdd, b.qdd, b.qd, b.q) and their derivatives in s.
  const std::array<double, 6> p = {1 - 10 * s3 + 15 * s4 - 6 * s5, s - 6 * s3 + 8 * s4 - 3 * s5, 0.5 * (s2 - 3 * s3 + 3 * s4 - s5),
                                   0.5 * (s3 - 2 * s4 + s5),       -4 * s3 + 7 * s4 - 3 * s5,    10 * s3 - 15 * s4 + 6 * s5};
  const std::array<double, 6> dp = {
      -30 * s2 + 60 * s3 - 30 * s4,     1 - 18 * s2 + 32 * s3 - 15 * s4, 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4),
      0.5 * (3 * s2 - 8 * s3 + 5 * s4), -12 * s2 + 28 * s3 - 15 * s4,    30 * s2 - 60 * s3 + 30 * s4};
  const std::array<double, 6> ddp = {-60 * s + 180 * s2 - 120 * s3,     -36 * s + 96 * s2 - 60 * s3, 0.5 * (2 - 18 * s + 36 * s2 - 20 * s3),
                                     0.5 * (6 * s - 24 * s2 + 20 * s3), -24 * s + 84 * s2 - 60 * s3, 60 * s - 180 * s2 + 120 * s3};
  // The end values scaled to s: d/ds = h d/dt.
  const std::array<double, 6> c = {a.q, h * a.qd, h * h * a.qdd, h * h * b.qdd, h * b.qd, b.q};
  Motion1 m{0, 0, 0};
  for (size_t i = 0; i < 6; ++i) {
    m.q += c[i] * p[i];
    m.qd += c[i] * dp[i];
    m.qdd += c[i] * ddp[i];
  }
  m.qd /= h;
  m.qdd /= h * h;
  return m;
}

}  // namespace biped
