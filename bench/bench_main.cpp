// Runs every benchmark, then the ratios of the generated code to each peer, all
// measured in this one run: printed, and written as Markdown to the file given
// by BIPEDGEN_BENCH_TABLE (the build folder's performance.md), which is what
// docs/performance.md shows.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "bench_batch.hpp"
#include "bench_chain.hpp"
#include "bipedgen/common/atomic_file.hpp"

namespace {

class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      // a benchmark that failed or was skipped has no figure; one run as repetitions is its median
      if (r.error_occurred) {
        skipped[r.run_name.function_name] = r.error_message;
        continue;
      }
      if (r.run_type == Run::RT_Iteration || r.aggregate_name == "median") record(r);
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> nanoseconds;   // by benchmark name; its counters as "name#counter"
  std::map<std::string, std::string> skipped;  // benchmark name -> why it has no figure

 private:
  void record(const Run& r) {
    const std::string& name = r.run_name.function_name;
    nanoseconds[name] = r.GetAdjustedRealTime() * unit_to_ns(r.time_unit);
    nanoseconds[name + "#cpu_ns"] = r.GetAdjustedCPUTime() * unit_to_ns(r.time_unit);
    // after it: a child process's CPU time, counted by the benchmark itself, replaces this process's
    for (const auto& [counter, value] : r.counters) nanoseconds[fmt::format("{}#{}", name, counter)] = value;
  }
  static double unit_to_ns(benchmark::TimeUnit u) {
    switch (u) {
      case benchmark::kNanosecond:
        return 1;
      case benchmark::kMicrosecond:
        return 1e3;
      case benchmark::kMillisecond:
        return 1e6;
      case benchmark::kSecond:
        return 1e9;
    }
    return 1;
  }
};

// A Markdown table: a heading sentence, the column names, the rows.
struct Table {
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::string notes;  // under the table, e.g. why a row has no figures

  [[nodiscard]] std::string markdown() const {
    std::string out = "## " + title + "\n\n|";
    for (const std::string& c : columns) out += " " + c + " |";
    out += "\n|";
    for (size_t i = 0; i < columns.size(); ++i) out += "---|";
    out += "\n";
    for (const auto& row : rows) {
      out += "|";
      for (const std::string& cell : row) out += " " + cell + " |";
      out += "\n";
    }
    return out + (notes.empty() ? "" : "\n" + notes + "\n") + "\n";
  }
};

class Results {
 public:
  Results(const std::map<std::string, double>& ns, const std::map<std::string, std::string>& skipped) : ns_(ns), skipped_(skipped) {}
  // ns of a benchmark, or < 0 if it did not run (e.g. built without MuJoCo)
  [[nodiscard]] double ns(const std::string& name) const {
    const auto it = ns_.find(name);
    return it == ns_.end() ? -1.0 : it->second;
  }
  // "-" for a figure that was not measured: never a ratio of something that did not run
  static std::string cell(double v, const char* format) { return v < 0 ? std::string("-") : fmt::format(fmt::runtime(format), v); }
  static double ratio(double a, double b) { return a < 0 || b <= 0 ? -1.0 : a / b; }
  // why a benchmark has no figure, or "" if it has one or was not built
  [[nodiscard]] std::string why_skipped(const std::string& name) const {
    const auto it = skipped_.find(name);
    return it == skipped_.end() ? std::string() : it->second;
  }

 private:
  const std::map<std::string, double>& ns_;
  const std::map<std::string, std::string>& skipped_;
};

Table dynamics_table(const Results& r) {
  Table t{"H + c + G per state (ns), and generated / peer (below 1: the generated code is faster)",
          {"model", "generated", "plain", "hand-written, at its best", "paper closed form, as printed", "MuJoCo minimal",
           "MuJoCo mj_forward", "gen / plain", "gen / hand", "gen / paper", "gen / MuJoCo minimal", "gen / mj_forward",
           "generated, batch (default lanes)", "batch on the target's packs", "packs / scalar generated"},
          {}};
  for (const std::string m : {"stance_torso", "swing", "full_ss"}) {
    const double g = r.ns(m + "/generated");
    std::vector<std::string> row{m, Results::cell(g, "{:.1f}")};
    std::vector<std::string> ratios;
    for (const char* peer : {"/plain", "/hand_written", "/paper_closed_form", "/mujoco_minimal", "/mujoco_forward"}) {
      row.push_back(Results::cell(r.ns(m + peer), "{:.1f}"));
      ratios.push_back(Results::cell(Results::ratio(g, r.ns(m + peer)), "{:.3f}"));
    }
    row.insert(row.end(), ratios.begin(), ratios.end());
    const auto per_state = [&](const std::string& name) {
      return r.ns(name) < 0 ? -1 : r.ns(name) / static_cast<double>(bipedgen::bench::kBatchStates);
    };
    row.push_back(Results::cell(per_state(m + "/batch"), "{:.1f}"));
    row.push_back(Results::cell(per_state(m + "/batch_packs"), "{:.1f}"));
    row.push_back(Results::cell(Results::ratio(per_state(m + "/batch_packs"), g), "{:.3f}"));
    t.rows.push_back(row);
  }
  const double lanes = r.ns("stance_torso/batch#lanes"), pack = r.ns("stance_torso/batch_packs#lanes");
  if (lanes > 0)
    t.notes = fmt::format(
        "Batch: {} states per call in structure-of-arrays layout, per state; the default evaluates {:.0f} state(s) at a time, the "
        "target's packs {:.0f} (-DBIPEDGEN_NATIVE=ON builds for this machine's width).",
        bipedgen::bench::kBatchStates, lanes, pack);
  return t;
}

Table planning_table(const Results& r) {
  const auto ms = [&](const char* name) { return Results::cell(r.ns(name) < 0 ? -1 : r.ns(name) / 1e6, "{:.2f}"); };
  return {"Planning one gait step (1 ms sampling), ms",
          {"from scratch (plan_step)", "re-planned (StepPlanner)", "lower body only", "the paper's forward march, one start"},
          {{ms("gait/plan_one_step"), ms("gait/replan_step"), ms("gait/lower_body_only"), ms("gait/paper_marching_one_start")}}};
}

Table replay_table(const Results& r) {
  const double control = r.ns("walker/control_step"), generated = r.ns("walker/generated_control_step"), step = r.ns("walker/mj_step");
  const double mj_id = r.ns("walker/mujoco_inverse_dynamics"), gen_id = r.ns("walker/generated_inverse_dynamics");
  return {"MuJoCo replay, per timestep (ns)",
          {"control law, MuJoCo inverse dynamics", "control law, generated model", "one mj_step", "generated / MuJoCo control",
           "floating-base inverse dynamics, MuJoCo", "inverse dynamics, generated full_ss", "generated / MuJoCo inverse dynamics"},
          {{Results::cell(control, "{:.0f}"), Results::cell(generated, "{:.0f}"), Results::cell(step, "{:.0f}"),
            Results::cell(Results::ratio(generated, control), "{:.3f}"), Results::cell(mj_id, "{:.0f}"), Results::cell(gen_id, "{:.1f}"),
            Results::cell(Results::ratio(gen_id, mj_id), "{:.3f}")}}};
}

Table generator_table(const Results& r) {
  const auto ms = [&](const char* name) { return Results::cell(r.ns(name) < 0 ? -1 : r.ns(name) / 1e6, "{:.1f}"); };
  return {"Generator, in process (ms)",
          {"derive + verify + emit, the ground views", "derive + emit, the ground views", "derive full_ss alone"},
          {{ms("generator/end_to_end"), ms("generator/derive_emit_all"), ms("generator/derive_full_ss")}}};
}

// IPOPT's solves of the bundled problem, by the KKT systems' ordering (bench_optimize.cpp)
Table optimiser_table(const Results& r) {
  const auto ms = [&](const std::string& name) { return Results::cell(r.ns(name) < 0 ? -1 : r.ns(name) / 1e6, "{:.0f}"); };
  const auto row = [&](const char* what, const std::string& amd, const std::string& automatic) {
    return std::vector<std::string>{what, ms(amd), ms(automatic), Results::cell(Results::ratio(r.ns(amd), r.ns(automatic)), "{:.3f}"),
                                    Results::cell(r.ns(amd + "#ipopt_iterations"), "{:.0f}")};
  };
  return {"Gait optimiser, the bundled 0.7 m/s problem (ms per solve; AMD / automatic: below 1 AMD is faster)",
          {"solve", "MUMPS with AMD (biped optimize)", "MUMPS's automatic ordering (IPOPT's default)", "AMD / automatic", "iterations"},
          {row("cold, from the initial guess", "optimize/cold_amd", "optimize/cold_mumps_automatic"),
           row("warm, from the 0.65 m/s step and its multipliers", "optimize/warm_amd", "optimize/warm_mumps_automatic")}};
}

// bipedgen against the SymPy pipeline (bench/sympy_pipeline.py), all measured in this run: by the wall
// clock, and by CPU time, which waiting for a shared machine's other jobs does not inflate
Table sympy_table(const Results& r) {
  const auto ms = [](double ns) { return Results::cell(ns < 0 ? -1 : ns / 1e6, "{:.1f}"); };
  // the figures by key: wall clock and CPU time of bipedgen and of SymPy (see RecordingReporter::record)
  const auto row = [&](const char* what, const std::string& wall, const std::string& cpu, const std::string& sympy_wall,
                       const std::string& sympy_cpu, const char* target) {
    return std::vector<std::string>{what,
                                    ms(r.ns(wall)),
                                    ms(r.ns(sympy_wall)),
                                    Results::cell(Results::ratio(r.ns(wall), r.ns(sympy_wall)), "{:.4f}"),
                                    ms(r.ns(cpu)),
                                    ms(r.ns(sympy_cpu)),
                                    Results::cell(Results::ratio(r.ns(cpu), r.ns(sympy_cpu)), "{:.4f}"),
                                    target};
  };
  const std::string sympy = "process/sympy_pipeline", sympy_cpu = sympy + "#cpu_ns";
  Table t{"bipedgen against SymPy on full_ss (ms, medians of 5 fresh processes; bipedgen / SymPy: below 1 bipedgen is faster)",
          {"measured", "bipedgen, wall", "SymPy, wall", "ratio, wall", "bipedgen, CPU", "SymPy, CPU", "ratio, CPU", "target"},
          {row("(a) `bipedgen verify` vs the SymPy pipeline, whole process", "process/bipedgen_verify", "process/bipedgen_verify#cpu_ns",
               sympy, sympy_cpu, "0.033"),
           row("(b) `bipedgen emit` (the ground views) vs the SymPy pipeline, whole process", "process/bipedgen_emit",
               "process/bipedgen_emit#cpu_ns", sympy, sympy_cpu, "0.033"),
           row("(c) in process: derive + emit (the ground views) vs SymPy's derive + cse + ccode", "generator/derive_emit_all",
               "generator/derive_emit_all#cpu_ns", sympy + "#in_process_ns", sympy + "#in_process_cpu_ns", "0.1")}};
  const double ops = r.ns("process/sympy_pipeline#operations");
  if (ops >= 0) t.notes = fmt::format("SymPy's cse output of H, c, G: {:.0f} operations (sympy.count_ops).", ops);
  for (const char* name : {"process/bipedgen_verify", "process/bipedgen_emit", "process/sympy_pipeline"}) {
    const std::string why = r.why_skipped(name);
    if (!why.empty()) t.notes += fmt::format("{}{} was not measured: {}.", t.notes.empty() ? "" : " ", name, why);
  }
  return t;
}

// The chain-scaling benchmark (bench_chain.cpp): whole processes, seconds; the ratio by CPU time
Table chain_table(const Results& r) {
  Table t{
      "How the generator scales: `bipedgen emit` of an N-link chain against the SymPy pipeline (s; bipedgen / SymPy: below 1 bipedgen "
      "is faster)",
      {"N", "bipedgen, wall", "bipedgen, CPU", "SymPy, wall", "SymPy, CPU", "ratio, CPU", "ratio, wall", "ops bipedgen dynamics()",
       "ops SymPy cse", "ops bipedgen / SymPy"},
      {}};
  const auto s = [](double ns, const char* format = "{:.3f}") { return Results::cell(ns < 0 ? -1 : ns / 1e9, format); };
  std::string skipped;
  for (int n = bipedgen::bench::kChainMin; n <= bipedgen::bench::kChainMax; ++n) {
    const std::string g = fmt::format("chain/bipedgen_emit/{}", n), y = fmt::format("chain/sympy/{}", n);
    const double g_ops = r.ns(g) < 0 ? -1 : r.ns(g + "#operations"), y_ops = r.ns(y) < 0 ? -1 : r.ns(y + "#operations");
    t.rows.push_back({std::to_string(n), s(r.ns(g)), s(r.ns(g + "#cpu_ns")), s(r.ns(y), "{:.2f}"), s(r.ns(y + "#cpu_ns"), "{:.2f}"),
                      Results::cell(Results::ratio(r.ns(g + "#cpu_ns"), r.ns(y + "#cpu_ns")), "{:.4f}"),
                      Results::cell(Results::ratio(r.ns(g), r.ns(y)), "{:.4f}"), Results::cell(g_ops, "{:.0f}"),
                      Results::cell(y_ops, "{:.0f}"), Results::cell(Results::ratio(g_ops, y_ops), "{:.3f}")});
    for (const std::string& name : {g, y}) {
      const std::string why = r.why_skipped(name);
      if (!why.empty()) skipped += fmt::format(" {}: {}.", name, why);
    }
  }
  t.notes =
      "bipedgen: the whole process `bipedgen emit` (load, derive, every function of the model, the headers written; the median of 3 "
      "processes up to N = 8, one process above); SymPy: derive H, c, G, cse, ccode, by its own timer (its start-up and import "
      "excluded), one process. ops: the emitted `dynamics()` (H, c, G at a state; the parameters' constants are computed once per "
      "robot, outside it) and SymPy's cse output of the same H, c, G (sympy.count_ops). Targets: derive + emit of N = 20 within 2 s, "
      "ratio at most 0.03, ops no more than SymPy's." +
      skipped;
  return t;
}

// "the machine": CPU model, cores, compiler (so the page names what it was measured on)
std::string machine() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, cpu = "unknown CPU";
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  }
  return fmt::format("{}, {} hardware threads, g++ {}", cpu, std::thread::hardware_concurrency(), __VERSION__);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const Results results(reporter.nanoseconds, reporter.skipped);
  std::string page = "# Performance\n\nWhat `make bench` measured, all in one run (Google Benchmark, real time), on " + machine() + ".\n\n";
  for (const Table& t : {dynamics_table(results), planning_table(results), optimiser_table(results), replay_table(results),
                         generator_table(results), sympy_table(results), chain_table(results)}) {
    page += t.markdown();
  }
  std::cout << "\n" << page;
  bipedgen::write_files_atomically({{BIPEDGEN_BENCH_TABLE, page}});
  std::cerr << "wrote " << BIPEDGEN_BENCH_TABLE << "\n";
  benchmark::Shutdown();
  return 0;
}
