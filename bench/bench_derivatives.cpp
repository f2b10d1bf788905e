// The derivatives the generator emits for the optimiser against forward-mode
// Eigen::AutoDiffScalar (fixed-size derivative vectors: no heap) over the same
// templated functions, on the same states, in one run. The ratio is the
// "derivatives/*/autodiff" time over the "derivatives/*/emitted" time.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <random>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "biped/io/parameter_file.hpp"
#include "biped/planning/generated_models.hpp"

namespace {

namespace fs = bipedgen::paper_biped::full_ss;
constexpr int kN = fs::kDof;
constexpr int kStates = 1024;

struct StateSamples {
  std::vector<fs::Vector<double>> q, qd, qdd;
  StateSamples() {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    for (int i = 0; i < kStates; ++i) {
      fs::Vector<double> a, b, c;
      for (int j = 0; j < kN; ++j) {
        a(j) = u(rng);
        b(j) = 4 * u(rng);
        c(j) = 20 * u(rng);
      }
      q.push_back(a);
      qd.push_back(b);
      qdd.push_back(c);
    }
  }
};

const StateSamples& samples() {
  static const StateSamples s;
  return s;
}

biped::ParameterSet robot() { return biped::load_parameters(BIPEDGEN_ROBOT_FILE); }

template <int M>
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, M, 1>>;

template <int M>
fs::Vector<AD<M>> seeded(const fs::Vector<double>& v, int first) {
  fs::Vector<AD<M>> out;
  for (int i = 0; i < kN; ++i) out(i) = AD<M>(v(i), M, first + i);
  return out;
}

template <int M>
fs::Constants<AD<M>> autodiff_constants() {
  return fs::constants(biped::params_of<AD<M>>(robot()));
}

void inverse_dynamics_emitted(benchmark::State& state) {
  const auto k = biped::constants_of<biped::FullSingleSupport>(robot());
  const StateSamples& s = samples();
  fs::Vector<double> tau;
  fs::Matrix<double> tau_q, tau_qd;
  int i = 0;
  for (auto _ : state) {
    fs::inverse_dynamics_jacobians(k, s.q[i], s.qd[i], s.qdd[i], tau, tau_q, tau_qd);
    benchmark::DoNotOptimize(tau_q.data());
    benchmark::DoNotOptimize(tau_qd.data());
    i = (i + 1) & (kStates - 1);
  }
}

// d tau/d(q, q') by AutoDiff over fs::inverse_dynamics (d tau/dq'' = H is not differentiated by either).
void inverse_dynamics_autodiff(benchmark::State& state) {
  const auto k = autodiff_constants<2 * kN>();
  const StateSamples& s = samples();
  int i = 0;
  for (auto _ : state) {
    const fs::Vector<AD<2 * kN>> tau =
        fs::inverse_dynamics(k, seeded<2 * kN>(s.q[i], 0), seeded<2 * kN>(s.qd[i], kN), s.qdd[i].cast<AD<2 * kN>>().eval());
    benchmark::DoNotOptimize(tau(kN - 1).derivatives().data());
    i = (i + 1) & (kStates - 1);
  }
}

void ground_reaction_emitted(benchmark::State& state) {
  const auto k = biped::constants_of<biped::FullSingleSupport>(robot());
  const StateSamples& s = samples();
  int i = 0;
  for (auto _ : state) {
    const Eigen::Matrix<double, 3, 3 * kN> J = fs::ground_reaction_jacobian(k, s.q[i], s.qd[i], s.qdd[i]);
    benchmark::DoNotOptimize(J.data());
    i = (i + 1) & (kStates - 1);
  }
}

void ground_reaction_autodiff(benchmark::State& state) {
  const auto k = autodiff_constants<3 * kN>();
  const StateSamples& s = samples();
  int i = 0;
  for (auto _ : state) {
    const Eigen::Matrix<AD<3 * kN>, 3, 1> r =
        fs::ground_reaction(k, seeded<3 * kN>(s.q[i], 0), seeded<3 * kN>(s.qd[i], kN), seeded<3 * kN>(s.qdd[i], 2 * kN));
    benchmark::DoNotOptimize(r(2).derivatives().data());
    i = (i + 1) & (kStates - 1);
  }
}

void sole_velocity_emitted(benchmark::State& state) {
  const auto k = biped::constants_of<biped::FullSingleSupport>(robot());
  const StateSamples& s = samples();
  int i = 0;
  for (auto _ : state) {
    // one set of sines and cosines for both, as the AutoDiff pass below has one for both
    const fs::Trig<double> tr = fs::trig(k, s.q[i]);
    const fs::PointJacobian<double> Jq = fs::soleR_velocity_jacobian(k, tr, s.q[i], s.qd[i]), J = fs::soleR_jacobian(k, tr, s.q[i]);
    benchmark::DoNotOptimize(Jq.data());
    benchmark::DoNotOptimize(J.data());
    i = (i + 1) & (kStates - 1);
  }
}

void sole_velocity_autodiff(benchmark::State& state) {
  const auto k = autodiff_constants<2 * kN>();
  const StateSamples& s = samples();
  int i = 0;
  for (auto _ : state) {
    const fs::Point<AD<2 * kN>> v = fs::soleR_jacobian(k, seeded<2 * kN>(s.q[i], 0)) * seeded<2 * kN>(s.qd[i], kN);
    benchmark::DoNotOptimize(v(1).derivatives().data());
    i = (i + 1) & (kStates - 1);
  }
}

}  // namespace

BENCHMARK(inverse_dynamics_emitted)->Name("derivatives/inverse_dynamics/emitted");
BENCHMARK(inverse_dynamics_autodiff)->Name("derivatives/inverse_dynamics/autodiff");
BENCHMARK(ground_reaction_emitted)->Name("derivatives/ground_reaction/emitted");
BENCHMARK(ground_reaction_autodiff)->Name("derivatives/ground_reaction/autodiff");
BENCHMARK(sole_velocity_emitted)->Name("derivatives/sole_velocity/emitted");
BENCHMARK(sole_velocity_autodiff)->Name("derivatives/sole_velocity/autodiff");
