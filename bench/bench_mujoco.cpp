// MuJoCo on the same models and states: the minimal pipeline (kinematics,
// composite inertia, RNE with flg_acc = 0) with the projection to the paper's
// coordinates, and the full mj_forward.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/mujoco/mujoco_dynamics.hpp"

namespace {

constexpr int kStates = 1024;

struct MujocoStates {
  std::vector<Eigen::VectorXd> q, qd;
  explicit MujocoStates(int n) {
    std::mt19937 rng(7);  // the same states as the generated-code benchmarks
    std::uniform_real_distribution<double> angle(-0.5, 0.5), rate(-2.0, 2.0);
    for (int i = 0; i < kStates; ++i) {
      Eigen::VectorXd a(n), b(n);
      for (int j = 0; j < n; ++j) {
        a(j) = angle(rng) * (j == 0 ? 0.1 : 1.0);
        b(j) = rate(rng);
      }
      q.push_back(a);
      qd.push_back(b);
    }
  }
};

void mujoco_minimal(benchmark::State& state, const char* model, int dof) {
  biped::MujocoDynamics mj(biped::mujoco_model(biped::load_parameters(BIPEDGEN_ROBOT_FILE), model));
  const MujocoStates s(dof);
  Eigen::MatrixXd H;
  Eigen::VectorXd bias;
  int i = 0;
  for (auto _ : state) {
    mj.bias_and_mass(s.q[i], s.qd[i], H, bias);
    benchmark::DoNotOptimize(H.data());
    benchmark::DoNotOptimize(bias.data());
    i = (i + 1) & (kStates - 1);
  }
}

void mujoco_forward(benchmark::State& state, const char* model, int dof) {
  biped::MujocoDynamics mj(biped::mujoco_model(biped::load_parameters(BIPEDGEN_ROBOT_FILE), model));
  const MujocoStates s(dof);
  int i = 0;
  for (auto _ : state) {
    mj.forward(s.q[i], s.qd[i]);
    i = (i + 1) & (kStates - 1);
  }
}

}  // namespace

BENCHMARK_CAPTURE(mujoco_minimal, stance_torso, "stance_torso", 3)->Name("stance_torso/mujoco_minimal");
BENCHMARK_CAPTURE(mujoco_forward, stance_torso, "stance_torso", 3)->Name("stance_torso/mujoco_forward");
BENCHMARK_CAPTURE(mujoco_minimal, swing, "swing", 2)->Name("swing/mujoco_minimal");
BENCHMARK_CAPTURE(mujoco_forward, swing, "swing", 2)->Name("swing/mujoco_forward");
BENCHMARK_CAPTURE(mujoco_minimal, full_ss, "full_ss", 5)->Name("full_ss/mujoco_minimal");
BENCHMARK_CAPTURE(mujoco_forward, full_ss, "full_ss", 5)->Name("full_ss/mujoco_forward");
