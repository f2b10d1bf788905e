#pragma once
// The MJCF of a model view as C++ in its header: kQposNames, qpos_map() (qpos = A q + b) and
// mjcf(), which writes the document of mjcf_tree.hpp for one set of parameters.
#include <string>

#include "bipedgen/codegen/cpp_expression.hpp"
#include "bipedgen/mjcf_tree.hpp"

namespace bipedgen::codegen {

// names: the parameters' C++ text (m1 -> p.m1)
std::string mjcf_functions(const MjcfTree& tree, const SymbolNames& names);

}  // namespace bipedgen::codegen
