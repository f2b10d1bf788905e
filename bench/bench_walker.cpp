// The replay's control law per MuJoCo timestep (with MuJoCo's floating-base
// inverse dynamics, and with the generated model), beside one MuJoCo step of
// the same walker; and the floating-base inverse dynamics in MuJoCo beside the
// generated inverse dynamics it equals in single support (same states: the
// plan's single-support samples).
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <vector>

#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/mujoco/floating_inverse_dynamics.hpp"
#include "biped/mujoco/floating_walker.hpp"
#include "biped/mujoco/generated_controller.hpp"
#include "biped/mujoco/walk_tracking.hpp"
#include "biped/mujoco/walker_pose.hpp"
#include "biped/planning/generated_models.hpp"
#include "biped/planning/walk.hpp"
#include "bipedgen/paper_biped/full_ss.hpp"

namespace {

struct WalkerBench {
  biped::ParameterSet robot = biped::load_parameters(BIPEDGEN_ROBOT_FILE);
  biped::GaitSpec gait = biped::load_gait(BIPEDGEN_GAIT_FILE);
  biped::Walk walk = biped::plan_walk(robot, gait);
  biped::FullConstants k = biped::constants_of<biped::FullSingleSupport>(robot);
  biped::FloatingConstants floating = biped::Floating::constants(biped::params_of(robot));
  double R = biped::params_of(robot).R;
  biped::FloatingWalker walker{robot, {}};
  biped::DataHandle data = biped::make_data(walker.model());
  std::vector<const biped::WalkSample*> single_support;
  std::vector<biped::QposVector> qpos, qvel;

  WalkerBench() {
    mjData* d = data.get();
    for (const biped::WalkSample& s : walk.samples)
      if (s.step == 0 && s.phase == biped::Phase::single_support) single_support.push_back(&s);
    for (const biped::WalkSample* s : single_support) {
      walker.set_state(d, biped::walker_state(floating, s->q, s->qd, {true, 0}));
      qpos.emplace_back(Eigen::Map<const biped::QposVector>(d->qpos));
      qvel.emplace_back(Eigen::Map<const biped::QposVector>(d->qvel));
    }
  }
  static biped::PlanState plan(const biped::WalkSample& s) { return {s.q, s.qd, s.qdd, false, true}; }
  // MuJoCo's state i, as the replay reads it
  biped::WalkerState measured(size_t i) {
    mjData* d = data.get();
    Eigen::Map<biped::QposVector>(d->qpos) = qpos[i];
    Eigen::Map<biped::QposVector>(d->qvel) = qvel[i];
    return walker.state(d);
  }
  std::span<const double> span(const biped::QposVector& v) const { return {v.data(), static_cast<size_t>(v.size())}; }
};

void walker_control_step(benchmark::State& state) {
  WalkerBench b;
  biped::FloatingInverseDynamics inverse(b.walker);
  size_t i = 0;
  for (auto _ : state) {
    const biped::WalkerState measured = b.measured(i);
    const biped::Q q = biped::absolute_joints(measured.q, b.R), qd = biped::absolute_joints(measured.qd, b.R);
    const biped::Q wanted = biped::desired_acceleration(b.k, WalkerBench::plan(*b.single_support[i]), q, qd, {});
    const biped::WalkerQ qdd = biped::walker_acceleration(b.floating, b.R, measured, wanted, biped::level_tie(measured, true, {}), true);
    const biped::InverseDynamicsSolution sol = inverse.solve(b.span(b.qpos[i]), b.span(b.qvel[i]), qdd, {true, false, false, 0});
    const biped::QposVector qfrc = b.walker.generalized_forces(sol.tau);
    benchmark::DoNotOptimize(qfrc.data());
    i = (i + 1) % b.single_support.size();
  }
}

void walker_generated_control_step(benchmark::State& state) {
  WalkerBench b;
  const biped::GeneratedController control(b.robot, b.gait, {b.walker.sole_inertia(0), b.walker.sole_inertia(1)});
  size_t i = 0;
  for (auto _ : state) {
    const biped::WalkerState measured = b.measured(i);
    const biped::PlanState plan = WalkerBench::plan(*b.single_support[i]);
    const biped::Q q = biped::absolute_joints(measured.q, b.R), qd = biped::absolute_joints(measured.qd, b.R);
    const biped::Q wanted = biped::desired_acceleration(b.k, plan, q, qd, {});
    const biped::QposVector qfrc = b.walker.generalized_forces(control.torques(plan, q, qd, wanted, biped::level_tie(measured, true, {})));
    benchmark::DoNotOptimize(qfrc.data());
    i = (i + 1) % b.single_support.size();
  }
}

void walker_mujoco_inverse_dynamics(benchmark::State& state) {
  WalkerBench b;
  biped::FloatingInverseDynamics inverse(b.walker);
  std::vector<biped::WalkerQ> qdd;
  for (size_t i = 0; i < b.single_support.size(); ++i)
    qdd.push_back(biped::walker_acceleration(b.floating, b.R, b.measured(i), b.single_support[i]->qdd, 0, true));
  size_t i = 0;
  for (auto _ : state) {
    const biped::InverseDynamicsSolution sol = inverse.solve(b.span(b.qpos[i]), b.span(b.qvel[i]), qdd[i], {true, false, false, 0});
    benchmark::DoNotOptimize(sol.tau.data());
    i = (i + 1) % b.single_support.size();
  }
}

void walker_generated_inverse_dynamics(benchmark::State& state) {
  WalkerBench b;
  size_t i = 0;
  for (auto _ : state) {
    const biped::WalkSample& s = *b.single_support[i];
    const biped::Q tau = bipedgen::paper_biped::full_ss::inverse_dynamics(b.k, s.q, s.qd, s.qdd);
    benchmark::DoNotOptimize(tau.data());
    i = (i + 1) % b.single_support.size();
  }
}

void walker_mj_step(benchmark::State& state) {
  WalkerBench b;
  mjModel* m = b.walker.model();
  mjData* d = b.data.get();
  size_t i = 0;
  for (auto _ : state) {
    // (the state's copy is in the timing: a few ns)
    Eigen::Map<biped::QposVector>(d->qpos) = b.qpos[i];
    Eigen::Map<biped::QposVector>(d->qvel) = b.qvel[i];
    d->qpos[1] -= 2e-4;  // base_z: the stance sole pressed into the floor as in the replay
    mj_step(m, d);
    i = (i + 1) % b.single_support.size();
  }
}

}  // namespace

BENCHMARK(walker_control_step)->Name("walker/control_step");
BENCHMARK(walker_generated_control_step)->Name("walker/generated_control_step");
BENCHMARK(walker_mujoco_inverse_dynamics)->Name("walker/mujoco_inverse_dynamics");
BENCHMARK(walker_generated_inverse_dynamics)->Name("walker/generated_inverse_dynamics");
BENCHMARK(walker_mj_step)->Name("walker/mj_step");
