#pragma once
// Loads a robot description from a YAML model file (format: docs/model_file.md).
// Every problem is an InputError naming the file, the key and the line.
#include <string>

#include "bipedgen/robot_description.hpp"

namespace bipedgen {

RobotDescription load_robot(const std::string& path);
// Same, from text (tests); `name` is used as the file name in messages.
RobotDescription parse_robot(const std::string& yaml_text, const std::string& name);

}  // namespace bipedgen
