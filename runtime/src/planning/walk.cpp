#include "biped/planning/walk.hpp"
#include "biped/planning/step_placement.hpp"
#include "biped/planning/support_polygon.hpp"
#include "biped/planning/work_limits.hpp"
#include "bipedgen/common/input_error.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "biped/planning/joint_torques.hpp"
#include "biped/planning/zmp_reference.hpp"

namespace biped {
namespace {

double swing_knee_flexion(const RobotGeometry& g, const Q& q) { return g.beta + q(d1R) / g.R - q(th2R); }

// The torso's problem into `p`, reusing its storage.
void fill_balance_problem(const FullConstants& k, const std::vector<LowerBodySample>& lower_body, const GaitSpec& gait, double foot_weight,
                          TorsoBalanceProblem& p) {
  p.k = &k;
  p.lower_body = &lower_body;
  p.dt = gait.sample_period;
  p.fixed_foot_weight = foot_weight;
  p.zmp_ref.clear();
  for (const LowerBodySample& l : lower_body) p.zmp_ref.push_back(zmp_reference(gait, l.t));
}

}  // namespace

TorsoBalanceProblem balance_problem(const FullConstants& k, const std::vector<LowerBodySample>& lower_body, const GaitSpec& gait,
                                    double foot_weight) {
  TorsoBalanceProblem p{};
  fill_balance_problem(k, lower_body, gait, foot_weight, p);
  return p;
}

struct StepPlanner::Workspace {
  PeriodicTorsoSolver torso;
  TorsoBalanceProblem problem{};
};

namespace {
// Finite results only: a planned step with an inf or nan in it is an error naming what and when,
// and the inputs it came from, never a CSV of nans.
void check_finite(const StepPlan& step, const ParameterSet& robot, const GaitSpec& gait) {
  const auto fail = [&](const std::string& what, size_t i) {
    throw bipedgen::InputError(
        fmt::format("the planned step is not finite: {} at t = {:g} s (from the parameters in {} and the gait in {})", what,
                    static_cast<double>(i) * gait.sample_period, robot.file, gait.file));
  };
  for (size_t i = 0; i < step.lower.samples.size(); ++i) {
    const LowerBodySample& l = step.lower.samples[i];
    if (!l.q.allFinite() || !l.qd.allFinite() || !l.qdd.allFinite()) fail("the lower body's q, q' or q''", i);
    if (!std::isfinite(step.torso.theta[i]) || !std::isfinite(step.torso.rate[i]) || !std::isfinite(step.torso.acceleration[i]))
      fail("the torso angle th3 or its rates", i);
    if (!std::isfinite(step.zmp[i]) || !std::isfinite(step.kappa[i])) fail("the ZMP or kappa", i);
    if (!step.tau_decoupled[i].allFinite() || !step.tau_coupled[i].allFinite()) fail("a joint torque", i);
  }
}

GaitSpec checked_size(GaitSpec gait) {
  check_walk_size(gait);
  return gait;
}
}  // namespace

StepPlanner::StepPlanner(const ParameterSet& robot, GaitSpec gait)
    : gait_(checked_size(std::move(gait))),
      geometry_(geometry_of(robot)),
      models_(torque_models(robot)),
      work_(std::make_unique<Workspace>()) {}
StepPlanner::~StepPlanner() = default;

const StepPlan& StepPlanner::plan() {
  StepPlan& s = plan_;
  plan_lower_body(models_.full, geometry_, gait_, s.lower);
  fill_balance_problem(models_.full, s.lower.samples, gait_, models_.foot_weight, work_->problem);
  work_->torso.solve(work_->problem, s.torso);
  s.zmp.clear();
  s.kappa.clear();
  s.tau_decoupled.clear();
  s.tau_coupled.clear();
  for (size_t i = 0; i < s.lower.samples.size(); ++i) {
    LowerBodySample& l = s.lower.samples[i];
    l.q(th3) = s.torso.theta[i];
    l.qd(th3) = s.torso.rate[i];
    l.qdd(th3) = s.torso.acceleration[i];
    const bool ds = l.phase == Phase::double_support;
    const double x = s.torso.zmp[i];
    s.zmp.push_back(x);
    s.kappa.push_back(kappa(x, -gait_.step_length, ds));
    const bipedgen::paper_biped::full_ss::Trig<double> tr =
        bipedgen::paper_biped::full_ss::trig(models_.full, l.q);  // shared by all the torques' models
    s.tau_decoupled.push_back(decoupled_torques(models_, tr, l.q, l.qd, l.qdd, ds, s.kappa.back()));
    s.tau_coupled.push_back(coupled_torques(models_, tr, l.q, l.qd, l.qdd, ds, s.kappa.back()));
  }
  return s;
}

StepPlan plan_step(const ParameterSet& robot, const GaitSpec& gait) {
  StepPlanner planner(robot, gait);
  planner.plan();
  return planner.release();
}

Walk plan_walk(const ParameterSet& robot, const GaitSpec& gait) {
  check_walk_size(gait);  // before anything is allocated
  StepPlanner planner(robot, gait);
  const TorqueModels& models = planner.models();
  const auto started = std::chrono::steady_clock::now();
  const StepPlan& step = planner.plan();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  check_finite(step, robot, gait);

  Walk walk;
  walk.gait = gait;
  walk.full = models.full;
  walk.step_lower_body = step.lower.samples;
  walk.torso = step.torso;
  {
    const TorsoBalanceProblem problem = balance_problem(models.full, walk.step_lower_body, gait, models.foot_weight);
    for (double deg : kMarchStartDegrees) walk.marches.push_back({deg, march_torso(problem, deg * std::numbers::pi / 180)});
  }

  const RobotGeometry g = geometry_of(robot);
  WalkSummary& sum = walk.summary;
  sum.zmp_margin_min = std::numeric_limits<double>::infinity();
  sum.swing_clearance_min = std::numeric_limits<double>::infinity();
  sum.knee_flexion_min = std::numeric_limits<double>::infinity();
  std::array<double, 5> diff_max{}, coupled_max{}, ds_diff_max{}, ds_coupled_max{};
  const double Tds = gait.double_support_time(), Tss = gait.step_period - Tds;
  for (size_t i = 0; i < step.lower.samples.size(); ++i) {
    const LowerBodySample& l = step.lower.samples[i];
    const bool ds = l.phase == Phase::double_support;
    sum.zmp_margin_min = std::min(sum.zmp_margin_min, support_polygon(gait, 0, ds).margin(step.zmp[i]));
    if (ds) {
      for (size_t j = 0; j < 5; ++j) {
        ds_diff_max[j] =
            std::max(ds_diff_max[j], std::abs(step.tau_decoupled[i](static_cast<int>(j)) - step.tau_coupled[i](static_cast<int>(j))));
        ds_coupled_max[j] = std::max(ds_coupled_max[j], std::abs(step.tau_coupled[i](static_cast<int>(j))));
      }
    } else {
      const double tau = (l.t - Tds) / Tss;
      if (tau > 0.1 && tau < 0.9) sum.swing_clearance_min = std::min(sum.swing_clearance_min, l.swing_y);
      sum.knee_flexion_min = std::min(sum.knee_flexion_min, swing_knee_flexion(g, l.q));
      for (int j = 0; j < 5; ++j) {
        diff_max[static_cast<size_t>(j)] =
            std::max(diff_max[static_cast<size_t>(j)], std::abs(step.tau_decoupled[i](j) - step.tau_coupled[i](j)));
        coupled_max[static_cast<size_t>(j)] = std::max(coupled_max[static_cast<size_t>(j)], std::abs(step.tau_coupled[i](j)));
      }
    }
  }
  for (size_t j = 0; j < 5; ++j) {
    sum.decoupling_torque_error[j] = diff_max[j] / coupled_max[j];
    sum.blend_torque_error[j] = ds_diff_max[j] / ds_coupled_max[j];
  }
  sum.torso_periodicity_residual = step.torso.periodicity_residual;
  sum.q_jump_max = step.lower.q_jump_max;
  sum.qd_jump_max = step.lower.qd_jump_max;
  sum.planning_ms_per_step = ms;
  sum.steps = gait.steps;

  // the walk: the same step, legs swapped on odd steps, shifted one step forward each time
  for (int k = 0; k < gait.steps; ++k) {
    for (size_t i = 0; i < step.lower.samples.size(); ++i) {
      const LowerBodySample& l = step.lower.samples[i];
      const WalkSample in_step{l.t,
                               0,
                               l.phase,
                               l.q,
                               l.qd,
                               l.qdd,
                               step.zmp[i],
                               zmp_reference(gait, l.t),
                               step.kappa[i],
                               step.tau_decoupled[i],
                               step.tau_coupled[i],
                               l.swing_x,
                               l.swing_y,
                               0};
      walk.samples.push_back(placed_in_walk(in_step, k, gait.step_period, gait.step_length));
    }
  }
  sum.samples = static_cast<int>(walk.samples.size());
  return walk;
}

}  // namespace biped
