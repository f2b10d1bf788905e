#pragma once
// biped simulate --passive (docs/passive.md#the-mujoco-replay): the compass gait's period-one
// gait (biped passive's fixed point) replayed in MuJoCo with no torque, on the generated
// floating view's MJCF with its floor turned to the slope.
//
// The point feet: the knee-less compass gait's swing foot passes through the ground behind the
// stance foot, until the legs cross (docs/passive.md). A foot's contact is therefore off from the
// moment it leaves the ground behind the other foot until it is in front of it along the slope;
// the other foot (the stance foot) keeps its contact. The heel strike is the armed swing foot's
// first contact; the feet swap roles there.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "biped/passive/passive_walk.hpp"

namespace biped::passive {

struct ReplayOptions {
  int steps = 10;                   // heel strikes to walk
  double timestep = 5e-5;           // s
  double contact_timeconst = 5e-4;  // s, the feet's solref (at least 2 timesteps are used)
  double contact_dampratio = 1;     // solref's damping ratio: critical
  double friction = 1;              // the feet's and the floor's sliding friction
  double foot_radius = 1e-4;        // m: the generated MJCF's foot spheres (1 cm) shrunk to this radius at the same foot point
  bool gate_swing_contact = true;   // false: the swing foot's contact stays on (the scuff trips the walker)
  double sample_period = 1e-3;      // s, the CSV's rows
};

// One heel strike: when, the step (from the last heel strike, or from the start), and the state
// just after it in the model's coordinates (the struck foot the stance foot; single_support order).
struct ReplayStep {
  double t = 0;                // the first timestep with the struck foot's contact
  double period = 0;           // s since the last heel strike (the first: since the start, the fixed point)
  double length = 0;           // m along the slope from the old stance foot to the new one
  State after;                 // angles at the strike, rates when the impact is over (impact_duration later)
  double impact_duration = 0;  // s, until the struck foot no longer moves into the slope (at 1 % of its speed at the strike)
  int stance_foot = 0;         // which geom (0: the generated foot_st, 1: foot_sw) is the stance foot after the strike
};

struct ReplaySample {
  double t = 0;
  State x;                     // the model's coordinates, the current stance foot's leg as th_st
  int stance_foot = 0;         // the geom holding the stance foot's role (0: foot_st, 1: foot_sw)
  double hip_height = 0;       // above the slope, m
  double swing_clearance = 0;  // the swing foot's point above the slope, m (< 0 behind the stance foot: the scuff)
  double normal_force = 0;     // the stance foot's contact, N
};

struct PassiveReplay {
  std::vector<ReplayStep> steps;
  std::vector<ReplaySample> samples;
  bool fell = false;
  double fell_at = 0;
  std::string fell_why;
  double stance_slip_max = 0;      // m along the slope: how far a stance foot moved while it was the stance foot
  double stance_airborne_max = 0;  // s: the longest the stance foot was off the ground (the hop after a heel strike)
  double scuff_depth_max = 0;      // m: the deepest the (contact-less) swing foot went below the slope
  double armed_clearance_min = 0;  // m: the least clearance of the armed swing foot before its heel strike
};

// The replay from the fixed point (state just after heel strike) on the slope (rad).
PassiveReplay replay_passive(const Params& p, double slope_rad, const State& fixed_point, const ReplayOptions& options);

}  // namespace biped::passive
