#pragma once
// What the replay of a generic walker's step in MuJoCo is asked (options) and gives (the record
// and its measures), apart from MuJoCo itself (walker_replay.hpp) for the writers and the CLI.
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace biped {

struct WalkerReplayOptions {
  int steps = 10;
  double timestep = 0.0005;      // s
  double bandwidth = 30;         // rad/s: the virtual constraints' natural frequency
  double friction = 0.6;         // the feet on the floor
  double contact_timeconst = 0;  // s, MuJoCo's solref[0] for the feet (0: 4 timesteps)
  double sample_period = 0.005;  // s, between rows of the record
  double landing_depth = 0.005;  // m, how far below the floor the swing foot aims at the step's end
};

struct WalkerReplaySample {
  double t = 0;
  int step = 0;
  Eigen::VectorXd q;  // the floating view's coordinates (base at the first stance foot)
  Eigen::VectorXd u;  // the motors' torques, in the pinned view's order for the leg then standing
  double phase = 0, output_error = 0;
};

struct WalkerReplay {
  std::vector<std::string> coordinates, motors;
  std::vector<WalkerReplaySample> samples;
  int steps_walked = 0;  // touch-downs
  bool fell = false;
  double fell_at = 0;
  double distance = 0;          // the stance foot's travel over the steps walked (m)
  double duration = 0;          // s
  double torque_max = 0;        // N m
  double output_error_rms = 0;  // rad, the virtual constraints' outputs over the replay
  std::vector<double> step_periods, step_lengths;
};

}  // namespace biped
