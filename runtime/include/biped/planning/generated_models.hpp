#pragma once
// The generated models of the paper's robot (<bipedgen/paper_biped/models.hpp>)
// for a parameter set. Their names, sizes and functions are the generator's
// Traits; nothing here restates them.
#include "biped/planning/robot_parameters.hpp"
#include "bipedgen/paper_biped/models.hpp"

namespace biped {

using StanceTorso = bipedgen::paper_biped::stance_torso::Traits;
using Swing = bipedgen::paper_biped::swing::Traits;
using FullSingleSupport = bipedgen::paper_biped::full_ss::Traits;

// The constants of a generated model (by its Traits) for a parameter set.
template <class Traits>
typename Traits::template Constants<double> constants_of(const ParameterSet& p) {
  return Traits::constants(params_of(p));
}

}  // namespace biped
