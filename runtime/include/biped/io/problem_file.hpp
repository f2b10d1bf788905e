#pragma once
// The problem file of `biped optimize` (YAML): every key validated; a problem
// is an InputError naming the file, the key and the line.
#include <string>

#include "biped/optimize/problem_spec.hpp"

namespace biped {

ProblemSpec load_problem(const std::string& path);
ProblemSpec parse_problem(const std::string& yaml_text, const std::string& name);

}  // namespace biped
