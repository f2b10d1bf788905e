// Per-state cost of H + c + G: the generated code (optimised and plain), the
// paper's closed forms written by hand (as printed: one sin/cos per distinct
// angle; and at their best: one sincos per absolute angle), on the same
// states, in one run.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/planning/generated_models.hpp"
#include "hand_written_peer.hpp"
#include "paper_closed_form.hpp"
#ifdef BIPEDGEN_HAVE_PLAIN  // the unoptimised twins exist in the build tree when the generator is built
#include "bipedgen/paper_biped/full_ss_plain.hpp"
#include "bipedgen/paper_biped/stance_torso_plain.hpp"
#include "bipedgen/paper_biped/swing_plain.hpp"
#endif

namespace {

constexpr int kStates = 1024;

biped::ParameterSet robot() { return biped::load_parameters(BIPEDGEN_ROBOT_FILE); }

template <int N>
struct States {
  std::vector<Eigen::Matrix<double, N, 1>> q, qd;
  States() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-0.5, 0.5), rate(-2.0, 2.0);
    for (int i = 0; i < kStates; ++i) {
      Eigen::Matrix<double, N, 1> a, b;
      for (int j = 0; j < N; ++j) {
        a(j) = angle(rng) * (j == 0 ? 0.1 : 1.0);
        b(j) = rate(rng);
      }
      q.push_back(a);
      qd.push_back(b);
    }
  }
};

template <class Model, class Ns>
void run_generated(benchmark::State& state) {
  const auto k = biped::constants_of<Model>(robot());
  static const States<Model::dof> s;
  typename Model::template Matrix<double> H;
  typename Model::template Vector<double> c, G;
  int i = 0;
  for (auto _ : state) {
    dynamics(k, s.q[i], s.qd[i], H, c, G);
    benchmark::DoNotOptimize(H.data());
    benchmark::DoNotOptimize(c.data());
    benchmark::DoNotOptimize(G.data());
    i = (i + 1) & (kStates - 1);
  }
}

#ifdef BIPEDGEN_HAVE_PLAIN
// NOLINTNEXTLINE(cppcoreguidelines-macro-usage): the model namespace and its _plain twin are tokens
#define PLAIN_BENCH(NS)                                                         \
  void NS##_plain(benchmark::State& state) {                                    \
    const auto p = biped::params_of(robot());                                   \
    static const States<bipedgen::paper_biped::NS##_plain::kDof> s;             \
    bipedgen::paper_biped::NS##_plain::Matrix<double> H;                        \
    bipedgen::paper_biped::NS##_plain::Vector<double> c, G;                     \
    int i = 0;                                                                  \
    for (auto _ : state) {                                                      \
      bipedgen::paper_biped::NS##_plain::dynamics(p, s.q[i], s.qd[i], H, c, G); \
      benchmark::DoNotOptimize(H.data());                                       \
      benchmark::DoNotOptimize(c.data());                                       \
      benchmark::DoNotOptimize(G.data());                                       \
      i = (i + 1) & (kStates - 1);                                              \
    }                                                                           \
  }                                                                             \
  BENCHMARK(NS##_plain)->Name(#NS "/plain");
PLAIN_BENCH(stance_torso)
PLAIN_BENCH(swing)
PLAIN_BENCH(full_ss)
#undef PLAIN_BENCH
#endif

// A hand-written peer: evaluate(q, qd, H, c, G) on the same states as the generated code
template <int N, class Evaluate>
void run_peer(benchmark::State& state, const Evaluate& evaluate) {
  static const States<N> s;
  Eigen::Matrix<double, N, N> H;
  Eigen::Matrix<double, N, 1> c, G;
  int i = 0;
  for (auto _ : state) {
    evaluate(s.q[i], s.qd[i], H, c, G);
    benchmark::DoNotOptimize(H.data());
    benchmark::DoNotOptimize(c.data());
    benchmark::DoNotOptimize(G.data());
    i = (i + 1) & (kStates - 1);
  }
}

const bipedgen::paper::StanceCoefficients& stance_coefficients() {
  static const auto a = bipedgen::paper::stance_coefficients(biped::params_of(robot()));
  return a;
}

const bipedgen::paper::SwingCoefficients& swing_coefficients() {
  static const auto b = bipedgen::paper::swing_coefficients(biped::params_of(robot()));
  return b;
}

void stance_torso_paper(benchmark::State& state) {
  const auto& a = stance_coefficients();
  run_peer<3>(state,
              [&](const auto& q, const auto& qd, auto& H, auto& c, auto& G) { bipedgen::paper::stance_dynamics(a, q, qd, H, c, G); });
}

void stance_torso_hand(benchmark::State& state) {
  const auto& a = stance_coefficients();
  run_peer<3>(state, [&](const auto& q, const auto& qd, auto& H, auto& c, auto& G) { bipedgen::hand::stance_dynamics(a, q, qd, H, c, G); });
}

void swing_paper(benchmark::State& state) {
  const auto& b = swing_coefficients();
  run_peer<2>(state, [&](const auto& q, const auto& qd, auto& H, auto& c, auto& G) { bipedgen::paper::swing_dynamics(b, q, qd, H, c, G); });
}

void swing_hand(benchmark::State& state) {
  const auto& b = swing_coefficients();
  run_peer<2>(state, [&](const auto& q, const auto& qd, auto& H, auto& c, auto& G) { bipedgen::hand::swing_dynamics(b, q, qd, H, c, G); });
}

}  // namespace

BENCHMARK(run_generated<biped::StanceTorso, void>)->Name("stance_torso/generated");
BENCHMARK(stance_torso_paper)->Name("stance_torso/paper_closed_form");
BENCHMARK(stance_torso_hand)->Name("stance_torso/hand_written");
BENCHMARK(run_generated<biped::Swing, void>)->Name("swing/generated");
BENCHMARK(swing_paper)->Name("swing/paper_closed_form");
BENCHMARK(swing_hand)->Name("swing/hand_written");
BENCHMARK(run_generated<biped::FullSingleSupport, void>)->Name("full_ss/generated");
