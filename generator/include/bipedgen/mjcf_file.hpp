#pragma once
// `bipedgen mjcf`: a model view's MJCF and its qpos map for one parameter file, evaluated by the
// generator itself (no compiled header needed): the same document as the header's mjcf().
#include <map>
#include <string>

#include "bipedgen/mjcf_tree.hpp"
#include "bipedgen/robot_description.hpp"

namespace bipedgen {

// A parameter file's values for this robot: keys exactly its parameters, each within its kind's
// range (common's read_parameter_values, as the runtime reads them) and every parameter
// constraint holding; an InputError otherwise.
std::map<std::string, double> load_parameter_values(const std::string& path, const RobotDescription& robot);

// The MJCF text, and {"qpos_names": [...], "A": [[...]], "b": [...]}.
std::string mjcf_text(const MjcfTree& tree, const RobotDescription& robot, const std::map<std::string, double>& values);
std::string qpos_json(const MjcfTree& tree, const RobotDescription& robot, const std::map<std::string, double>& values);

}  // namespace bipedgen
