#pragma once
// Prints the C++ headers of one model file (what they hold is decided by
// function_catalogue.hpp):
//   bipedgen/<robot>/parameters.hpp  Params, names, kinds, make_params (shared)
//   bipedgen/<robot>/<model>.hpp     Constants (hoisted parameter-only
//       subexpressions), allocation-free, branch-free functions of
//       (constants, q, q', q'') templated on the scalar type, index constants
//       and a Traits struct
//   bipedgen/<robot>/models.hpp      every model's header and their Traits as a type list
// <robot> is the model file's stem, which must be a C++ identifier.
#include <filesystem>
#include <string>
#include <vector>

#include "bipedgen/lagrange.hpp"
#include "bipedgen/robot_description.hpp"

namespace bipedgen::codegen {

struct HeaderOptions {
  bool plain = false;           // no CSE, no hoisting: the expressions as derived (a benchmark's twin)
  std::string model_file_name;  // named in the banner (no directories: deterministic)
};

std::string model_header(const RobotDescription& robot, const Mechanics& mechanics, const HeaderOptions& options);
std::string parameters_header(const RobotDescription& robot, const std::string& model_file_name);
std::string models_header(const std::vector<std::string>& models, const std::string& model_file_name);

// The namespace and include folder of a model file: its stem (paper_biped.yaml -> paper_biped);
// an InputError naming the file if the stem is not a C++ identifier.
std::string robot_namespace(const std::filesystem::path& model_file);
// File name of the header for a model: "<model>.hpp" or "<model>_plain.hpp".
std::string header_file_name(const std::string& model, bool plain);

}  // namespace bipedgen::codegen
