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
#include "biped/mujoco/generated_controller.hpp"
#include "biped/mujoco/walk_tracking.hpp"
#include "biped/mujoco/walker_mjcf.hpp"
#include "biped/planning/generated_models.hpp"
#include "biped/planning/walk.hpp"
#include "bipedgen/paper_biped/full_ss.hpp"

namespace {

struct WalkerBench {
  biped::ParameterSet robot = biped::load_parameters(BIPEDGEN_ROBOT_FILE);
  biped::GaitSpec gait = biped::load_gait(BIPEDGEN_GAIT_FILE);
  biped::Walk walk = biped::plan_walk(robot, gait);
  biped::FullConstants k = biped::constants_of<biped::FullSingleSupport>(robot);
  biped::RobotGeometry geometry = biped::geometry_of(robot);
  biped::ModelHandle model = biped::load_walker(robot, gait, {});
  biped::DataHandle data = biped::make_data(model.get());
  std::vector<const biped::WalkSample*> single_support;
  std::vector<biped::WalkerVector> qpos, qvel;

  WalkerBench() {
    for (const biped::WalkSample& s : walk.samples)
      if (s.step == 0 && s.phase == biped::Phase::single_support) single_support.push_back(&s);
    for (const biped::WalkSample* s : single_support) {
      qpos.push_back(biped::walker_pose(k, geometry, biped::level_soles(s->q), {true, 0}));
      qvel.push_back(biped::walker_velocity(k, geometry, biped::level_soles(s->q), biped::level_soles(s->qd), {true, 0}));
    }
  }
  static biped::PlanState plan(const biped::WalkSample& s) { return {s.q, s.qd, s.qdd, false, true}; }
};

void walker_control_step(benchmark::State& state) {
  WalkerBench b;
  biped::FloatingInverseDynamics inverse(b.model.get(), biped::params_of(b.robot).R);
  size_t i = 0;
  for (auto _ : state) {
    const biped::WalkerCoordinates measured = biped::measured_coordinates(b.geometry, b.qpos[i].data());
    const biped::WalkerCoordinates rate = biped::measured_rates(b.geometry, b.qvel[i].data());
    const biped::WalkerCoordinates wanted = biped::desired_acceleration(b.k, WalkerBench::plan(*b.single_support[i]), measured, rate, {});
    const biped::WalkerVector qacc = biped::walker_acceleration(b.k, b.geometry, measured, rate, wanted, {true, 0});
    const biped::InverseDynamicsSolution sol = inverse.solve(b.qpos[i], b.qvel[i], qacc, {true, false, false, 0});
    benchmark::DoNotOptimize(sol.tau.data());
    i = (i + 1) % b.single_support.size();
  }
}

void walker_generated_control_step(benchmark::State& state) {
  WalkerBench b;
  const biped::GeneratedController control(b.robot, b.gait, biped::sole_inertia(b.robot, b.gait));
  size_t i = 0;
  for (auto _ : state) {
    const biped::WalkerCoordinates measured = biped::measured_coordinates(b.geometry, b.qpos[i].data());
    const biped::WalkerCoordinates rate = biped::measured_rates(b.geometry, b.qvel[i].data());
    const biped::PlanState plan = WalkerBench::plan(*b.single_support[i]);
    const biped::WalkerCoordinates wanted = biped::desired_acceleration(b.k, plan, measured, rate, {});
    const Eigen::Matrix<double, 6, 1> tau = control.torques(plan, measured, rate, wanted);
    benchmark::DoNotOptimize(tau.data());
    i = (i + 1) % b.single_support.size();
  }
}

void walker_mujoco_inverse_dynamics(benchmark::State& state) {
  WalkerBench b;
  biped::FloatingInverseDynamics inverse(b.model.get(), biped::params_of(b.robot).R);
  std::vector<biped::WalkerVector> qacc;
  for (const biped::WalkSample* s : b.single_support) {
    qacc.push_back(biped::walker_acceleration(b.k, b.geometry, biped::level_soles(s->q), biped::level_soles(s->qd),
                                              biped::level_soles(s->qdd), {true, 0}));
  }
  size_t i = 0;
  for (auto _ : state) {
    const biped::InverseDynamicsSolution sol = inverse.solve(b.qpos[i], b.qvel[i], qacc[i], {true, false, false, 0});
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
  mjModel* m = b.model.get();
  mjData* d = b.data.get();
  size_t i = 0;
  for (auto _ : state) {
    // (the 22-number copy is in the timing: a few ns)
    for (int j = 0; j < biped::kWalkerJoints; ++j)
      d->qpos[j] = b.qpos[i][static_cast<size_t>(j)], d->qvel[j] = b.qvel[i][static_cast<size_t>(j)];
    d->qpos[biped::root_z] -= 2e-4;  // the stance sole pressed into the floor as in the replay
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
