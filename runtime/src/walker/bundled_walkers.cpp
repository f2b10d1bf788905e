#include "biped/walker/bundled_walkers.hpp"

#include "biped/walker/walk_optimizer.hpp"
#include "bipedgen/rabbit/models.hpp"

namespace biped {

namespace {

template <class View>
BundledWalker walker_of(std::string parameter_file, std::string problem_file) {
  return {View::robot, std::move(parameter_file), std::move(problem_file),
          [](const InputText& parameters, const InputText& problem, const std::function<std::string()>& log_file) {
            const Robot<View> robot = parse_robot<View>(parameters.text, parameters.name);
            const std::vector<std::string> names(View::coordinate_names, View::coordinate_names + View::dof);
            const WalkProblem spec = parse_walk_problem(problem.text, problem.name, names);
            return optimize_walk(robot, spec, log_file());
          }};
}

}  // namespace

const std::vector<BundledWalker>& bundled_walkers() {
  static const std::vector<BundledWalker> walkers = {
      walker_of<bipedgen::rabbit::single_support::Traits>("rabbit.yaml", "rabbit_walk.yaml"),
  };
  return walkers;
}

const BundledWalker* find_bundled_walker(const std::string& name) {
  for (const BundledWalker& w : bundled_walkers())
    if (w.name == name) return &w;
  return nullptr;
}

}  // namespace biped
