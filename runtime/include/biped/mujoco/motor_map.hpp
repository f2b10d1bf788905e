#pragma once
// The paper's generalized forces on the walker's six motors. The motors'
// rates are linear in the paper's rates and the pitch psi of the sole that is
// not the base (the swing sole, or the rear one in double support):
//   hip = th2 - th3, knee = phi - th2 (phi = beta + d1/R), gear = psi - phi
// (the base sole's psi is 0), so by the power balance A^T tau = [Q; Q_psi].
// Q_psi is the force on psi, which the paper's model leaves implicit (it
// keeps its soles level by fiat): see level_keeping_force.
#include <Eigen/Core>

#include "biped/planning/lower_body.hpp"

namespace biped {

// generalized: physical legs' order [d1L th2L th3 d1R th2R]; the result in kWalkerActuated order
Eigen::Matrix<double, 6, 1> motor_torques(const RobotGeometry& robot, const Q& generalized, double psi_force, bool left_stance);

// Turning a sole by psi about its gear (the rack following by R psi) lifts its centre and
// its mass by d1 psi: Q_psi = (m0 (y'' + g) - Fz) d1 + I psi'', Fz the floor's push on it.
double level_keeping_force(double m0, double g, double sole_vertical_acceleration, double floor_force, double d1, double sole_inertia,
                           double psi_acceleration);

}  // namespace biped
