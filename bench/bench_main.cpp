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

#include "bipedgen/common/atomic_file.hpp"

namespace {

class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Iteration) nanoseconds[r.run_name.function_name] = r.GetAdjustedRealTime() * unit_to_ns(r.time_unit);
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> nanoseconds;

 private:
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

  std::string markdown() const {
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
    return out + "\n";
  }
};

class Results {
 public:
  explicit Results(const std::map<std::string, double>& ns) : ns_(ns) {}
  // ns of a benchmark, or < 0 if it did not run (e.g. built without MuJoCo)
  double ns(const std::string& name) const {
    const auto it = ns_.find(name);
    return it == ns_.end() ? -1.0 : it->second;
  }
  // "-" for a figure that was not measured: never a ratio of something that did not run
  static std::string cell(double v, const char* format) { return v < 0 ? std::string("-") : fmt::format(fmt::runtime(format), v); }
  static double ratio(double a, double b) { return a < 0 || b <= 0 ? -1.0 : a / b; }

 private:
  const std::map<std::string, double>& ns_;
};

Table dynamics_table(const Results& r) {
  Table t{"H + c + G per state (ns), and generated / peer (below 1: the generated code is faster)",
          {"model", "generated", "plain", "paper closed form", "MuJoCo minimal", "MuJoCo mj_forward", "gen / plain", "gen / paper",
           "gen / MuJoCo minimal", "gen / mj_forward"},
          {}};
  for (const std::string m : {"stance_torso", "swing", "full_ss"}) {
    const double g = r.ns(m + "/generated"), p = r.ns(m + "/plain"), h = r.ns(m + "/paper_closed_form"), mn = r.ns(m + "/mujoco_minimal"),
                 mf = r.ns(m + "/mujoco_forward");
    t.rows.push_back({m, Results::cell(g, "{:.1f}"), Results::cell(p, "{:.1f}"), Results::cell(h, "{:.1f}"), Results::cell(mn, "{:.1f}"),
                      Results::cell(mf, "{:.1f}"), Results::cell(Results::ratio(g, p), "{:.3f}"),
                      Results::cell(Results::ratio(g, h), "{:.3f}"), Results::cell(Results::ratio(g, mn), "{:.3f}"),
                      Results::cell(Results::ratio(g, mf), "{:.3f}")});
  }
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
          {"derive + verify + emit, all models", "derive full_ss alone"},
          {{ms("generator/end_to_end"), ms("generator/derive_full_ss")}}};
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
  const Results results(reporter.nanoseconds);
  std::string page = "# Performance\n\nWhat `make bench` measured, all in one run (Google Benchmark, real time), on " + machine() + ".\n\n";
  for (const Table& t : {dynamics_table(results), planning_table(results), replay_table(results), generator_table(results)}) {
    page += t.markdown();
  }
  std::cout << "\n" << page;
  bipedgen::write_files_atomically({{BIPEDGEN_BENCH_TABLE, page}});
  std::cerr << "wrote " << BIPEDGEN_BENCH_TABLE << "\n";
  benchmark::Shutdown();
  return 0;
}
