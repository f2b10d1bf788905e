#pragma once
// double_support.csv beside an optimised step's gait.csv: the floor's force on the rear sole
// at each double-support node (time, rear_fx, rear_fy, rear_moment: N, N, N m about the sole's
// centre, the stance frame's axes, the moment counter-clockwise, i.e. the rear sole's centre
// of pressure rear_moment / rear_fy ahead of its centre), which gait.csv's columns do not carry
// (its kappa is the normal force's split only).
#include <Eigen/Core>

#include <string>
#include <vector>

namespace biped {

struct RearSoleForce {
  double t;
  Eigen::Vector3d force;  // Fx, Fy, M
};

std::string double_support_csv(const std::vector<RearSoleForce>& rows);

}  // namespace biped
