#pragma once
// The walk's figures, rendered by gnuplot as SVG and PNG: joint variables over
// one step with the phases marked (the paper's Fig. 5), the swing-foot path
// (Fig. 6), theta3 from the paper's three marching starts and the periodic
// solution (Fig. 9), the ZMP against the sole edges, the torques, and a
// stick-figure strip of the walk.
#include <string>
#include <vector>

#include "biped/planning/walk.hpp"

namespace biped {

// Returns the files written; none (and a warning on stderr) without gnuplot.
std::vector<std::string> render_plots(const Walk& walk, const std::string& directory);

}  // namespace biped
