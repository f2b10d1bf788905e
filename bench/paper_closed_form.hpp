#pragma once
// The benchmark's hand-written peer: the paper's closed forms of 3.1.1 and
// 3.1.2 (H, C q', G) with the coefficients A_k, B_k precomputed, written the
// way a careful engineer would: one sin/cos per distinct angle of the printed
// formulas (6 for the stance leg and torso, 3 for the swing leg), no pow().
// The misprints that `bipedgen verify` reports are corrected here:
// A2 uses l1 (not L1), B1 has I1/R^2 (not I1).
#include <Eigen/Core>
#include <cmath>

namespace bipedgen::paper {

struct StanceCoefficients {
  double A1, A2, A3, A4, A5, A6, A7, A8, A9;
  double R, beta, inv_R;
  double a2_half_g, a5_g, a7_g, a2_over_2r, a6_over_r, a8_over_r;  // products the formulas need
};

struct SwingCoefficients {
  double B1, B2, B3, B4, B5, B6, B7;
  double R, beta, inv_R;
  double b2_over_2r, b4_over_r, b6_g, b7_g;
};

template <class P>
StanceCoefficients stance_coefficients(const P& p) {
  const double r = p.R, l1r = p.l1 / r, b1r = p.b1 / r;
  StanceCoefficients a{};
  a.A1 = p.m1 + p.m1 * b1r * b1r + p.I1 / (r * r) + (p.m2 + p.m + p.m3) * (1 + l1r * l1r);
  a.A2 = 2 * (p.m1 * b1r + (p.m2 + p.m + p.m3) * l1r);
  a.A3 = p.m2 * p.b2 * p.b2 + p.I2 + (p.m + p.m3) * p.l2 * p.l2;
  a.A4 = p.m3 * p.b3 * p.b3 + p.I3;
  a.A5 = p.m2 * p.b2 + (p.m + p.m3) * p.l2;
  a.A6 = (p.m2 * p.b2 + (p.m + p.m3) * p.l2) * l1r;
  a.A7 = p.m3 * p.b3;
  a.A8 = p.m3 * p.b3 * l1r;
  a.A9 = p.m3 * p.l2 * p.b3;
  a.R = r;
  a.beta = p.beta;
  a.inv_R = 1 / r;
  a.a2_half_g = a.A2 / 2 * p.g;
  a.a5_g = a.A5 * p.g;
  a.a7_g = a.A7 * p.g;
  a.a2_over_2r = a.A2 / (2 * r);
  a.a6_over_r = a.A6 / r;
  a.a8_over_r = a.A8 / r;
  return a;
}

template <class P>
SwingCoefficients swing_coefficients(const P& p) {
  const double r = p.R, l1r = p.l1 / r, lb = (p.l1 - p.b1) / r;
  SwingCoefficients b{};
  b.B1 = p.m1 * lb * lb + p.m0 * (l1r * l1r + 1) + p.I1 / (r * r);
  b.B2 = 2 * p.m0 * l1r;
  b.B3 = p.m2 * (p.l2 - p.b2) * (p.l2 - p.b2) + p.I2 + (p.m1 + p.m0) * p.l2 * p.l2;
  b.B4 = (p.m1 * lb + p.m0 * l1r) * p.l2;
  b.B5 = p.m0 * p.l2;
  b.B6 = p.m1 * lb + p.m0 * l1r;
  b.B7 = p.m2 * (p.l2 - p.b2) + (p.m1 + p.m0) * p.l2;
  b.R = r;
  b.beta = p.beta;
  b.inv_R = 1 / r;
  b.b2_over_2r = b.B2 / (2 * r);
  b.b4_over_r = b.B4 / r;
  b.b6_g = b.B6 * p.g;
  b.b7_g = b.B7 * p.g;
  return b;
}

// q = [d1, theta2, theta3]
inline void stance_dynamics(const StanceCoefficients& a, const Eigen::Vector3d& q, const Eigen::Vector3d& qd, Eigen::Matrix3d& H,
                            Eigen::Vector3d& c, Eigen::Vector3d& G) {
  const double phi = a.beta + q(0) * a.inv_R, th2 = q(1), th3 = q(2);
  const double sp = std::sin(phi), cp = std::cos(phi);
  const double s2 = std::sin(th2), c2 = std::cos(th2);
  const double s3 = std::sin(th3), c3 = std::cos(th3);
  const double sp2 = std::sin(phi - th2), cp2 = std::cos(phi - th2);
  const double sp3 = std::sin(phi - th3), cp3 = std::cos(phi - th3);
  const double s23 = std::sin(th2 - th3), c23 = std::cos(th2 - th3);
  const double v1 = qd(0) * qd(0), v2 = qd(1) * qd(1), v3 = qd(2) * qd(2);
  H(0, 0) = a.A1 + a.A2 * cp;
  H(0, 1) = H(1, 0) = a.A5 * c2 + a.A6 * cp2;
  H(0, 2) = H(2, 0) = a.A7 * c3 + a.A8 * cp3;
  H(1, 1) = a.A3;
  H(1, 2) = H(2, 1) = a.A9 * c23;
  H(2, 2) = a.A4;
  c(0) = -a.a2_over_2r * sp * v1 + (a.A6 * sp2 - a.A5 * s2) * v2 + (a.A8 * sp3 - a.A7 * s3) * v3;
  c(1) = -a.a6_over_r * sp2 * v1 + a.A9 * s23 * v3;
  c(2) = -a.a8_over_r * sp3 * v1 - a.A9 * s23 * v2;
  G(0) = -a.a2_half_g * sp;
  G(1) = -a.a5_g * s2;
  G(2) = -a.a7_g * s3;
}

// q = [d1, theta2] of the swing leg, hip fixed
inline void swing_dynamics(const SwingCoefficients& b, const Eigen::Vector2d& q, const Eigen::Vector2d& qd, Eigen::Matrix2d& H,
                           Eigen::Vector2d& c, Eigen::Vector2d& G) {
  const double phi = b.beta + q(0) * b.inv_R, th2 = q(1);
  const double sp = std::sin(phi), cp = std::cos(phi);
  const double s2 = std::sin(th2), c2 = std::cos(th2);
  const double sp2 = std::sin(phi - th2), cp2 = std::cos(phi - th2);
  const double v1 = qd(0) * qd(0), v2 = qd(1) * qd(1);
  H(0, 0) = b.B1 + b.B2 * cp;
  H(0, 1) = H(1, 0) = b.B4 * cp2 + b.B5 * c2;
  H(1, 1) = b.B3;
  c(0) = -b.b2_over_2r * sp * v1 + (b.B4 * sp2 - b.B5 * s2) * v2;
  c(1) = -b.b4_over_r * sp2 * v1;
  G(0) = b.b6_g * sp;
  G(1) = b.b7_g * s2;
}

}  // namespace bipedgen::paper
