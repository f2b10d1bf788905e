#include "bipedgen/physics_check.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "bipedgen/compiled_expressions.hpp"

namespace bipedgen {
using GiNaC::ex;

namespace {

// Uniform doubles from mt19937_64, whose output the standard fixes (the standard
// distributions are not portable, this conversion is).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : rng_(seed) {}
  double operator()(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 rng_;
};

// Sane values per kind: a robot of human or toy size on Earth-like gravity.
std::pair<double, double> parameter_range(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::mass:
      return {0.5, 5.0};
    case ParameterKind::inertia:
      return {0.01, 0.5};
    case ParameterKind::length:
      return {0.1, 1.0};
    case ParameterKind::angle:
      return {-0.5, 0.5};
    case ParameterKind::acceleration:
      return {5.0, 15.0};
  }
  return {0.5, 1.5};
}

// What the numeric checks evaluate: the expressions' inputs (the robot's parameters, then the
// model's q, q', q'') and the sampled values of them, one vector per sample in that order.
struct Sampling {
  std::vector<GiNaC::symbol> inputs;
  std::vector<std::vector<double>> points;
  size_t parameters = 0, dof = 0;

  Sampling(const RobotDescription& robot, const Mechanics& m, const PhysicsSettings& settings)
      : parameters(robot.parameters.size()), dof(m.dof()) {
    for (const Parameter& p : robot.parameters) inputs.push_back(p.symbol);
    for (const auto& rate : {&Coordinate::q, &Coordinate::qd, &Coordinate::qdd})
      for (const Coordinate& c : m.kinematics.q) inputs.push_back(c.*rate);
    Uniform u(settings.seed);
    for (int s = 0; s < std::max(settings.samples, 1); ++s) {  // the energy check starts from the first
      std::vector<double> v;
      for (const Parameter& p : robot.parameters) {
        const auto [lo, hi] = parameter_range(p.kind);
        v.push_back(u(lo, hi));
      }
      for (const Coordinate& c : m.kinematics.q) v.push_back(c.is_angle ? u(-std::numbers::pi, std::numbers::pi) : u(-0.5, 0.5));
      for (const Coordinate& c : m.kinematics.q) v.push_back(c.is_angle ? u(-2.0, 2.0) : u(-1.0, 1.0));
      for (size_t i = 0; i < dof; ++i) v.push_back(u(-3.0, 3.0));
      points.push_back(v);
    }
  }
  // Ring polynomials compiled over the inputs.
  [[nodiscard]] CompiledExpressions compile(const TrigRing& ring, const std::vector<ex>& polynomials) const {
    std::vector<ex> trig;
    trig.reserve(polynomials.size());
    for (const ex& p : polynomials) trig.push_back(ring.to_trig(p));
    return {trig, inputs};
  }
};

PhysicsVerdict verdict(const Mechanics& m, const std::string& check, bool pass, double residual, std::string detail) {
  return {m.kinematics.model + "." + check, m.kinematics.model, check, pass, residual, std::move(detail)};
}

// lhs[k] == rhs[k] for every k, decided exactly in the ring. When not, the residual is the
// largest |lhs - rhs| at the samples relative to the largest |lhs| + |rhs|, and the detail
// names the entries that differ.
PhysicsVerdict identity(const Mechanics& m, const Sampling& sampling, const std::string& check, const std::string& what,
                        const std::vector<ex>& lhs, const std::vector<ex>& rhs, const std::vector<std::string>& labels) {
  const TrigRing& ring = *m.kinematics.ring;
  std::vector<std::string> differing;
  for (size_t k = 0; k < lhs.size(); ++k) {
    if (!ring.is_zero(lhs[k] - rhs[k])) differing.push_back(labels[k]);
  }
  if (differing.empty()) return verdict(m, check, true, 0, what + " reduces to 0 in the trig ring");
  std::vector<ex> both = lhs;
  both.insert(both.end(), rhs.begin(), rhs.end());
  const CompiledExpressions values = sampling.compile(ring, both);
  double worst = 0, scale = 0;
  for (const std::vector<double>& point : sampling.points) {
    const std::vector<double>& v = values(point);
    for (size_t k = 0; k < lhs.size(); ++k) {
      worst = std::max(worst, std::abs(v[k] - v[k + lhs.size()]));
      scale = std::max(scale, std::abs(v[k]) + std::abs(v[k + lhs.size()]));
    }
  }
  std::string entries;
  for (size_t k = 0; k < differing.size() && k < 6; ++k) entries += (k == 0 ? "" : ", ") + differing[k];
  if (differing.size() > 6) entries += fmt::format(" and {} more", differing.size() - 6);
  const double residual = scale > 0 ? worst / scale : worst;
  return verdict(m, check, false, residual, what + " does not reduce to 0 at " + entries);
}

std::string entry(size_t i, size_t j) { return fmt::format("({},{})", i + 1, j + 1); }
std::string entry(size_t i) { return fmt::format("({})", i + 1); }

PhysicsVerdict h_symmetric(const Mechanics& m, const Sampling& s) {
  std::vector<ex> lhs, rhs;
  std::vector<std::string> labels;
  for (size_t i = 0; i < m.dof(); ++i)
    for (size_t j = i + 1; j < m.dof(); ++j) {
      lhs.push_back(m.H(i, j));
      rhs.push_back(m.H(j, i));
      labels.push_back(entry(i, j));
    }
  return identity(m, s, "H_symmetric", "H - H^T", lhs, rhs, labels);
}

PhysicsVerdict hdot_minus_2c_skew(const Mechanics& m, const Sampling& s) {
  const ModelKinematics& k = m.kinematics;
  std::vector<ex> lhs, rhs;
  std::vector<std::string> labels;
  for (size_t i = 0; i < m.dof(); ++i)
    for (size_t j = i; j < m.dof(); ++j) {  // (H' - 2C)_ij + (H' - 2C)_ji = 0 as H'_ij + H'_ji = 2 (C_ij + C_ji)
      lhs.push_back(k.time_derivative(m.H(i, j)) + k.time_derivative(m.H(j, i)));
      rhs.push_back(2 * (m.C(i, j) + m.C(j, i)));
      labels.push_back(entry(i, j));
    }
  return identity(m, s, "Hdot_minus_2C_skew", "(H' - 2C) + (H' - 2C)^T", lhs, rhs, labels);
}

PhysicsVerdict g_is_dp_dq(const Mechanics& m, const Sampling& s) {
  const ex P = potential_energy(m.kinematics);  // from the bodies, not m.P
  std::vector<ex> lhs, rhs;
  std::vector<std::string> labels;
  for (size_t i = 0; i < m.dof(); ++i) {
    lhs.push_back(m.G(i, 0));
    rhs.push_back(m.kinematics.partial(P, i));
    labels.push_back(entry(i));
  }
  return identity(m, s, "G_is_dP_dq", "G - dP/dq", lhs, rhs, labels);
}

PhysicsVerdict c_is_cqd(const Mechanics& m, const Sampling& s) {
  std::vector<ex> lhs, rhs;
  std::vector<std::string> labels;
  for (size_t i = 0; i < m.dof(); ++i) {
    ex cqd = 0;
    for (size_t j = 0; j < m.dof(); ++j) cqd += m.C(i, j) * m.kinematics.q[j].qd;
    lhs.push_back(m.c(i, 0));
    rhs.push_back(m.kinematics.ring->reduce(cqd));
    labels.push_back(entry(i));
  }
  return identity(m, s, "c_is_Cqd", "c - C q'", lhs, rhs, labels);
}

std::vector<ex> entries_of(const GiNaC::matrix& a) {
  std::vector<ex> out;
  for (unsigned i = 0; i < a.rows(); ++i)
    for (unsigned j = 0; j < a.cols(); ++j) out.push_back(a(i, j));
  return out;
}

Eigen::MatrixXd square(const std::vector<double>& v, size_t offset, size_t n) {
  Eigen::MatrixXd out(n, n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) out(static_cast<long>(i), static_cast<long>(j)) = v[offset + i * n + j];
  return out;
}

PhysicsVerdict h_positive_definite(const Mechanics& m, const Sampling& s, const PhysicsSettings& settings) {
  const CompiledExpressions H = s.compile(*m.kinematics.ring, entries_of(m.H));
  double worst = std::numeric_limits<double>::infinity();
  for (const std::vector<double>& point : s.points) {
    const Eigen::MatrixXd h = square(H(point), 0, m.dof());
    // q'^T H q' = 2 T sees only the symmetric part
    const Eigen::VectorXd eig =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>((h + h.transpose()) / 2, Eigen::EigenvaluesOnly).eigenvalues();
    const double ratio = eig.maxCoeff() > 0 ? eig.minCoeff() / eig.maxCoeff() : -1;
    worst = std::isnan(ratio) ? ratio : std::min(worst, ratio);
    if (std::isnan(worst)) break;
  }
  const bool pass = worst > settings.definiteness_floor;  // false for NaN
  return verdict(m, "H_positive_definite", pass, worst,
                 fmt::format("smallest / largest eigenvalue of H over {} sampled states, must exceed {:.0e}", s.points.size(),
                             settings.definiteness_floor));
}

// T + P along H q'' + c + G = 0 from the first sample's state, by classical RK4 at a fixed step;
// T and P from the bodies' COM velocities and heights (not from H).
PhysicsVerdict energy_balance(const Mechanics& m, const Sampling& s, const PhysicsSettings& settings) {
  const size_t n = m.dof();
  std::vector<ex> dynamics = entries_of(m.H);
  for (const ex& e : entries_of(m.c)) dynamics.push_back(e);
  for (const ex& e : entries_of(m.G)) dynamics.push_back(e);
  const CompiledExpressions model = s.compile(*m.kinematics.ring, dynamics);
  const CompiledExpressions energy = s.compile(*m.kinematics.ring, {kinetic_energy(m.kinematics), potential_energy(m.kinematics)});

  std::vector<double> point = s.points.front();
  const size_t q0 = s.parameters, qd0 = q0 + n;
  const auto set_state = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    for (size_t i = 0; i < n; ++i) {
      point[q0 + i] = q(static_cast<long>(i));
      point[qd0 + i] = qd(static_cast<long>(i));
    }
  };
  const auto acceleration = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd) -> Eigen::VectorXd {
    set_state(q, qd);
    const std::vector<double>& v = model(point);
    Eigen::VectorXd force(static_cast<long>(n));
    for (size_t i = 0; i < n; ++i) force(static_cast<long>(i)) = -v[n * n + i] - v[n * n + n + i];
    return square(v, 0, n).partialPivLu().solve(force);
  };
  struct Energy {
    double total, scale;
  };
  const auto energy_at = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& qd) -> Energy {
    set_state(q, qd);
    const std::vector<double>& v = energy(point);
    return {v[0] + v[1], std::abs(v[0]) + std::abs(v[1])};
  };

  Eigen::VectorXd q(static_cast<long>(n)), qd(static_cast<long>(n));
  for (size_t i = 0; i < n; ++i) {
    q(static_cast<long>(i)) = point[q0 + i];
    qd(static_cast<long>(i)) = point[qd0 + i];
  }
  const Energy start = energy_at(q, qd);
  double drift = 0, scale = start.scale;
  const double h = settings.step;
  const long steps = std::lround(settings.duration / h);
  for (long step = 1; step <= steps; ++step) {
    const Eigen::VectorXd a1 = acceleration(q, qd);
    const Eigen::VectorXd v2 = qd + h / 2 * a1, a2 = acceleration(q + h / 2 * qd, v2);
    const Eigen::VectorXd v3 = qd + h / 2 * a2, a3 = acceleration(q + h / 2 * v2, v3);
    const Eigen::VectorXd v4 = qd + h * a3, a4 = acceleration(q + h * v3, v4);
    q += h / 6 * (qd + 2 * v2 + 2 * v3 + v4);
    qd += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    if (step % 20 == 0 || step == steps) {
      const Energy e = energy_at(q, qd);
      drift = std::isnan(e.total) ? e.total : std::max(drift, std::abs(e.total - start.total));
      scale = std::max(scale, e.scale);
      if (std::isnan(drift)) break;
    }
  }
  const double residual = scale > 0 ? drift / scale : drift;
  const bool pass = residual <= settings.energy_tolerance;  // false for NaN
  return verdict(m, "energy_balance", pass, residual,
                 fmt::format("|T + P - E(0)| / max(T + |P|) over {:g} s of unforced motion (RK4, step {:g} s), at most {:.0e}",
                             settings.duration, h, settings.energy_tolerance));
}

}  // namespace

std::vector<PhysicsVerdict> check_mechanics(const RobotDescription& robot, const Mechanics& mechanics, const PhysicsSettings& settings) {
  const Sampling sampling(robot, mechanics, settings);
  return {h_symmetric(mechanics, sampling), h_positive_definite(mechanics, sampling, settings), hdot_minus_2c_skew(mechanics, sampling),
          g_is_dp_dq(mechanics, sampling),  energy_balance(mechanics, sampling, settings),      c_is_cqd(mechanics, sampling)};
}

std::vector<PhysicsVerdict> check_physics(const RobotDescription& robot, const PhysicsSettings& settings) {
  const TrigRing ring = robot.ring();
  std::vector<PhysicsVerdict> out;
  for (const ModelView& view : robot.models) {
    const Mechanics m = derive_mechanics(build_kinematics(robot, view.name, ring));
    for (PhysicsVerdict& v : check_mechanics(robot, m, settings)) out.push_back(std::move(v));
  }
  return out;
}

}  // namespace bipedgen
