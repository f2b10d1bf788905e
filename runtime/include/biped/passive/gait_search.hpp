#pragma once
// Finding the period-one gait of `biped passive` at one slope, as a library call shared by the CLI
// (--slope, --slope-sweep) and the Python module: Newton from a guess, or from the walker's default
// guesses in turn (docs/passive.md).
#include <optional>
#include <string>

#include "biped/passive/passive_walk.hpp"

namespace biped::passive {

// The gait at slope_deg (degrees; the gait's slope_deg is set to it), from `guess` or else from the
// default guesses; nullopt with why when Newton does not converge.
std::optional<Gait> find_gait(const Params& p, double slope_deg, const std::optional<Section>& guess, std::string& why);

// biped passive --slope: the slope checked (in [0, 45) degrees) and the gait found; an InputError
// otherwise, naming the guess's file (guess_file; "" for the default guesses).
Gait passive_gait(const Params& p, double slope_deg, const std::optional<Section>& guess, const std::string& guess_file);

}  // namespace biped::passive
