// How the generator scales: an N-link planar chain (fixed base, absolute angles, 4 parameters a
// link, as tests/data/models/chain20.yaml) for N = 3 to 20, its model file written by this
// benchmark into a temporary folder. Timed as whole processes, each started afresh:
// `bipedgen emit --model chainN.yaml` (load, derive, emit every function of the model, write the
// headers), and the SymPy pipeline `sympy_pipeline.py --chain N` (derive H, c, G; cse; ccode;
// its own timer, import excluded, is what is compared). The counters: CPU time of each
// (wait4 of the child; SymPy's time.process_time), the operations of the emitted `dynamics()`
// (H, c and G, read from the header's "Operations:" comment) and of SymPy's cse output of
// the same H, c, G (sympy.count_ops). SymPy is run up to the first N at which it takes more
// than kSympyBudgetSeconds; the larger N are skipped and the table says so.
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "bench_chain.hpp"
#include "child_process.hpp"
#include "sympy_check.hpp"

namespace bipedgen::bench {

std::string chain_model_text(int links) {
  std::string parameters, coordinates, points = "  p0: {at: [0, 0]}\n", bodies, names, body_names;
  for (int i = 0; i < links; ++i) {
    parameters += fmt::format("  m{0}: {{kind: mass}}\n  I{0}: {{kind: inertia}}\n  l{0}: {{kind: length}}\n  c{0}: {{kind: length}}\n", i);
    coordinates += fmt::format("  th{}: {{kind: angle}}\n", i);
    points += fmt::format("  p{}: {{from: p{}, length: l{}, angle: th{}}}\n", i + 1, i, i, i);
    bodies += fmt::format("  link{0}: {{mass: m{0}, inertia: I{0}, com: {{from: p{0}, length: c{0}, angle: th{0}}}, angle: th{0}}}\n", i);
    names += fmt::format("{}th{}", i == 0 ? "" : ", ", i);
    body_names += fmt::format("{}link{}", i == 0 ? "" : ", ", i);
  }
  return fmt::format(
      "# A planar chain of {0} links on a fixed base, absolute angles (written by bench/bench_chain.cpp)\n"
      "name: chain{0}\ngravity: g\nparameters:\n{1}  g: {{kind: acceleration}}\ncoordinates:\n{2}points:\n{3}bodies:\n{4}"
      "models:\n  chain: {{coordinates: [{5}], bodies: [{6}]}}\n",
      links, parameters, coordinates, points, bodies, names, body_names);
}

}  // namespace bipedgen::bench

namespace {

namespace fs = std::filesystem;
constexpr double kSympyBudgetSeconds = 60;

// This process's folder of model files and outputs, removed at exit.
const fs::path& work_folder() {
  struct Folder {
    fs::path path = fs::temp_directory_path() / fmt::format("bipedgen_bench_chain_{}", ::getpid());
    Folder() { fs::create_directories(path); }
    ~Folder() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Folder folder;
  return folder.path;
}

fs::path chain_file(int links) {
  const fs::path file = work_folder() / fmt::format("chain{}.yaml", links);
  if (!fs::exists(file)) std::ofstream(file) << bipedgen::bench::chain_model_text(links);
  return file;
}

// The operation count written above the first `void dynamics(` of an emitted header, or -1.
double dynamics_operations(const fs::path& header) {
  std::ifstream in(header);
  std::stringstream text;
  text << in.rdbuf();
  static const std::regex pattern(R"(/// Operations: [^\n]*\((\d+) in all\)\.\ntemplate <class S>\nvoid dynamics\()");
  std::smatch m;
  const std::string s = text.str();
  return std::regex_search(s, m, pattern) ? std::stod(m[1].str()) : -1;
}

void bipedgen_chain(benchmark::State& state, int links) {
  const fs::path model = chain_file(links), out = work_folder() / fmt::format("out{}", links);
  fs::create_directories(out);
  double cpu = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const bench::ChildResult r = bench::run_child({BIPEDGEN_EXE, "emit", "--model", model.string(), "--out", out.string()});
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (r.status != 0) {
      state.SkipWithError(fmt::format("bipedgen emit exited with {}", r.status).c_str());
      break;
    }
    cpu += r.cpu_seconds;
  }
  if (state.error_occurred()) return;
  state.counters["cpu_ns"] = cpu * 1e9 / static_cast<double>(state.iterations());
  state.counters["operations"] = dynamics_operations(out / "bipedgen" / fmt::format("chain{}", links) / "chain.hpp");
}

void sympy_chain(benchmark::State& state, int links) {
  static int over_budget_at = 0;  // the first N at which SymPy took longer than the budget
  if (over_budget_at > 0) {
    state.SkipWithError(fmt::format("not run: SymPy took over {:.0f} s at N = {}", kSympyBudgetSeconds, over_budget_at).c_str());
    for (auto _ : state) {
    }
    return;
  }
  for (auto _ : state) {
    const bench::ChildResult r = bench::run_child({bench::kPython, BIPEDGEN_SYMPY_SCRIPT, "--chain", std::to_string(links)});
    if (r.status != 0 || r.out.empty()) {
      state.SkipWithError("the SymPy pipeline failed or is missing (Debian's python3-sympy)");
      break;
    }
    const auto j = nlohmann::json::parse(r.out);
    const double seconds = j.at("seconds").get<double>();
    state.SetIterationTime(seconds);  // derive + cse + ccode, by SymPy's own timer
    state.counters["cpu_ns"] = j.at("cpu_seconds").get<double>() * 1e9;
    state.counters["operations"] = j.at("operations").get<double>();
    if (seconds > kSympyBudgetSeconds) over_budget_at = links;
  }
}

// Registered in N order, bipedgen then SymPy at each N; one process per figure (the larger N
// take seconds each), three for bipedgen at the small N, whose times are short and noisier.
const bool registered = [] {
  for (int n = bipedgen::bench::kChainMin; n <= bipedgen::bench::kChainMax; ++n) {
    benchmark::RegisterBenchmark(fmt::format("chain/bipedgen_emit/{}", n).c_str(), bipedgen_chain, n)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->Repetitions(n <= 8 ? 3 : 1);
    benchmark::RegisterBenchmark(fmt::format("chain/sympy/{}", n).c_str(), sympy_chain, n)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  return true;
}();

}  // namespace
