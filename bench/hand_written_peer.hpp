#pragma once
// The strongest hand-written peer of the benchmark: the paper's closed forms
// (3.1.1, 3.1.2; the A_k, B_k of paper_closed_form.hpp, precomputed once per
// robot) written the way an engineer who knows the tricks would write them:
// one sin/cos pair per absolute link angle (beta + theta1, theta2, theta3),
// every other angle (beta + theta1 - theta2, ...) by the angle-difference
// identities, and the printed C q' simplified by hand: in row 1 of C q' the
// A5 terms (and B5 in the swing's row 1) cancel and are left out, the products
// shared between rows are formed once, and 1/R is applied to d1'^2 once.
#include <Eigen/Core>
#include <cmath>

#include "paper_closed_form.hpp"

namespace bipedgen::hand {

// sin and cos of a - b from those of a and b
struct AngleDifference {
  double s, c;
  AngleDifference(double sa, double ca, double sb, double cb) : s(sa * cb - ca * sb), c(ca * cb + sa * sb) {}
};

// q = [d1, theta2, theta3]
inline void stance_dynamics(const paper::StanceCoefficients& a, const Eigen::Vector3d& q, const Eigen::Vector3d& qd, Eigen::Matrix3d& H,
                            Eigen::Vector3d& c, Eigen::Vector3d& G) {
  const double phi = a.beta + q(0) * a.inv_R;  // the stance shank's absolute angle beta + theta1
  const double sp = std::sin(phi), cp = std::cos(phi);
  const double s2 = std::sin(q(1)), c2 = std::cos(q(1));
  const double s3 = std::sin(q(2)), c3 = std::cos(q(2));
  const AngleDifference p2(sp, cp, s2, c2), p3(sp, cp, s3, c3), d23(s2, c2, s3, c3);
  const double v1 = qd(0) * qd(0), v2 = qd(1) * qd(1), v3 = qd(2) * qd(2), v1_over_r = v1 * a.inv_R;
  const double a6_sp2 = a.A6 * p2.s, a8_sp3 = a.A8 * p3.s, a9_s23 = a.A9 * d23.s;
  H(0, 0) = a.A1 + a.A2 * cp;
  H(0, 1) = H(1, 0) = a.A5 * c2 + a.A6 * p2.c;
  H(0, 2) = H(2, 0) = a.A7 * c3 + a.A8 * p3.c;
  H(1, 1) = a.A3;
  H(1, 2) = H(2, 1) = a.A9 * d23.c;
  H(2, 2) = a.A4;
  c(0) = -a.a2_over_2r * sp * v1 + (a6_sp2 - a.A5 * s2) * v2 + (a8_sp3 - a.A7 * s3) * v3;
  c(1) = a9_s23 * v3 - a6_sp2 * v1_over_r;
  c(2) = -(a9_s23 * v2 + a8_sp3 * v1_over_r);
  G(0) = -a.a2_half_g * sp;
  G(1) = -a.a5_g * s2;
  G(2) = -a.a7_g * s3;
}

// q = [d1, theta2] of the swing leg, hip fixed
inline void swing_dynamics(const paper::SwingCoefficients& b, const Eigen::Vector2d& q, const Eigen::Vector2d& qd, Eigen::Matrix2d& H,
                           Eigen::Vector2d& c, Eigen::Vector2d& G) {
  const double phi = b.beta + q(0) * b.inv_R;  // the swing shank's absolute angle beta + theta1
  const double sp = std::sin(phi), cp = std::cos(phi);
  const double s2 = std::sin(q(1)), c2 = std::cos(q(1));
  const AngleDifference p2(sp, cp, s2, c2);
  const double v1 = qd(0) * qd(0), v2 = qd(1) * qd(1);
  const double b4_sp2 = b.B4 * p2.s;
  H(0, 0) = b.B1 + b.B2 * cp;
  H(0, 1) = H(1, 0) = b.B4 * p2.c + b.B5 * c2;
  H(1, 1) = b.B3;
  c(0) = -b.b2_over_2r * sp * v1 + (b4_sp2 - b.B5 * s2) * v2;
  c(1) = -b4_sp2 * v1 * b.inv_R;
  G(0) = b.b6_g * sp;
  G(1) = b.b7_g * s2;
}

}  // namespace bipedgen::hand
