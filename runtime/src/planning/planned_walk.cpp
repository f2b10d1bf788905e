#include "biped/planning/planned_walk.hpp"

#include <algorithm>
#include <cmath>

#include "biped/planning/quintic_hermite.hpp"
#include "biped/planning/step_placement.hpp"
#include "biped/planning/work_limits.hpp"

namespace biped {
namespace {

// The step at time t in [a.t, b.t]: q, q', q'' by the quintic through both nodes; what is
// only reported (the ZMP, kappa, the torques, the swing sole) linearly; the phase of a.
WalkSample between(const WalkSample& a, const WalkSample& b, double t) {
  const double h = b.t - a.t, s = std::clamp((t - a.t) / h, 0.0, 1.0);
  WalkSample m = a;
  m.t = t;
  for (int i = 0; i < 5; ++i) {
    const Motion1 x = quintic_hermite({a.q(i), a.qd(i), a.qdd(i)}, {b.q(i), b.qd(i), b.qdd(i)}, h, s);
    m.q(i) = x.q, m.qd(i) = x.qd, m.qdd(i) = x.qdd;
  }
  const auto lerp = [s](double x, double y) { return x + s * (y - x); };
  m.x_zmp = lerp(a.x_zmp, b.x_zmp);
  m.zmp_reference = lerp(a.zmp_reference, b.zmp_reference);
  m.kappa = lerp(a.kappa, b.kappa);
  m.tau_decoupled = a.tau_decoupled + s * (b.tau_decoupled - a.tau_decoupled);
  m.tau_coupled = a.tau_coupled + s * (b.tau_coupled - a.tau_coupled);
  m.swing_x = lerp(a.swing_x, b.swing_x);
  m.swing_y = lerp(a.swing_y, b.swing_y);
  return m;
}

// One step at n equal samples from time 0 (the closing node is the next step's first sample).
std::vector<WalkSample> resampled(const PlannedStep& step, int n) {
  std::vector<WalkSample> out;
  out.reserve(static_cast<size_t>(n));
  size_t k = 0;
  for (int i = 0; i < n; ++i) {
    const double t = step.step_period * i / n;
    while (k + 2 < step.nodes.size() && step.nodes[k + 1].t <= t) ++k;
    out.push_back(between(step.nodes[k], step.nodes[k + 1], t));
  }
  return out;
}

}  // namespace

Walk walk_from_step(const PlannedStep& step, const GaitSpec& feet, int steps) {
  Walk walk;
  GaitSpec& g = walk.gait;
  g = feet;
  g.file = step.file;
  g.step_length = step.step_length;
  g.step_period = step.step_period;
  g.double_support_fraction = step.double_support_time / step.step_period;
  g.swing_clearance = step.swing_clearance;
  g.steps = steps;
  check_walk_size(g);  // before the count is made an integer
  const int n = std::max(2, static_cast<int>(std::lround(step.step_period / feet.sample_period)));
  g.sample_period = step.step_period / n;  // a whole number of samples per step
  const std::vector<WalkSample> one = resampled(step, n);
  walk.samples.reserve(static_cast<size_t>(n) * static_cast<size_t>(steps) + 1);
  const auto add = [&](const WalkSample& s, int k) { walk.samples.push_back(placed_in_walk(s, k, step.step_period, step.step_length)); };
  for (int k = 0; k < steps; ++k)
    for (const WalkSample& s : one) add(s, k);
  // the walk ends in the state the next step would start in, so its last landing is replayed too
  WalkSample close = step.nodes.back();
  close.phase = one.back().phase;
  add(close, steps - 1);
  walk.summary.steps = steps;
  walk.summary.samples = static_cast<int>(walk.samples.size());
  return walk;
}

}  // namespace biped
