#pragma once
// The gait file (YAML): every key is validated; a problem is an InputError
// naming the file, the key and the line.
#include <string>

#include "biped/planning/gait_spec.hpp"
#include "bipedgen/common/input_error.hpp"

namespace biped {

using GaitError = bipedgen::InputError;

GaitSpec load_gait(const std::string& path);
GaitSpec parse_gait(const std::string& yaml_text, const std::string& name);

}  // namespace biped
