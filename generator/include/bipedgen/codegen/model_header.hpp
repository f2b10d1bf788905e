#pragma once
// Writes the C++ header of one model: Params, Constants (hoisted
// parameter-only subexpressions), and allocation-free, branch-free functions
// of (constants, q, q', q'') templated on the scalar type.
#include <string>

#include "bipedgen/lagrange.hpp"
#include "bipedgen/robot_description.hpp"

namespace bipedgen::codegen {

struct HeaderOptions {
  bool plain = false;             // no CSE, no hoisting: the expressions as derived
  std::string model_file_name;    // named in the banner (no directories: deterministic)
};

std::string model_header(const RobotDescription& robot, const Mechanics& mechanics, const HeaderOptions& options);

// File name of the header for a model: "<model>.hpp" or "<model>_plain.hpp".
std::string header_file_name(const std::string& model, bool plain);

}  // namespace bipedgen::codegen
