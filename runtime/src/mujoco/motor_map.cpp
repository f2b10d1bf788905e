#include "biped/mujoco/motor_map.hpp"

#include <Eigen/LU>
#include <array>

namespace biped {

Eigen::Matrix<double, 6, 1> motor_torques(const RobotGeometry& robot, const Q& generalized, double psi_force, bool left_stance) {
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();  // rows: motors; columns: d1L th2L th3 d1R th2R psi
  const double r = 1 / robot.R;
  constexpr std::array<std::array<int, 2>, 2> kLegs = {{{d1L, th2L}, {d1R, th2R}}};  // (d1, th2) of the left, then the right leg
  int row = 0;
  for (const auto& [d1, th2] : kLegs) {
    A(row, th2) = 1, A(row, th3) = -1;         // hip
    A(row + 1, d1) = r, A(row + 1, th2) = -1;  // knee
    A(row + 2, d1) = -r;                       // gear
    row += 3;
  }
  A(left_stance ? 5 : 2, 5) = 1;  // the non-base sole's pitch
  Eigen::Matrix<double, 6, 1> rhs;
  rhs << generalized, psi_force;
  return A.transpose().partialPivLu().solve(rhs);
}

double level_keeping_force(double m0, double g, double sole_vertical_acceleration, double floor_force, double d1, double sole_inertia,
                           double psi_acceleration) {
  return (m0 * (sole_vertical_acceleration + g) - floor_force) * d1 + sole_inertia * psi_acceleration;
}

}  // namespace biped
