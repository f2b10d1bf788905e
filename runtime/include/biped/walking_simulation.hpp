#pragma once
// The planned walk replayed in MuJoCo with real contacts: a planar floating
// robot (root slides x, z and the torso's pitch), two legs of hip, knee and
// rolling foot (a slide and a hinge tied by the equality d = R theta), box
// feet on a plane. Each actuated joint (hips, knees, racks) follows the plan:
// feed-forward by floating-base inverse dynamics at the planned state (with
// the feet's wrenches split as kappa intends), plus PD feedback. The centre
// of pressure comes from the contact forces at every step. (Work in progress:
// the robot does not yet walk the planned steps; see README.)
#include <string>
#include <vector>

#include "biped/walk.hpp"

namespace biped {

struct SimulationOptions {
  bool torso_fixed = false;   // ablation: hold the torso at its start angle (no ZMP correction)
  bool feed_forward = true;   // the planned torques, mapped onto the actuated joints
  double timestep = 0.0005;
  double kp = 4000, kd = 80;          // hips and knees: N m / rad, N m s / rad
  double kp_rack = 20000, kd_rack = 400;  // racks: N / m, N s / m
};

struct SimulationSample {
  double t, cop_x, zmp_planned, torso, torso_planned, hip_height, normal_force;
};

struct SimulationResult {
  std::vector<SimulationSample> samples;
  bool fell = false;
  double fell_at = 0;
  int steps_completed = 0;
  double cop_error_rms = 0, cop_error_max = 0;  // m, simulated COP against the planned ZMP (samples with contact)
  double cop_margin_min = 0;                     // m, COP to the support polygon's edge (> 0 inside)
  double foot_slip_max = 0;                      // m, drift of a stance foot during its stance
  double rolling_violation_max = 0;              // m, |rack - R (level + beta)|
  std::vector<std::vector<double>> stick_frames; // x, z of torso tip, hip, knees, circle centres, soles per 0.1 s
};

// The MJCF of the floating robot, from the parameter file.
std::string walker_mjcf(const ParameterSet& robot, const GaitSpec& gait, const SimulationOptions& options);
SimulationResult simulate_walk(const ParameterSet& robot, const Walk& walk, const SimulationOptions& options);

}  // namespace biped
