#pragma once
// What `biped optimize --robot NAME` is asked for on a robot of the generic core (a problem file
// such as runtime/config/rabbit_walk.yaml): one periodic step at a speed on point feet, the
// swing foot landing with zero velocity at the step length. Joints are named by the robot's own
// coordinates. SI units, radians.
#include <map>
#include <string>
#include <vector>

namespace biped {

struct WalkProblem {
  std::string file;                // where it was read (named in messages)
  double speed = 0;                // m/s
  double step_length = 0;          // m, stance foot to swing foot at touch-down; the step period is step_length / speed
  int intervals = 0;               // collocation intervals over the step (intervals + 1 nodes)
  double friction = 0;             // Coulomb coefficient of the stance foot on the floor
  double normal_force_min = 0;     // N, least normal force on the stance foot
  double swing_clearance = 0;      // m, least swing foot height at mid-step
  double torque_limit = 0;         // N m, every motor
  double rate_limit = 0;           // rad/s (m/s for a length), every coordinate
  std::vector<double> start_pose;  // the guess's pose at the step's start, one per coordinate (corrected to put the swing foot down)
  [[nodiscard]] double step_period() const { return step_length / speed; }
};

// Reads and checks a problem file for a robot with these coordinates (InputError naming the
// file, key and problem); parse_walk_problem reads the text of one (name: the file's, or what it came from).
WalkProblem load_walk_problem(const std::string& path, const std::vector<std::string>& coordinates);
WalkProblem parse_walk_problem(const std::string& text, const std::string& name, const std::vector<std::string>& coordinates);

}  // namespace biped
