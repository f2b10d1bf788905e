#pragma once
// The optimised step's figures, as `biped gait` draws the scripted walk's (SVG and PNG, by
// gnuplot): joint variables over the step, the swing sole's path, the torso angle, the centre
// of pressure against the sole and its margin, the torques against their limits, and a
// stick-figure strip of two steps (the second with the legs swapped). The curves are drawn
// through the nodes, each node marked: the path constraints hold there.
#include <string>
#include <vector>

#include "biped/optimize/gait_optimizer.hpp"

namespace biped {

// Returns the files written; none (and a warning on stderr) without gnuplot.
std::vector<std::string> render_optimised_plots(const OptimisedGait& gait, const FullConstants& k, const std::string& directory);

}  // namespace biped
