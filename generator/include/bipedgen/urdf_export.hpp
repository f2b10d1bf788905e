#pragma once
// `bipedgen urdf`: a model view as URDF (docs/urdf.md), from the same body tree as its MJCF
// (mjcf_tree.hpp): a massless link per joint of a body, the model file's bodies as links fixed at
// their centres of mass, the contacts as collision geometry, and each joint that follows one other
// (the rolling d = R theta) as URDF's <mimic>. MuJoCo reads it with the same joint names, so the
// view's qpos = A q + b (NAME.qpos.json) holds for it too.
#include <map>
#include <string>

#include "bipedgen/mjcf_tree.hpp"
#include "bipedgen/robot_description.hpp"

namespace bipedgen {

// An InputError naming the model file and the view when the tree has a joint tied to several
// others (a closed chain: URDF has no form for it).
std::string urdf_text(const MjcfTree& tree, const RobotDescription& robot, const std::map<std::string, double>& values);

}  // namespace bipedgen
