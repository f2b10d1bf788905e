#include "biped/optimize/initial_guess.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace biped {

namespace fs = bipedgen::paper_biped::full_ss;

namespace {

// The rear leg's (d1R, th2R) that puts the rear sole at (-L, 0), by Newton on the emitted position and Jacobian.
Q start_pose(const StanceModel& m, const ProblemSpec& p) {
  const double lean = -std::asin(std::min(0.9, p.step_length / 2 / 0.82)), bend = 0.1;
  Q q;
  q(d1L) = m.R * (lean + bend / 2 - m.beta);
  q(th2L) = lean - bend / 2;
  q(th3) = 0;
  q(d1R) = m.R * (-lean + bend / 2 - m.beta);
  q(th2R) = -lean - bend / 2;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const fs::Point<double> miss = fs::soleR_position(m.k, q) - fs::Point<double>(-p.step_length, 0);
    if (miss.norm() < 1e-12) break;
    const fs::PointJacobian<double> J = fs::soleR_jacobian(m.k, q);
    Eigen::Matrix2d A;
    A << J.col(d1R), J.col(th2R);
    const Eigen::Vector2d step = A.colPivHouseholderQr().solve(miss);
    q(d1R) -= step(0);
    q(th2R) -= step(1);
  }
  return q;
}

}  // namespace

std::vector<double> initial_guess(const StanceModel& m, const ProblemSpec& p, const Transcription& t) {
  const Q q0 = start_pose(m, p), q1 = swap_legs(q0);
  const double T = p.step_period(), lift_off = t.lift_off() * t.h(), w = std::numbers::pi / (T - lift_off);
  // in single support the swing shank swings back against its thigh (knee flexion grows by `lift` rad)
  const double lift = 0.6;
  std::vector<double> x(static_cast<size_t>(t.variables()));
  for (int k = 0; k < t.nodes(); ++k) {
    const double time = k * t.h(), s = time / T, swing = std::max(0.0, time - lift_off);
    Q q = (1 - s) * q0 + s * q1, qd = (q1 - q0) / T, qdd = Q::Zero();
    q(d1R) += m.R * lift * std::sin(w * swing);
    if (time >= lift_off) {
      qd(d1R) += m.R * lift * w * std::cos(w * swing);
      qdd(d1R) -= m.R * lift * w * w * std::sin(w * swing);
    }
    set_node_state(x, k, {q, qd, qdd});
    if (t.double_support(k)) {  // the load passes linearly from the rear sole to the front one
      const Eigen::Vector3d r = fs::ground_reaction(m.k, q, qd, qdd);
      const double rear_share = 1 - static_cast<double>(k) / t.lift_off();
      x[static_cast<size_t>(t.force(k, 0))] = rear_share * r(0);
      x[static_cast<size_t>(t.force(k, 1))] = rear_share * r(1);
      x[static_cast<size_t>(t.force(k, 2))] = 0;
    }
  }
  if (t.free_double_support())  // as spaced above, inside its bounds (round(mid N) / N may not be, for narrow ones)
    x[static_cast<size_t>(t.double_support_time())] =
        std::clamp(t.lift_off() * t.h(), p.double_support_min * p.step_period(), p.double_support_max * p.step_period());
  return x;
}

}  // namespace biped
