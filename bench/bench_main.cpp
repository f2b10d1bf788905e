// Runs every benchmark, then prints the ratios of the generated code to each
// peer, all measured in this one run.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <map>
#include <string>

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
      case benchmark::kNanosecond: return 1;
      case benchmark::kMicrosecond: return 1e3;
      case benchmark::kMillisecond: return 1e6;
      case benchmark::kSecond: return 1e9;
    }
    return 1;
  }
};

void print_ratios(const std::map<std::string, double>& ns) {
  const auto get = [&](const std::string& k) { auto it = ns.find(k); return it == ns.end() ? -1.0 : it->second; };
  const auto cell = [](double v, const char* f) { return v < 0 ? std::string("-") : fmt::format(fmt::runtime(f), v); };
  fmt::print("\nH + c + G per state (ns), and generated / peer (below 1: the generated code is faster)\n");
  fmt::print("{:<13} {:>9} {:>8} {:>8} {:>10} {:>10} {:>9} {:>9} {:>9} {:>9}\n", "model", "generated", "plain", "paper", "mj_min", "mj_fwd",
             "/plain", "/paper", "/mj_min", "/mj_fwd");
  for (const char* model : {"stance_torso", "swing", "full_ss"}) {
    const std::string m = model;
    const double g = get(m + "/generated"), p = get(m + "/plain"), h = get(m + "/paper_closed_form"), mn = get(m + "/mujoco_minimal"),
                 mf = get(m + "/mujoco_forward");
    fmt::print("{:<13} {:>9.1f} {:>8.1f} {:>8} {:>10} {:>10} {:>9.3f} {:>9} {:>9} {:>9}\n", model, g, p, cell(h, "{:.1f}"), cell(mn, "{:.1f}"),
               cell(mf, "{:.1f}"), g / p, cell(h < 0 ? -1 : g / h, "{:.3f}"), cell(mn < 0 ? -1 : g / mn, "{:.3f}"), cell(mf < 0 ? -1 : g / mf, "{:.3f}"));
  }
  const double step = get("gait/plan_one_step");
  if (step > 0) {
    fmt::print("\none gait step planned (1 ms sampling): {:.2f} ms from scratch, {:.2f} ms re-planned by a StepPlanner (storage reused; "
               "lower body {:.2f} ms); the paper's forward march of the torso: {:.2f} ms\n",
               step / 1e6, get("gait/replan_step") / 1e6, get("gait/lower_body_only") / 1e6, get("gait/paper_marching_one_start") / 1e6);
  }
  const double control = get("walker/control_step");
  if (control > 0) {
    const double step = get("walker/mj_step"), mj_id = get("walker/mujoco_inverse_dynamics"), gen_id = get("walker/generated_inverse_dynamics");
    const double generated = get("walker/generated_control_step");
    fmt::print("\nMuJoCo replay, per timestep: control law {:.0f} ns (MuJoCo inverse dynamics) / {:.0f} ns (generated model), one mj_step of "
               "the walker {:.0f} ns: control / step {:.2f} / {:.3f}; generated / MuJoCo control {:.3f}\n",
               control, generated, step, control / step, generated / step, generated / control);
    fmt::print("inverse dynamics in single support: MuJoCo floating base {:.0f} ns, generated full_ss {:.1f} ns: generated / MuJoCo {:.3f}\n",
               mj_id, gen_id, gen_id / mj_id);
  }
  const double e2e = get("generator/end_to_end");
  if (e2e > 0) {
    fmt::print("\ngenerator end to end (derive + verify + emit, all models): {:.1f} ms; derive full_ss alone: {:.1f} ms\n", e2e / 1e6,
               get("generator/derive_full_ss") / 1e6);
    fmt::print("(reference, not measured here: a SymPy derivation of full_ss takes about 670 ms on this machine: ratio {:.3f})\n",
               e2e / 1e6 / 670.0);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  print_ratios(reporter.nanoseconds);
  benchmark::Shutdown();
  return 0;
}
