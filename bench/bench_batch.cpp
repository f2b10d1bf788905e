// The batch evaluation of H + c + G (biped/batch/batch_dynamics.hpp): kBatch states in
// structure-of-arrays layout per call, the emitted dynamics() on SIMD packs; the table
// (bench_main.cpp) reports it per state beside the scalar generated code of bench_dynamics.cpp.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "bench_batch.hpp"
#include "biped/batch/batch_dynamics.hpp"
#include "biped/io/parameter_file.hpp"

namespace {

template <class Traits, class Lane>
void run_batch(benchmark::State& state) {
  constexpr std::size_t N = Traits::dof, n = bipedgen::bench::kBatchStates;
  const biped::BatchDynamics<Traits, Lane> batch(biped::load_parameters(BIPEDGEN_ROBOT_FILE));
  std::vector<double> q(N * n), qd(N * n), H(N * N * n), c(N * n), G(N * n);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-0.5, 0.5), rate(-2.0, 2.0);
  for (double& x : q) x = angle(rng);
  for (double& x : qd) x = rate(rng);
  for (auto _ : state) {
    batch(q, qd, H, c, G);
    benchmark::DoNotOptimize(H.data());
    benchmark::ClobberMemory();
  }
  state.counters["lanes"] = static_cast<double>(biped::kLanes<Lane>);
}

}  // namespace

// the default (BatchLane), and the target's packs whatever the default
BENCHMARK(run_batch<biped::StanceTorso, biped::BatchLane>)->Name("stance_torso/batch");
BENCHMARK(run_batch<biped::Swing, biped::BatchLane>)->Name("swing/batch");
BENCHMARK(run_batch<biped::FullSingleSupport, biped::BatchLane>)->Name("full_ss/batch");
BENCHMARK(run_batch<biped::StanceTorso, biped::Pack>)->Name("stance_torso/batch_packs");
BENCHMARK(run_batch<biped::Swing, biped::Pack>)->Name("swing/batch_packs");
BENCHMARK(run_batch<biped::FullSingleSupport, biped::Pack>)->Name("full_ss/batch_packs");
