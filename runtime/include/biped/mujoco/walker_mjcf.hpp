#pragma once
// The MJCF of the planar floating walker, from the parameter file: the root
// at the hip (slides x, z and the torso's pitch; the torso carries the hip
// point mass), per leg thigh, shank and a foot body at the shank's circle
// centre whose hinge (level) and slide (rack) are tied by the rolling
// equality rack = R (level + beta), and a box sole of the gait's length.
#include <array>
#include <memory>
#include <string>

#include "biped/mujoco/mujoco_calls.hpp"
#include "biped/planning/gait_spec.hpp"
#include "biped/planning/robot_parameters.hpp"

struct mjModel_;
struct mjData_;

namespace biped {

struct WalkerContact {
  double timestep = 0.0005;          // s
  double sole_thickness = 0.02;      // m
  double contact_timeconst = 0.001;  // s, the soles' contact solref (at least 2 timesteps are used)
};

std::string walker_mjcf(const ParameterSet& robot, const GaitSpec& gait, const WalkerContact& contact);

// The foot's rotational inertia in the walker (a plate of the sole's length; the paper's foot has none).
double sole_inertia(const ParameterSet& robot, const GaitSpec& gait);

// The walker compiled by MuJoCo (from memory); throws with MuJoCo's message if it does not load.
ModelHandle load_walker(const ParameterSet& robot, const GaitSpec& gait, const WalkerContact& contact);

// The centre of a foot body's sole (world x, y, z): R below the foot frame, along the foot's own z axis.
std::array<double, 3> sole_centre(const mjData_* d, int foot_body, double R);

}  // namespace biped
