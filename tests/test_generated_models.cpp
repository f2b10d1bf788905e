// The emitted C++ against the symbolic derivation it came from, at random
// parameters and states; the optimised against the plain code; and the
// scalar-type genericity (float, automatic differentiation).
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include "bipedgen/lagrange.hpp"
#include "bipedgen/model_file.hpp"
#include "bipedgen/paper_biped/full_ss.hpp"
#include "bipedgen/paper_biped/full_ss_plain.hpp"
#include "bipedgen/paper_biped/stance_torso.hpp"
#include "bipedgen/paper_biped/stance_torso_plain.hpp"
#include "bipedgen/paper_biped/swing.hpp"
#include "bipedgen/paper_biped/swing_plain.hpp"
#include "state_evaluation.hpp"

using namespace bipedgen;
using namespace bipedgen::paper_biped;

namespace {

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / (1 + b.norm()); }

// Runs the same checks on one model namespace (a macro: the namespace and its _plain twin are tokens).
// NOLINTNEXTLINE(cppcoreguidelines-macro-usage)
#define CHECK_MODEL(NS)                                                                                         \
  TEST_CASE("generated " #NS " equals the derivation and its plain twin", "[generated]") {                      \
    const RobotDescription robot = load_robot(BIPEDGEN_MODEL);                                                  \
    const TrigRing ring = robot.ring();                                                                         \
    const Mechanics m = derive_mechanics(build_kinematics(robot, #NS, ring));                                   \
    test::StateEvaluator ev(robot, m, 5);                                                                       \
    for (int trial = 0; trial < 10; ++trial) {                                                                  \
      ev.randomize_parameters();                                                                                \
      const auto p = NS::make_params<double>([&](const char* n) { return ev.parameter(n); });                   \
      const auto p_plain = NS##_plain::make_params<double>([&](const char* n) { return ev.parameter(n); });     \
      const auto k = NS::constants(p);                                                                          \
      const test::State s = ev.random_state();                                                                  \
      const NS::Vector<double> q = s.q, qd = s.qd, qdd = s.qdd;                                                 \
      NS::Matrix<double> H, Hp;                                                                                 \
      NS::Vector<double> c, G, cp, Gp;                                                                          \
      NS::dynamics(k, q, qd, H, c, G);                                                                          \
      NS##_plain::dynamics(p_plain, q, qd, Hp, cp, Gp);                                                         \
      INFO("trial " << trial);                                                                                  \
      CHECK(relative(H, ev.value(m.H, s)) < 1e-12);                                                             \
      CHECK(relative(c, ev.value(m.c, s)) < 1e-12);                                                             \
      CHECK(relative(G, ev.value(m.G, s)) < 1e-12);                                                             \
      CHECK(relative(NS::C(k, q, qd), ev.value(m.C, s)) < 1e-12);                                               \
      CHECK(relative(NS::H(k, q), H) < 1e-15);                                                                  \
      CHECK(relative(NS::c(k, q, qd), c) < 1e-15);                                                              \
      CHECK(relative(NS::G(k, q), G) < 1e-15);                                                                  \
      CHECK(relative(Hp, H) < 1e-12);                                                                           \
      CHECK(relative(cp, c) < 1e-12);                                                                           \
      CHECK(relative(Gp, G) < 1e-12);                                                                           \
      CHECK(NS::T(k, q, qd) == Approx(ev.value(m.T, s)).epsilon(1e-12));                                        \
      CHECK(NS::P(k, q) == Approx(ev.value(m.P, s)).epsilon(1e-12).margin(1e-12));                              \
      CHECK(NS::T(k, q, qd) == Approx(0.5 * qd.dot(H * qd)).epsilon(1e-12));                                    \
      const NS::Vector<double> tau = NS::inverse_dynamics(k, q, qd, qdd);                                       \
      CHECK(relative(tau, H* qdd + c + G) < 1e-14);                                                             \
      CHECK(relative(NS::forward_dynamics(k, q, qd, tau), qdd) < 1e-9);                                         \
      for (int b = 0; b < NS::kBodies; ++b) {                                                                   \
        const auto& body = m.kinematics.bodies[static_cast<size_t>(b)];                                         \
        const NS::BodyPoints<double> pos = NS::com_positions(k, q), acc = NS::com_accelerations(k, q, qd, qdd); \
        CHECK(pos(0, b) == Approx(ev.value(body.position[0], s)).margin(1e-12));                                \
        CHECK(pos(1, b) == Approx(ev.value(body.position[1], s)).margin(1e-12));                                \
        CHECK(acc(0, b) == Approx(ev.value(body.acceleration[0], s)).margin(1e-10));                            \
        CHECK(acc(1, b) == Approx(ev.value(body.acceleration[1], s)).margin(1e-10));                            \
      }                                                                                                         \
    }                                                                                                           \
  }
CHECK_MODEL(stance_torso)
CHECK_MODEL(swing)
CHECK_MODEL(full_ss)
#undef CHECK_MODEL

// A plausible robot, by parameter name.
std::map<std::string, double> some_robot() {
  return {{"m0", 0.4},  {"m1", 1.2}, {"m2", 2.0}, {"m", 1.5},  {"m3", 12.0}, {"I1", 0.016}, {"I2", 0.03},   {"I3", 0.36},
          {"b1", 0.22}, {"b2", 0.2}, {"b3", 0.3}, {"l1", 0.4}, {"l2", 0.42}, {"R", 0.1},    {"beta", 0.05}, {"g", 9.81}};
}

template <class S>
full_ss::Params<S> robot_params() {
  const auto values = some_robot();
  return full_ss::make_params<S>([&](const char* n) { return S(values.at(n)); });
}

}  // namespace

TEST_CASE("the generated functions also run in float", "[generated]") {
  const auto kd = full_ss::constants(robot_params<double>());
  const auto kf = full_ss::constants(robot_params<float>());
  full_ss::Vector<double> q, qd;
  q << 0.01, 0.2, -0.1, -0.02, -0.3;
  qd << 0.1, -0.5, 0.2, 0.3, 1.0;
  const full_ss::Vector<float> qf = q.cast<float>(), qdf = qd.cast<float>();
  const auto Hd = full_ss::H(kd, q);
  CHECK((full_ss::H(kf, qf).cast<double>() - Hd).norm() < 1e-5 * Hd.norm());
  const auto cd = full_ss::c(kd, q, qd);
  CHECK((full_ss::c(kf, qf, qdf).cast<double>() - cd).norm() < 1e-4 * (1 + cd.norm()));
}

TEST_CASE("automatic differentiation of the foot position equals the emitted Jacobian", "[generated]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, full_ss::kDof, 1>>;
  const auto ka = full_ss::constants(robot_params<AD>());
  full_ss::Vector<double> q;
  q << 0.02, 0.15, -0.1, -0.03, -0.25;
  full_ss::Vector<AD> qa;
  for (int i = 0; i < full_ss::kDof; ++i) qa(i) = AD(q(i), full_ss::kDof, i);
  const full_ss::Point<AD> r = full_ss::soleR_position(ka, qa);
  const full_ss::PointJacobian<double> J = full_ss::soleR_jacobian(full_ss::constants(robot_params<double>()), q);
  for (int a = 0; a < 2; ++a) {
    INFO("row " << a << ": " << r(a).derivatives().transpose() << " vs " << J.row(a));
    CHECK((r(a).derivatives().transpose() - J.row(a)).norm() < 1e-12);
  }
}

TEST_CASE("automatic differentiation of the potential equals the emitted G", "[generated]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, full_ss::kDof, 1>>;
  const auto ka = full_ss::constants(robot_params<AD>());
  full_ss::Vector<double> q;
  q << -0.02, 0.1, 0.05, 0.03, -0.2;
  full_ss::Vector<AD> qa;
  for (int i = 0; i < full_ss::kDof; ++i) qa(i) = AD(q(i), full_ss::kDof, i);
  const AD P = full_ss::P(ka, qa);
  const auto G = full_ss::G(full_ss::constants(robot_params<double>()), q);
  CHECK((P.derivatives() - G).norm() < 1e-11 * (1 + G.norm()));
}
