#pragma once
// The robot's parameters as a parameter file gives them (name -> value, for messages and the
// Python module; SI units, radians), and the generated models' typed Params from them, which the
// runtime reads: no runtime code looks a parameter up by a name it typed.
#include <map>
#include <string>

#include "bipedgen/paper_biped/parameters.hpp"

namespace biped {

namespace robot_model = bipedgen::paper_biped;

struct ParameterSet {
  std::string file;  // where they were read (named in messages)
  std::map<std::string, double> values;
};

// Every name of the emitted Params must be in `values` (the parameter file reader checks it); S
// another scalar (a SIMD pack) takes each value as it takes a double.
template <class S = double>
robot_model::Params<S> params_of(const ParameterSet& p) {
  return robot_model::make_params<S>([&](const char* name) { return S(p.values.at(name)); });
}

}  // namespace biped
