#pragma once
// The parameter file (YAML) whose keys are exactly the paper's symbols (m0 m1
// m2 m m3 I1 I2 I3 b1 b2 b3 l1 l2 R beta g; SI units, radians). A missing or
// unknown key, a non-number, or a non-positive mass, inertia, length or
// gravity is a ParameterError naming the file, the key and the line.
#include <string>

#include "biped/planning/robot_parameters.hpp"
#include "bipedgen/common/input_error.hpp"

namespace biped {

// Every problem with a parameter file is an InputError naming file, key and line.
using ParameterError = bipedgen::InputError;

ParameterSet load_parameters(const std::string& path);
ParameterSet parse_parameters(const std::string& yaml_text, const std::string& name);

}  // namespace biped
