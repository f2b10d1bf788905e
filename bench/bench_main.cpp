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
  fmt::print("\nH + c + G per state (ns), and generated / peer (below 1: the generated code is faster)\n");
  fmt::print("{:<14} {:>10} {:>10} {:>12} {:>14} {:>18}\n", "model", "generated", "plain", "paper", "gen/plain", "gen/paper");
  for (const char* model : {"stance_torso", "swing", "full_ss"}) {
    const double g = get(std::string(model) + "/generated"), p = get(std::string(model) + "/plain"),
                 h = get(std::string(model) + "/paper_closed_form");
    fmt::print("{:<14} {:>10.1f} {:>10.1f} {:>12} {:>14.3f} {:>18}\n", model, g, p, h < 0 ? "-" : fmt::format("{:.1f}", h), g / p,
               h < 0 ? "-" : fmt::format("{:.3f}", g / h));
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
