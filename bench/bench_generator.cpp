// The generator end to end, in process: load the model and the printed
// formulas, derive all models, check the paper, emit every header.
#include <benchmark/benchmark.h>

#include "bipedgen/codegen/model_header.hpp"
#include "bipedgen/lagrange.hpp"
#include "bipedgen/model_file.hpp"
#include "bipedgen/paper_check.hpp"
#include "bipedgen/printed_formulas.hpp"

namespace {

// The views on the ground (stance_torso, swing, full_ss): the floating view, which the SymPy peer
// has no counterpart of, is left out so that the ratios compare the same work as before it.
void derive_and_emit_all(const bipedgen::RobotDescription& robot) {
  const bipedgen::TrigRing ring = robot.ring();
  for (const bipedgen::ModelView& v : robot.models) {
    if (!v.base.empty()) continue;
    const bipedgen::Mechanics m = bipedgen::derive_mechanics(bipedgen::build_kinematics(robot, v.name, ring));
    const std::string header = bipedgen::codegen::model_header(robot, m, {false, "paper_biped.yaml"});
    benchmark::DoNotOptimize(header.data());
  }
}

void generator_end_to_end(benchmark::State& state) {
  for (auto _ : state) {
    const bipedgen::RobotDescription robot = bipedgen::load_robot(BIPEDGEN_MODEL_FILE);
    const auto checks = bipedgen::check_paper(robot, bipedgen::load_printed_formulas(BIPEDGEN_PRINTED_FILE, robot));
    benchmark::DoNotOptimize(checks.data());
    derive_and_emit_all(robot);
  }
}

// What `bipedgen emit` does in process (the SymPy pipeline's counterpart): derive and emit every model, no paper check
void generator_derive_emit_all(benchmark::State& state) {
  for (auto _ : state) {
    const bipedgen::RobotDescription robot = bipedgen::load_robot(BIPEDGEN_MODEL_FILE);
    derive_and_emit_all(robot);
  }
}

void generator_derive_full_ss(benchmark::State& state) {
  const bipedgen::RobotDescription robot = bipedgen::load_robot(BIPEDGEN_MODEL_FILE);
  for (auto _ : state) {
    const bipedgen::TrigRing ring = robot.ring();
    const bipedgen::Mechanics m = bipedgen::derive_mechanics(bipedgen::build_kinematics(robot, "full_ss", ring));
    benchmark::DoNotOptimize(m.H.rows());
  }
}

}  // namespace

BENCHMARK(generator_end_to_end)->Name("generator/end_to_end")->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(generator_derive_emit_all)->Name("generator/derive_emit_all")->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(generator_derive_full_ss)->Name("generator/derive_full_ss")->Unit(benchmark::kMillisecond)->Iterations(10);
