#include "biped/optimize/initial_guess.hpp"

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
  const double T = p.step_period(), w = std::numbers::pi / T;
  // mid-step lift: the swing shank swings back against its thigh (knee flexion grows by `lift` rad)
  const double lift = 0.6;
  std::vector<double> x(static_cast<size_t>(t.variables()));
  for (int k = 0; k < t.nodes(); ++k) {
    const double time = k * t.h(), s = time / T;
    Q q = (1 - s) * q0 + s * q1, qd = (q1 - q0) / T, qdd = Q::Zero();
    q(d1R) += m.R * lift * std::sin(w * time);
    qd(d1R) += m.R * lift * w * std::cos(w * time);
    qdd(d1R) -= m.R * lift * w * w * std::sin(w * time);
    for (int i = 0; i < Transcription::kDof; ++i) {
      x[static_cast<size_t>(Transcription::q(k, i))] = q(i);
      x[static_cast<size_t>(Transcription::qd(k, i))] = qd(i);
      x[static_cast<size_t>(Transcription::qdd(k, i))] = qdd(i);
    }
  }
  return x;
}

}  // namespace biped
