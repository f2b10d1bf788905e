// Whole processes, wall clock, each started afresh: `bipedgen verify`,
// `bipedgen emit` of the three views on the ground, and the SymPy pipeline (sympy_pipeline.py,
// run by Debian's /usr/bin/python3; CPU time of each too), whose own timer of derive + cse + ccode
// is kept as the counters "in_process_ns" and "in_process_cpu_ns". Before SymPy is timed, its H, c, G
// are compared with the generated full_ss at one state (sympy_check.hpp):
// the row is skipped (never a ratio of something that did not run, or that
// derived another model) if SymPy is missing or disagrees.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "sympy_check.hpp"

namespace {

// Runs argv once per iteration and times it by the wall clock (its CPU time is the counter "cpu_ns");
// fails the benchmark on a non-zero exit. Returns the output of the last run.
std::string time_process(benchmark::State& state, const std::vector<std::string>& argv) {
  std::string out;
  double cpu_seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const bench::ChildResult r = bench::run_child(argv);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (r.status != 0) {
      state.SkipWithError(fmt::format("{} exited with {}", argv[0], r.status).c_str());
      break;
    }
    out = r.out;
    cpu_seconds += r.cpu_seconds;
  }
  if (state.iterations() > 0) state.counters["cpu_ns"] = cpu_seconds * 1e9 / static_cast<double>(state.iterations());
  return out;
}

void bipedgen_verify(benchmark::State& state) {
  time_process(state, {BIPEDGEN_EXE, "verify", "--model", BIPEDGEN_MODEL_FILE, "--printed", BIPEDGEN_PRINTED_FILE});
}

void bipedgen_emit(benchmark::State& state) {
  const auto out = std::filesystem::temp_directory_path() / fmt::format("bipedgen_bench_emit_{}", ::getpid());
  std::filesystem::create_directories(out);  // emit writes into an existing folder
  // the views on the ground, as bench_generator.cpp (the floating view has no SymPy counterpart)
  time_process(state,
               {BIPEDGEN_EXE, "emit", "--model", BIPEDGEN_MODEL_FILE, "--out", out.string(), "--models", "stance_torso,swing,full_ss"});
  std::filesystem::remove_all(out);
}

// Why SymPy cannot be compared (missing, failed, or a different model), or nothing if it can
std::optional<std::string> sympy_unusable() {
  const bench::SympyComparison check = bench::compare_sympy_with_generated(BIPEDGEN_SYMPY_SCRIPT, BIPEDGEN_ROBOT_FILE);
  if (check.problem) return check.problem;
  if (check.largest_relative_difference > 1e-12) {
    return fmt::format("SymPy's H, c, G differ from the generated full_ss by {:.1e} (relative)", check.largest_relative_difference);
  }
  return std::nullopt;
}

void sympy_pipeline(benchmark::State& state) {
  static const std::optional<std::string> unusable = sympy_unusable();
  if (unusable) {
    state.SkipWithError(unusable->c_str());
    for (auto _ : state) {
    }
    return;
  }
  const std::string out = time_process(state, {bench::kPython, BIPEDGEN_SYMPY_SCRIPT});
  if (out.empty()) return;
  const auto j = nlohmann::json::parse(out);
  state.counters["in_process_ns"] = j.at("seconds").get<double>() * 1e9;
  state.counters["in_process_cpu_ns"] = j.at("cpu_seconds").get<double>() * 1e9;
  state.counters["operations"] = j.at("operations").get<double>();
}

}  // namespace

// 5 fresh processes each; the table takes the median (its RecordingReporter sees the runs, then the aggregates)
BENCHMARK(bipedgen_verify)->Name("process/bipedgen_verify")->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5);
BENCHMARK(bipedgen_emit)->Name("process/bipedgen_emit")->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5);
BENCHMARK(sympy_pipeline)->Name("process/sympy_pipeline")->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5);
