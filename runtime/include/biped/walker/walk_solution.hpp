#pragma once
// The step `biped optimize --robot NAME` found for a robot of the generic core, as plain data
// for the writers (walk_output.hpp) and the Python module: the nodes' states, the motors'
// torques, the floor's force on the stance foot and the swing foot's path, and the measures.
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace biped {

struct WalkSolution {
  std::string robot, model, problem_file, parameter_file;
  std::vector<std::string> coordinates, motors;  // the view's coordinates; the actuated ones, in u's order
  double speed = 0, step_length = 0, step_period = 0;
  double friction = 0;      // the problem's, of the stance foot on the floor
  double torque_limit = 0;  // the problem's, every motor (N m)
  std::vector<double> time;
  std::vector<Eigen::VectorXd> q, qd, qdd, u;
  std::vector<Eigen::Vector3d> reaction;    // the floor's force on the stance foot: Fx, Fy, moment about it
  std::vector<Eigen::Vector2d> swing_foot;  // x, y
  double cost = 0;                          // integral of |u|^2 over the step (N^2 m^2 s)
  double torque_max = 0;                    // largest |u| at a node (N m)
  double friction_needed = 0;               // largest |Fx| / Fy at a node
  double normal_force_min = 0;              // least Fy at a node (N)
  double swing_height_mid = 0;              // the swing foot's height at the middle node (m)
  double worst_violation = 0;               // of any constraint at the solution
  std::string worst_constraint;
  int iterations = 0;
  double solve_time_s = 0;
  std::vector<double> x;  // the decision vector (for a warm start)
};

}  // namespace biped
