#pragma once
// The figures of `biped optimize --robot NAME`, each as SVG and PNG (gnuplot, io/gnuplot_figures.hpp):
// walk_joints (each coordinate over the step), walk_torques (each motor's torque and its limit),
// walk_forces (the floor's force on the stance foot and the friction cone) and walk_swing_path
// (the swing foot's path); named by the robot's own coordinates.
#include <string>
#include <vector>

#include "biped/walker/walk_solution.hpp"

namespace biped {

// The files written (none without gnuplot).
std::vector<std::string> render_walk_plots(const WalkSolution& step, const std::string& directory);

}  // namespace biped
