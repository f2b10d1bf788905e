#pragma once
// The planar MuJoCo walker's joints from the paper's coordinates, and back.
// The walker has one degree of freedom per leg more than the paper's model:
// the pitch psi of each foot (the paper keeps both soles flat, psi = 0).
//   root: x, z of the hip, pitch = th3; per leg: hip = th2 - th3,
//   knee = phi - th2 (phi = beta + d1/R, the shank), level = psi - phi,
//   rack = R psi - d1 (the rolling equality rack = R (level + beta)).
#include <array>
#include <span>

#include "biped/planning/lower_body.hpp"

namespace biped {

// qpos and qvel of the walker coincide (only slides and hinges).
enum WalkerJoint { root_x, root_z, root_pitch, hipL, kneeL, levelL, rackL, hipR, kneeR, levelR, rackR, kWalkerJoints };
using WalkerVector = std::array<double, kWalkerJoints>;
// MuJoCo's qpos or qvel of the walker (a C array of kWalkerJoints entries) as a span.
inline std::span<const double> walker_state(const double* mujoco_array) { return {mujoco_array, static_cast<size_t>(kWalkerJoints)}; }

// The motors: hips, knees and each shank's rolling gear (the level hinge; the rack follows
// through the equality). Driving the rack instead makes the light foot a fast unstable mode
// of the torque-controlled stance leg (the soft equality then carries the whole ankle torque).
inline constexpr std::array<int, 6> kWalkerActuated = {hipL, kneeL, levelL, hipR, kneeR, levelR};

// The paper's coordinates of the physical legs plus the feet's pitches.
struct WalkerCoordinates {
  Q q = Q::Zero();
  double psiL = 0, psiR = 0;
};

// The paper's own case: both soles level.
inline WalkerCoordinates level_soles(const Q& q) {
  WalkerCoordinates c;
  c.q = q;
  return c;
}

struct WalkerFrame {
  bool left_stance;  // the stance sole carries the chain (on the ground, flat)
  double sole_x;     // world x of the stance sole centre
};

// The pose with the stance sole flat at (sole_x, 0); its own psi is ignored.
WalkerVector walker_pose(const FullConstants& k, const RobotGeometry& robot, const WalkerCoordinates& c, const WalkerFrame& frame);

// The inverse on the joints alone (no root position): the coordinates of a measured pose,
// and, since the map is linear in the joints, of a measured velocity (offsets dropped).
WalkerCoordinates measured_coordinates(const RobotGeometry& robot, const double* qpos);
WalkerCoordinates measured_rates(const RobotGeometry& robot, const double* qvel);

// d^2/dt^2 walker_pose along the motion with these rates and accelerations
// (central differences on the map; the map is smooth and cheap).
WalkerVector walker_acceleration(const FullConstants& k, const RobotGeometry& robot, const WalkerCoordinates& c,
                                 const WalkerCoordinates& rate, const WalkerCoordinates& acceleration, const WalkerFrame& frame);
WalkerVector walker_velocity(const FullConstants& k, const RobotGeometry& robot, const WalkerCoordinates& c, const WalkerCoordinates& rate,
                             const WalkerFrame& frame);

}  // namespace biped
