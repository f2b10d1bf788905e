#include "biped/optimize/scripted_start.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace biped {

namespace fs = bipedgen::paper_biped::full_ss;

namespace {

void require_same(const ProblemSpec& p, const char* key, double asked, double walked, const char* unit) {
  if (std::abs(asked - walked) > 1e-6 * std::max(1.0, std::abs(walked)))
    throw bipedgen::InputError(
        fmt::format("{}: {} is {:.6g} {}, the scripted gait's is {:.6g} {}: a start from the scripted gait needs "
                    "the same",
                    p.file, key, asked, unit, walked, unit));
}

// Step 0's state at time t (linear between its samples).
NodeState state_at(const Walk& walk, double t) {
  const double dt = walk.gait.sample_period;
  const size_t last = static_cast<size_t>(walk.gait.samples_per_step()) - 1;
  const size_t i = std::min(last - 1, static_cast<size_t>(t / dt));
  const WalkSample &a = walk.samples[i], &b = walk.samples[i + 1];
  const double w = std::clamp((t - a.t) / dt, 0.0, 1.0);
  return {(1 - w) * a.q + w * b.q, (1 - w) * a.qd + w * b.qd, (1 - w) * a.qdd + w * b.qdd};
}

double kappa_at(const Walk& walk, double t) {
  const size_t i = std::min(walk.samples.size() - 1, static_cast<size_t>(std::lround(t / walk.gait.sample_period)));
  return walk.samples[i].kappa;
}

}  // namespace

NlpPoint scripted_start(const Walk& walk, const ProblemSpec& problem, const StanceModel& model) {
  const GaitSpec& g = walk.gait;
  if (problem.double_support_free())
    throw bipedgen::InputError(
        fmt::format("{}: double_support_fraction is free: a start from the scripted gait needs it fixed, as the "
                    "scripted gait's {:.6g}",
                    problem.file, walk.gait.double_support_fraction));
  require_same(problem, "speed", problem.speed, g.step_length / g.step_period, "m/s");
  require_same(problem, "step_length", problem.step_length, g.step_length, "m");
  require_same(problem, "double_support_fraction", problem.double_support_fraction, g.double_support_fraction, "");
  if (problem.paper.on) {  // the same constraints the scripted gait keeps
    constexpr double degree = std::numbers::pi / 180;
    require_same(problem, "alpha_deg", problem.paper.alpha / degree, g.alpha / degree, "deg");
    require_same(problem, "zmp_reference.single_support_travel", problem.paper.zmp_single_support_travel, g.zmp_single_support_travel, "m");
    if (problem.paper.zmp_shape != g.zmp_shape)
      throw bipedgen::InputError(
          fmt::format("{}: zmp_reference.shape is not the scripted gait's: a start from the scripted gait needs the same", problem.file));
  }
  if (walk.samples.size() < static_cast<size_t>(g.samples_per_step()) + 1)
    throw bipedgen::InternalError("scripted_start: the walk has less than one step of samples");
  const Transcription t(problem);
  NlpPoint start;
  start.x.assign(static_cast<size_t>(t.variables()), 0.0);
  for (int k = 0; k < t.nodes(); ++k) {
    NodeState s = state_at(walk, k * t.h());
    if (k == t.intervals()) {  // the end of the step: its start with the legs swapped
      const NodeState first = state_at(walk, 0);
      s = {swap_legs(first.q), swap_legs(first.qd), swap_legs(first.qdd)};
    }
    set_node_state(start.x, k, s);
    if (!t.double_support(k)) continue;
    const Eigen::Vector3d r = fs::ground_reaction(model.k, s.q, s.qd, s.qdd);
    const double rear_share = k == t.lift_off() ? 0.0 : 1 - kappa_at(walk, k * t.h());
    start.x[static_cast<size_t>(t.force(k, 0))] = rear_share * r(0);
    start.x[static_cast<size_t>(t.force(k, 1))] = rear_share * (r(1) + model.foot_weight);
  }
  return start;
}

}  // namespace biped
