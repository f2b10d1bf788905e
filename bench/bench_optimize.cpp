// The gait optimiser (IPOPT on the generated full_ss model) on the bundled 0.7 m/s problem: a cold
// solve, and a warm one from the solved 0.65 m/s step (as a speed sweep does), each with MUMPS
// ordering the KKT systems by AMD (what biped optimize uses) and by its own automatic choice (the
// peer: IPOPT's default). IPOPT's logs go to the temporary folder.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "biped/io/parameter_file.hpp"
#include "biped/io/problem_file.hpp"
#include "biped/optimize/gait_optimizer.hpp"

namespace {

std::string log_file(const char* name) { return (std::filesystem::temp_directory_path() / name).string(); }

void solve_cold(benchmark::State& state, biped::KktOrdering ordering) {
  const biped::ParameterSet robot = biped::load_parameters(BIPEDGEN_ROBOT_FILE);
  const biped::ProblemSpec problem = biped::load_problem(BIPEDGEN_PROBLEM_FILE);
  int iterations = 0;
  for (auto _ : state) iterations = biped::optimise_gait(robot, problem, log_file("bench_optimize_cold.log"), {}, ordering).iterations;
  state.counters["ipopt_iterations"] = iterations;
}

void solve_warm(benchmark::State& state, biped::KktOrdering ordering) {
  const biped::ParameterSet robot = biped::load_parameters(BIPEDGEN_ROBOT_FILE);
  const biped::ProblemSpec problem = biped::load_problem(BIPEDGEN_PROBLEM_FILE);
  biped::ProblemSpec slower = problem;
  slower.speed = 0.65;
  const biped::OptimisedGait neighbour = biped::optimise_gait(robot, slower, log_file("bench_optimize_neighbour.log"), {}, ordering);
  const biped::NlpPoint start = biped::warm_start(neighbour, problem);
  int iterations = 0;
  for (auto _ : state) iterations = biped::optimise_gait(robot, problem, log_file("bench_optimize_warm.log"), start, ordering).iterations;
  state.counters["ipopt_iterations"] = iterations;
}

}  // namespace

BENCHMARK_CAPTURE(solve_cold, amd, biped::KktOrdering::amd)
    ->Name("optimize/cold_amd")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(4)
    ->Repetitions(3);
BENCHMARK_CAPTURE(solve_cold, automatic, biped::KktOrdering::mumps_automatic)
    ->Name("optimize/cold_mumps_automatic")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(4)
    ->Repetitions(3);
BENCHMARK_CAPTURE(solve_warm, amd, biped::KktOrdering::amd)
    ->Name("optimize/warm_amd")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(6)
    ->Repetitions(3);
BENCHMARK_CAPTURE(solve_warm, automatic, biped::KktOrdering::mumps_automatic)
    ->Name("optimize/warm_mumps_automatic")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(6)
    ->Repetitions(3);
