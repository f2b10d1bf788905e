#include "biped/mujoco/walker_pose.hpp"

#include "bipedgen/paper_biped/full_ss.hpp"

namespace biped {
namespace {

struct LegJoints {
  double hip, knee, level, rack;
};

LegJoints leg_joints(const RobotGeometry& r, double d1, double th2, double th3, double psi) {
  const double phi = r.beta + d1 / r.R;
  return {th2 - th3, phi - th2, psi - phi, r.R * psi - d1};
}

WalkerCoordinates along(const WalkerCoordinates& c, const WalkerCoordinates& rate, const WalkerCoordinates& acc, double h) {
  WalkerCoordinates out;
  out.q = c.q + h * rate.q + 0.5 * h * h * acc.q;
  out.psiL = c.psiL + h * rate.psiL + 0.5 * h * h * acc.psiL;
  out.psiR = c.psiR + h * rate.psiR + 0.5 * h * h * acc.psiR;
  return out;
}

WalkerCoordinates from_joints(const RobotGeometry& r, const double* j, bool offsets) {
  WalkerCoordinates c;
  c.q(th3) = j[root_pitch];
  const auto leg = [&](int hip, int coordinate_d1, int coordinate_th2, double& psi) {
    const double th2 = j[root_pitch] + j[hip], phi = th2 + j[hip + 1];
    c.q(coordinate_th2) = th2;
    c.q(coordinate_d1) = r.R * (phi - (offsets ? r.beta : 0));
    psi = phi + j[hip + 2];
  };
  leg(hipL, d1L, th2L, c.psiL);
  leg(hipR, d1R, th2R, c.psiR);
  return c;
}

constexpr double kStep = 1e-4;  // s: truncation ~1e-8 relative, rounding ~1e-8

}  // namespace

WalkerVector walker_pose(const FullConstants& k, const RobotGeometry& robot, const WalkerCoordinates& c, const WalkerFrame& frame) {
  const Q local = frame.left_stance ? c.q : swap_legs(c.q);
  const bipedgen::paper_biped::full_ss::Points<double> points = bipedgen::paper_biped::full_ss::point_positions(k, local);
  WalkerVector j{};
  j[root_x] = points(0, 2) + frame.sole_x;  // column 2: the hip
  j[root_z] = points(1, 2);
  j[root_pitch] = c.q(th3);
  const LegJoints left = leg_joints(robot, c.q(d1L), c.q(th2L), c.q(th3), frame.left_stance ? 0 : c.psiL);
  const LegJoints right = leg_joints(robot, c.q(d1R), c.q(th2R), c.q(th3), frame.left_stance ? c.psiR : 0);
  j[hipL] = left.hip, j[kneeL] = left.knee, j[levelL] = left.level, j[rackL] = left.rack;
  j[hipR] = right.hip, j[kneeR] = right.knee, j[levelR] = right.level, j[rackR] = right.rack;
  return j;
}

WalkerCoordinates measured_coordinates(const RobotGeometry& robot, const double* qpos) { return from_joints(robot, qpos, true); }
WalkerCoordinates measured_rates(const RobotGeometry& robot, const double* qvel) { return from_joints(robot, qvel, false); }

WalkerVector walker_acceleration(const FullConstants& k, const RobotGeometry& robot, const WalkerCoordinates& c,
                                 const WalkerCoordinates& rate, const WalkerCoordinates& acceleration, const WalkerFrame& frame) {
  const WalkerVector ahead = walker_pose(k, robot, along(c, rate, acceleration, kStep), frame);
  const WalkerVector here = walker_pose(k, robot, c, frame);
  const WalkerVector behind = walker_pose(k, robot, along(c, rate, acceleration, -kStep), frame);
  WalkerVector a{};
  for (int i = 0; i < kWalkerJoints; ++i) a[i] = (ahead[i] - 2 * here[i] + behind[i]) / (kStep * kStep);
  return a;
}

WalkerVector walker_velocity(const FullConstants& k, const RobotGeometry& robot, const WalkerCoordinates& c, const WalkerCoordinates& rate,
                             const WalkerFrame& frame) {
  const WalkerCoordinates none;
  const WalkerVector ahead = walker_pose(k, robot, along(c, rate, none, kStep), frame);
  const WalkerVector behind = walker_pose(k, robot, along(c, rate, none, -kStep), frame);
  WalkerVector v{};
  for (int i = 0; i < kWalkerJoints; ++i) v[i] = (ahead[i] - behind[i]) / (2 * kStep);
  return v;
}

}  // namespace biped
