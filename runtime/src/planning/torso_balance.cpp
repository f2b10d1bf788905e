#include "biped/planning/torso_balance.hpp"

#include "biped/planning/cyclic_tridiagonal.hpp"

#include <memory>

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace biped {
namespace fs = bipedgen::paper_biped::full_ss;

namespace {

struct Residual {
  double value;
  double d_theta, d_rate, d_acceleration;
};

// Per sample, the ZMP equation as a polynomial in the torso's sin, cos, rate
// and acceleration (the generated zmp_split): r = sum_m w_m monomial_m + w_0.
struct ZmpEquation {
  std::array<double, fs::kZmpSplitTerms> w, moment, force;
  double constant;
};

// The ZMP itself from the split: moment / (force + the fixed foot's weight).
double zmp_from_split(const ZmpEquation& e, double foot_weight, double th, double rate, double acc);

void fill_zmp_equations(const TorsoBalanceProblem& p, std::vector<ZmpEquation>& out) {
  out.clear();
  out.reserve(p.lower_body->size());
  std::array<double, fs::kZmpSplitTerms> moment{}, force{};
  for (size_t i = 0; i < p.lower_body->size(); ++i) {
    const LowerBodySample& s = (*p.lower_body)[i];
    fs::zmp_split(*p.k, s.q, s.qd, s.qdd, moment, force);
    ZmpEquation e{};
    e.moment = moment;
    e.force = force;
    for (int m = 0; m < fs::kZmpSplitTerms; ++m)
      e.w[static_cast<size_t>(m)] = moment[static_cast<size_t>(m)] - p.zmp_ref[i] * force[static_cast<size_t>(m)];
    e.constant = -p.zmp_ref[i] * p.fixed_foot_weight;
    out.push_back(e);
  }
}

std::vector<ZmpEquation> zmp_equations(const TorsoBalanceProblem& p) {
  std::vector<ZmpEquation> out;
  fill_zmp_equations(p, out);
  return out;
}

double power(double x, int n) {
  double r = 1;
  for (int k = 0; k < n; ++k) r *= x;
  return r;
}

double zmp_from_split(const ZmpEquation& e, double foot_weight, double th, double rate, double acc) {
  const double s = std::sin(th), c = std::cos(th);
  double moment = 0, force = foot_weight;
  for (int m = 0; m < fs::kZmpSplitTerms; ++m) {
    const int* x = fs::kZmpSplitExponents[m];
    const double mono = power(s, x[0]) * power(c, x[1]) * power(rate, x[2]) * power(acc, x[3]);
    moment += e.moment[static_cast<size_t>(m)] * mono;
    force += e.force[static_cast<size_t>(m)] * mono;
  }
  return moment / force;
}

// r and its derivatives with respect to theta3, theta3', theta3''.
Residual residual(const ZmpEquation& e, double th, double rate, double acc) {
  const double s = std::sin(th), c = std::cos(th);
  Residual r{e.constant, 0, 0, 0};
  for (int m = 0; m < fs::kZmpSplitTerms; ++m) {
    const int* x = fs::kZmpSplitExponents[m];
    const double w = e.w[static_cast<size_t>(m)];
    const double ps = power(s, x[0]), pc = power(c, x[1]), pr = power(rate, x[2]), pa = power(acc, x[3]);
    r.value += w * ps * pc * pr * pa;
    // d(s^a c^b)/dth = a s^(a-1) c^(b+1) - b s^(a+1) c^(b-1)
    const double dtrig =
        (x[0] != 0 ? x[0] * power(s, x[0] - 1) * power(c, x[1] + 1) : 0) - (x[1] != 0 ? x[1] * power(s, x[0] + 1) * power(c, x[1] - 1) : 0);
    r.d_theta += w * dtrig * pr * pa;
    if (x[2] != 0) r.d_rate += w * ps * pc * x[2] * power(rate, x[2] - 1) * pa;
    if (x[3] != 0) r.d_acceleration += w * ps * pc * pr * x[3] * power(acc, x[3] - 1);
  }
  return r;
}

double weight_scale(const TorsoBalanceProblem& p) {
  const LowerBodySample& s = p.lower_body->front();
  return std::abs(fs::zmp_vertical_force(*p.k, s.q, Q::Zero().eval(), Q::Zero().eval())) + p.fixed_foot_weight;
}

}  // namespace

namespace {

// The periodic system: the ZMP equation at every node i = 0..K-1 with the
// differences (23)-(24) taken cyclically (node -1 is node K-1, node K is node
// 0), so theta3 and its rate are the same at the start and the end of the step.
struct PeriodicSystem {
  const std::vector<ZmpEquation>& equations;
  int K;
  double dt;

  [[nodiscard]] int wrap(int i) const { return (i + K) % K; }

  // r, and the Jacobian's three cyclic diagonals when `band` is given
  struct Band {
    Eigen::VectorXd lower, diag, upper;
  };

  double evaluate(const Eigen::VectorXd& th, Eigen::VectorXd& r, Band* jac, int* worst_at) const {
    if (jac) {
      jac->lower.resize(K);
      jac->diag.resize(K);
      jac->upper.resize(K);
    }
    double worst = 0;
    for (int i = 0; i < K; ++i) {
      const int a = wrap(i - 1), b = wrap(i + 1);
      const double rate = (th(b) - th(a)) / (2 * dt), acc = (th(b) - 2 * th(i) + th(a)) / (dt * dt);
      const Residual e = residual(equations[static_cast<size_t>(i)], th(i), rate, acc);
      r(i) = e.value;
      if (std::abs(e.value) > worst) {
        worst = std::abs(e.value);
        if (worst_at) *worst_at = i;
      }
      if (jac) {
        jac->lower(i) = -e.d_rate / (2 * dt) + e.d_acceleration / (dt * dt);
        jac->diag(i) = e.d_theta - 2 * e.d_acceleration / (dt * dt);
        jac->upper(i) = e.d_rate / (2 * dt) + e.d_acceleration / (dt * dt);
      }
    }
    return worst;
  }
};

// Solve r_i(prev, mid, x) = 0 for x: one step of the paper's marching. With
// rest_start, theta3'(0) = 0 makes the node before equal to the one after (prev = x).
double march_one(const ZmpEquation& eq, double prev, double mid, double guess, double dt, bool* converged, bool rest_start = false) {
  double x = guess;
  *converged = false;
  for (int it = 0; it < 30 && std::isfinite(x); ++it) {
    const double before = rest_start ? x : prev;
    const Residual e = residual(eq, mid, (x - before) / (2 * dt), (x - 2 * mid + before) / (dt * dt));
    const double slope = rest_start ? 2 * e.d_acceleration / (dt * dt) : e.d_rate / (2 * dt) + e.d_acceleration / (dt * dt);
    const double step = e.value / slope;
    x -= step;
    if (std::abs(step) < 1e-14 * (1 + std::abs(x))) {
      *converged = true;
      break;
    }
  }
  return x;
}

}  // namespace

struct PeriodicTorsoSolver::Storage {
  std::vector<ZmpEquation> equations;
  Eigen::VectorXd th, r, trial_r, step, trial;
  PeriodicSystem::Band jac, trial_jac;
  CyclicTridiagonalSolver cyclic;
};

PeriodicTorsoSolver::PeriodicTorsoSolver() : storage_(std::make_unique<Storage>()) {}
PeriodicTorsoSolver::~PeriodicTorsoSolver() = default;

TorsoTrajectory solve_periodic_torso(const TorsoBalanceProblem& p) {
  PeriodicTorsoSolver solver;
  TorsoTrajectory out;
  solver.solve(p, out);
  return out;
}

void PeriodicTorsoSolver::solve(const TorsoBalanceProblem& p, TorsoTrajectory& out) {
  Storage& w = *storage_;
  const int K = static_cast<int>(p.lower_body->size());
  const double dt = p.dt, T = K * dt;
  fill_zmp_equations(p, w.equations);
  const std::vector<ZmpEquation>& equations = w.equations;
  const double scale = weight_scale(p), tolerance = 1e-10 * scale;
  const PeriodicSystem system{equations, K, dt};
  Eigen::VectorXd &th = w.th, &r = w.r, &trial_r = w.trial_r, &step = w.step, &trial = w.trial;
  th.setZero(K);
  r.resize(K);
  trial_r.resize(K);
  out.iterations = 0;
  out.diverged = false;
  out.diverged_at = 0;
  int worst_at = 0;
  double worst = 0;
  PeriodicSystem::Band &jac = w.jac, &trial_jac = w.trial_jac;
  worst = system.evaluate(th, r, &jac, &worst_at);
  for (int it = 0; it < 60; ++it) {
    out.iterations = it;
    if (worst < tolerance) break;
    if (!w.cyclic.solve(jac.lower, jac.diag, jac.upper, r, step)) {
      throw BalanceError(fmt::format("torso balance: the Newton system is singular at iteration {}", it));
    }
    // damped Newton: halve the step until the residual decreases (and the torso stays upright);
    // the accepted trial's residual and Jacobian serve the next iteration
    const double merit = r.squaredNorm();
    double lambda = 1;
    int trial_worst_at = 0;
    double trial_worst = 0;
    for (; lambda > 1e-4; lambda /= 2) {
      trial = th - lambda * step;
      if (!trial.allFinite() || trial.cwiseAbs().maxCoeff() > std::numbers::pi / 2) continue;
      trial_worst = system.evaluate(trial, trial_r, &trial_jac, &trial_worst_at);
      if (trial_r.squaredNorm() < merit) break;
    }
    if (lambda <= 1e-4) break;  // no descent: reported below
    th -= lambda * step;
    r.swap(trial_r);
    std::swap(jac, trial_jac);
    worst = trial_worst;
    worst_at = trial_worst_at;
  }
  if (!(worst < tolerance)) {
    const double t = worst_at * dt;
    throw BalanceError(
        fmt::format("torso balance: no torso motion found that holds the ZMP on its reference; worst at t = {:.4f} s, "
                    "moment residual {:.3g} N m (the ZMP {:.3g} m off its reference)",
                    t, worst, worst / scale));
  }
  out.theta.assign(th.data(), th.data() + K);
  out.rate.resize(static_cast<size_t>(K));
  out.acceleration.resize(static_cast<size_t>(K));
  for (int i = 0; i < K; ++i) {
    const double prev = th(system.wrap(i - 1)), next = th(system.wrap(i + 1));
    out.rate[static_cast<size_t>(i)] = (next - prev) / (2 * dt);
    out.acceleration[static_cast<size_t>(i)] = (next - 2 * th(i) + prev) / (dt * dt);
  }
  // Periodicity, checked by marching: from the last two nodes, the ZMP equation
  // gives theta3(T) and then theta3(T + dt); they must close onto the start.
  bool ok1 = false, ok2 = false;
  // (guesses by extrapolation, not the answer we expect)
  const double end = march_one(equations[static_cast<size_t>(K - 1)], th(K - 2), th(K - 1), 2 * th(K - 1) - th(K - 2), dt, &ok1);
  const double after = march_one(equations[0], th(K - 1), end, 2 * end - th(K - 1), dt, &ok2);
  const double end_rate = (after - th(K - 1)) / (2 * dt), start_rate = (th(1) - th(K - 1)) / (2 * dt);
  out.periodicity_residual =
      ok1 && ok2 ? std::abs(end - th(0)) + T * std::abs(end_rate - start_rate) : std::numeric_limits<double>::infinity();
  out.zmp.clear();
  for (int i = 0; i < K; ++i) {
    const auto u = static_cast<size_t>(i);
    out.zmp.push_back(zmp_from_split(equations[u], p.fixed_foot_weight, out.theta[u], out.rate[u], out.acceleration[u]));
  }
  out.theta.push_back(end);  // theta3(T), for plotting
  out.rate.push_back(end_rate);
  out.acceleration.push_back(out.acceleration.front());
}

TorsoTrajectory march_torso(const TorsoBalanceProblem& p, double start) {
  const int K = static_cast<int>(p.lower_body->size());
  const double dt = p.dt, T = K * dt;
  const std::vector<ZmpEquation> equations = zmp_equations(p);
  TorsoTrajectory out;
  std::vector<double> th(static_cast<size_t>(K + 1), 0.0);
  th[0] = start;
  // solve r_i(th_{i-1}, th_i, th_{i+1}) = 0 for th_{i+1}; at i = 0, th'(0) = 0 means th_{-1} = th_1
  double guess = start;
  for (int i = 0; i < K; ++i) {
    bool converged = false;
    const auto u = static_cast<size_t>(i);
    const double next = march_one(equations[u], i == 0 ? 0.0 : th[u - 1], th[u], guess, dt, &converged, i == 0);
    if (!converged || !std::isfinite(next) || std::abs(next) > std::numbers::pi / 2) {
      out.diverged = true;
      out.diverged_at = (i + 1) * dt;
      th.resize(u + 1);
      break;
    }
    th[u + 1] = next;
    guess = 2 * next - th[u];
  }
  out.theta = th;
  const size_t n = th.size();
  out.rate.assign(n, 0.0);
  out.acceleration.assign(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    out.rate[i] = (th[i + 1] - th[i - 1]) / (2 * dt);
    out.acceleration[i] = (th[i + 1] - 2 * th[i] + th[i - 1]) / (dt * dt);
  }
  if (!out.diverged) {
    const double end_rate = (th[n - 1] - th[n - 2]) / dt;
    out.periodicity_residual = std::abs(th[n - 1] - th[0]) + T * std::abs(end_rate - 0.0);
  } else {
    out.periodicity_residual = std::numeric_limits<double>::infinity();
  }
  return out;
}

}  // namespace biped
