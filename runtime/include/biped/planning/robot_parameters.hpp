#pragma once
// The robot's parameters by the paper's symbols (the names and kinds the
// generator emitted in <bipedgen/paper_biped/parameters.hpp>; SI units,
// radians), and the generated models' Params from them.
#include <map>
#include <string>

#include "bipedgen/paper_biped/parameters.hpp"

namespace biped {

namespace robot_model = bipedgen::paper_biped;

struct ParameterSet {
  std::string file;  // where they were read (named in messages)
  std::map<std::string, double> values;
  double operator()(const char* name) const { return values.at(name); }
};

inline robot_model::Params<double> params_of(const ParameterSet& p) { return robot_model::make_params<double>(p); }

}  // namespace biped
