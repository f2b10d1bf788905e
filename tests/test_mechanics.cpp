// The derived mechanics, checked by routes independent of the derivation:
// definiteness and symmetry of H, skew-symmetry of H' - 2C, the Euler-Lagrange
// residual of T by finite differences, and the energy balance.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <array>

#include "bipedgen/lagrange.hpp"
#include "bipedgen/model_file.hpp"
#include "state_evaluation.hpp"

using namespace bipedgen;
using test::State;

namespace {
struct Derived {
  RobotDescription robot = load_robot(BIPEDGEN_MODEL);
  TrigRing ring = robot.ring();
  ModelKinematics kinematics;
  Mechanics mechanics;
  explicit Derived(const std::string& model) : kinematics(build_kinematics(robot, model, ring)), mechanics(derive_mechanics(kinematics)) {}
};

constexpr std::array<const char*, 3> kModels = {"stance_torso", "swing", "full_ss"};

// T(q, q') at fixed parameters, as a numeric function for finite differences.
double kinetic(const test::StateEvaluator& ev, const Mechanics& m, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  return ev.value(m.T, State{q, qd, Eigen::VectorXd::Zero(q.size())});
}
}  // namespace

TEST_CASE("H is symmetric positive definite at random states", "[mechanics]") {
  for (const char* model : kModels) {
    Derived d(model);
    test::StateEvaluator ev(d.robot, d.mechanics, 11);
    for (int trial = 0; trial < 20; ++trial) {
      ev.randomize_parameters();
      const Eigen::MatrixXd H = ev.value(d.mechanics.H, ev.random_state());
      INFO(model << " trial " << trial);
      CHECK((H - H.transpose()).norm() <= 1e-12 * H.norm());
      CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues().minCoeff() > 0);
    }
  }
}

TEST_CASE("T equals q'^T H q' / 2 and H' - 2C is skew-symmetric, exactly", "[mechanics]") {
  for (const char* model : kModels) {
    Derived d(model);
    const Mechanics& m = d.mechanics;
    const size_t n = m.dof();
    GiNaC::matrix qd(n, 1);
    for (size_t i = 0; i < n; ++i) qd(i, 0) = m.kinematics.q[i].qd;
    const GiNaC::ex quadratic = (qd.transpose().mul(m.H).mul(qd))(0, 0) / 2;
    INFO(model);
    CHECK(d.ring.is_zero(quadratic - m.T));
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) {
        const GiNaC::ex nij = m.kinematics.time_derivative(m.H(i, j)) - 2 * m.C(i, j);
        const GiNaC::ex nji = m.kinematics.time_derivative(m.H(j, i)) - 2 * m.C(j, i);
        CHECK(d.ring.is_zero(nij + nji));
      }
    // (11) by its own route: c = H' q' - dT/dq, from T rather than from the Christoffel symbols
    for (size_t i = 0; i < n; ++i) {
      GiNaC::ex hdot_qd = 0;
      for (size_t j = 0; j < n; ++j) hdot_qd += m.kinematics.time_derivative(m.H(i, j)) * m.kinematics.q[j].qd;
      const GiNaC::ex from_T = hdot_qd - m.kinematics.partial(m.T, i);
      CHECK(d.ring.is_zero(from_T.subs(GiNaC::lst{}) - m.c(i, 0)));
    }
    // and H = d2T/dq'2 by differentiation, not by reading off coefficients
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) CHECK(d.ring.is_zero(m.T.diff(m.kinematics.q[i].qd).diff(m.kinematics.q[j].qd) - m.H(i, j)));
  }
}

TEST_CASE("H q'' + c equals the finite-difference Euler-Lagrange residual of T", "[mechanics]") {
  for (const char* model : kModels) {
    Derived d(model);
    const Mechanics& m = d.mechanics;
    test::StateEvaluator ev(d.robot, m, 23);
    const long n = static_cast<long>(m.dof());
    for (int trial = 0; trial < 3; ++trial) {
      const State s = ev.random_state();
      // trajectory q(t) = q + q' t + q'' t^2 / 2 through the state at t = 0
      const auto q_at = [&](double t) -> Eigen::VectorXd { return s.q + s.qd * t + s.qdd * (t * t / 2); };
      const auto qd_at = [&](double t) -> Eigen::VectorXd { return s.qd + s.qdd * t; };
      const double h = 1e-4;
      Eigen::VectorXd residual(n);
      for (long i = 0; i < n; ++i) {
        const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, i);
        const auto dT_dqd = [&](double t) {
          return (kinetic(ev, m, q_at(t), qd_at(t) + h * e) - kinetic(ev, m, q_at(t), qd_at(t) - h * e)) / (2 * h);
        };
        const double ddt = (dT_dqd(h) - dT_dqd(-h)) / (2 * h);
        const double dT_dq = (kinetic(ev, m, s.q + h * e, s.qd) - kinetic(ev, m, s.q - h * e, s.qd)) / (2 * h);
        residual(i) = ddt - dT_dq;
      }
      const Eigen::VectorXd symbolic = ev.value(m.H, s) * s.qdd + ev.value(m.c, s);
      INFO(model << " residual " << residual.transpose() << " vs " << symbolic.transpose());
      CHECK((residual - symbolic).norm() <= 1e-5 * (1 + symbolic.norm()));
    }
  }
}

TEST_CASE("energy balance: d(T + P)/dt = q' . tau along a random trajectory", "[mechanics]") {
  for (const char* model : kModels) {
    Derived d(model);
    const Mechanics& m = d.mechanics;
    test::StateEvaluator ev(d.robot, m, 37);
    const State s0 = ev.random_state();
    const State bend = ev.random_state();
    // q(t) = q0 + a sin(t) + b t^2: generic, smooth
    const auto state_at = [&](double t) {
      return State{s0.q + bend.q * std::sin(t) + s0.qdd * t * t, bend.q * std::cos(t) + 2 * s0.qdd * t, -bend.q * std::sin(t) + 2 * s0.qdd};
    };
    const auto energy = [&](double t) {
      const State s = state_at(t);
      return ev.value(m.T, s) + ev.value(m.P, s);
    };
    for (double t : {0.1, 0.7, 1.3}) {
      const State s = state_at(t);
      const Eigen::VectorXd tau = ev.value(m.H, s) * s.qdd + ev.value(m.c, s) + ev.value(m.G, s);
      const double power = s.qd.dot(tau);
      const double h = 1e-4;
      const double dE = (energy(t + h) - energy(t - h)) / (2 * h);
      INFO(model << " t=" << t);
      CHECK(dE == Approx(power).epsilon(1e-6).margin(1e-6));
    }
  }
}

TEST_CASE("the double-support constraint Jacobian is the derivative of r_0R", "[mechanics]") {
  Derived d("full_ss");
  const Mechanics& m = d.mechanics;
  REQUIRE(m.constraints.size() == 1);
  test::StateEvaluator ev(d.robot, m, 41);
  const State s = ev.random_state();
  const long n = static_cast<long>(m.dof());
  const double h = 1e-6;
  const Eigen::MatrixXd J = ev.value(m.constraints[0].J, s);
  for (long j = 0; j < n; ++j) {
    State plus = s, minus = s;
    plus.q(j) += h;
    minus.q(j) -= h;
    const Eigen::VectorXd fd = (ev.value(m.constraints[0].r, plus) - ev.value(m.constraints[0].r, minus)) / (2 * h);
    CHECK((fd - J.col(j)).norm() <= 1e-7);
  }
  // J' q' by finite differences of J q' along q(t) = q + q' t
  State ahead = s, behind = s;
  ahead.q += s.qd * h;
  behind.q -= s.qd * h;
  const Eigen::VectorXd jdot_qd = (ev.value(m.constraints[0].J, ahead) - ev.value(m.constraints[0].J, behind)) * s.qd / (2 * h);
  CHECK((jdot_qd - ev.value(m.constraints[0].Jdot_qd, s)).norm() <= 1e-6);
}
