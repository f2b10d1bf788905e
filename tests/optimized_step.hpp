#pragma once
// `biped optimize` on a bundled problem file, and the step it writes read back as the replay
// reads it (within the robot's limits): what the MuJoCo re-checks of the optimiser start from.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "biped/io/parameter_file.hpp"
#include "biped/io/plan_file.hpp"
#include "biped/io/problem_file.hpp"
#include "run_command.hpp"

namespace test {

struct OptimizedStep {
  biped::ProblemSpec problem;
  biped::PlannedStep step;
};

// runtime/config/<problem_name> solved into dir (which keeps gait.csv and the rest).
inline OptimizedStep optimize_bundled(const std::string& problem_name, const std::filesystem::path& dir) {
  const std::string problem_file = std::string(BIPED_CONFIG_DIR) + "/" + problem_name;
  const CommandResult r = run_command(std::string(BIPED_EXE) + " optimize --params " + BIPED_ROBOT_FILE + " --problem " + problem_file +
                                      " --out " + dir.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  biped::ProblemSpec problem = biped::load_problem(problem_file);
  biped::PlannedStep step = biped::read_planned_step((dir / "gait.csv").string(),
                                                     biped::PlanLimits(biped::load_parameters(BIPED_ROBOT_FILE), problem.sole_length));
  return {std::move(problem), std::move(step)};
}

}  // namespace test
