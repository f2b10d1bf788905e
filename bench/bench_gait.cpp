// One full step of planning at 1 ms sampling: lower body, periodic torso
// balance, ZMP and torques (what must fit in a step to re-plan while walking),
// beside the paper's own torso procedure (forward marching) on the same step.
#include <benchmark/benchmark.h>

#include <numbers>

#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/planning/generated_models.hpp"
#include "biped/planning/state.hpp"
#include "biped/planning/walk.hpp"

namespace {

void gait_plan_step(benchmark::State& state) {
  const biped::ParameterSet robot = biped::load_parameters(BIPEDGEN_ROBOT_FILE);
  const biped::GaitSpec gait = biped::load_gait(BIPEDGEN_GAIT_FILE);
  for (auto _ : state) {
    const biped::StepPlan plan = biped::plan_step(robot, gait);
    benchmark::DoNotOptimize(plan.zmp.data());
  }
  state.counters["samples"] = gait.samples_per_step();
}

// The re-planning case: one planner, its storage reused from step to step.
void gait_replan_step(benchmark::State& state) {
  const biped::ParameterSet robot = biped::load_parameters(BIPEDGEN_ROBOT_FILE);
  const biped::GaitSpec gait = biped::load_gait(BIPEDGEN_GAIT_FILE);
  biped::StepPlanner planner(robot, gait);
  for (auto _ : state) {
    const biped::StepPlan& plan = planner.plan();
    benchmark::DoNotOptimize(plan.zmp.data());
  }
  state.counters["samples"] = gait.samples_per_step();
}

void gait_lower_body(benchmark::State& state) {
  const biped::ParameterSet robot = biped::load_parameters(BIPEDGEN_ROBOT_FILE);
  const biped::GaitSpec gait = biped::load_gait(BIPEDGEN_GAIT_FILE);
  const auto k = biped::constants_of<biped::FullSingleSupport>(robot);
  for (auto _ : state) {
    const auto plan = biped::plan_lower_body(k, biped::geometry_of(robot), gait);
    benchmark::DoNotOptimize(plan.samples.data());
  }
}

void gait_torso_march(benchmark::State& state) {
  const biped::ParameterSet robot = biped::load_parameters(BIPEDGEN_ROBOT_FILE);
  const biped::GaitSpec gait = biped::load_gait(BIPEDGEN_GAIT_FILE);
  const auto k = biped::constants_of<biped::FullSingleSupport>(robot);
  const auto lower = biped::plan_lower_body(k, biped::geometry_of(robot), gait);
  const auto p = biped::params_of(robot);
  const biped::TorsoBalanceProblem problem = biped::balance_problem(k, lower.samples, gait, p.m0 * p.g);
  for (auto _ : state) {
    const auto march = biped::march_torso(problem, -6 * std::numbers::pi / 180);
    benchmark::DoNotOptimize(march.theta.data());
  }
}

}  // namespace

BENCHMARK(gait_plan_step)->Name("gait/plan_one_step")->Unit(benchmark::kMillisecond);
BENCHMARK(gait_replan_step)->Name("gait/replan_step")->Unit(benchmark::kMillisecond);
BENCHMARK(gait_lower_body)->Name("gait/lower_body_only")->Unit(benchmark::kMillisecond);
BENCHMARK(gait_torso_march)->Name("gait/paper_marching_one_start")->Unit(benchmark::kMillisecond);
