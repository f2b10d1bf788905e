#pragma once
// The robots of the generic core built into `biped` (`biped optimize --robot NAME`): each a
// generated view with its bundled parameter and problem files. The paper's robot is not among
// them: its optimiser is the paper's own (optimize/).
#include <functional>
#include <string>
#include <vector>

#include "biped/walker/walk_solution.hpp"

namespace biped {

// An input file's text and the name its messages give it (its path, or what it came from).
struct InputText {
  std::string text, name;
};

struct BundledWalker {
  std::string name;
  std::string parameter_file, problem_file;  // the bundled ones, under the config directory
  // Reads both (InputError naming file and key), then asks log_file() where IPOPT's log goes ("":
  // none; nothing is written before the input is read) and solves the step.
  std::function<WalkSolution(const InputText& parameters, const InputText& problem, const std::function<std::string()>& log_file)> optimize;
};

const std::vector<BundledWalker>& bundled_walkers();
// nullptr when no bundled walker has that name.
const BundledWalker* find_bundled_walker(const std::string& name);

}  // namespace biped
