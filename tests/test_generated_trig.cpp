// The generated overloads that take the state's sines and cosines (Trig,
// computed once by trig(k, q)) give what the plain overloads give, and the
// torques that pick one model's Trig out of full_ss's give what each model
// computes on its own.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/planning/generated_models.hpp"
#include "biped/planning/joint_torques.hpp"

using namespace biped;

namespace {

template <class V>
V random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  V v;
  for (int i = 0; i < v.size(); ++i) v(i) = u(rng);
  return v;
}

template <class A, class B>
double difference(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / (1 + a.cwiseAbs().maxCoeff());
}

}  // namespace

TEST_CASE("every full_ss function is the same with the sines and cosines given", "[generated][trig]") {
  namespace fs = bipedgen::paper_biped::full_ss;
  const ParameterSet robot = load_parameters(BIPED_ROBOT_FILE);
  const auto k = constants_of<FullSingleSupport>(robot);
  std::mt19937 rng(11);
  for (int n = 0; n < 200; ++n) {
    const Q q = random_vector<Q>(rng, 0.6), qd = random_vector<Q>(rng, 2), qdd = random_vector<Q>(rng, 5);
    const fs::Trig<double> tr = fs::trig(k, q);
    CHECK(difference(fs::H(k, q), fs::H(k, tr, q)) < 1e-15);
    CHECK(difference(fs::c(k, q, qd), fs::c(k, tr, q, qd)) < 1e-15);
    CHECK(difference(fs::C(k, q, qd), fs::C(k, tr, q, qd)) < 1e-15);
    CHECK(difference(fs::G(k, q), fs::G(k, tr, q)) < 1e-15);
    CHECK(difference(fs::inverse_dynamics(k, q, qd, qdd), fs::inverse_dynamics(k, tr, q, qd, qdd)) < 1e-15);
    CHECK(difference(fs::com_accelerations(k, q, qd, qdd), fs::com_accelerations(k, tr, q, qd, qdd)) < 1e-15);
    CHECK(difference(fs::point_positions(k, q), fs::point_positions(k, tr, q)) < 1e-15);
    CHECK(difference(fs::soleR_position(k, q), fs::soleR_position(k, tr, q)) < 1e-15);
    CHECK(difference(fs::soleR_jacobian(k, q), fs::soleR_jacobian(k, tr, q)) < 1e-15);
    CHECK(difference(fs::soleR_jacobian_dot_qd(k, q, qd), fs::soleR_jacobian_dot_qd(k, tr, q, qd)) < 1e-15);
    CHECK(fs::zmp_moment(k, q, qd, qdd) == Approx(fs::zmp_moment(k, tr, q, qd, qdd)).epsilon(1e-14));
    CHECK(fs::T(k, q, qd) == Approx(fs::T(k, tr, q, qd)).epsilon(1e-14));
  }
  // and the angles are the ones the names say (with beta != 0, so that the shanks' are told from d1/R)
  ParameterSet tilted = robot;
  tilted.values["beta"] = 0.05;
  const Q q = random_vector<Q>(rng, 0.6);
  const fs::Trig<double> tr = fs::trig(constants_of<FullSingleSupport>(tilted), q);
  for (int j = 0; j < fs::kAngles; ++j) {
    const std::string name = fs::kAngleNames[j];
    // the shanks' absolute angles beta + th1 (th1 = d1/R), the thighs' and the torso's
    const double angle = name == "shankL"   ? tilted.values.at("beta") + q(d1L) / tilted.values.at("R")
                         : name == "shankR" ? tilted.values.at("beta") + q(d1R) / tilted.values.at("R")
                         : name == "th2L"   ? q(th2L)
                         : name == "th2R"   ? q(th2R)
                         : name == "th3"    ? q(th3)
                                            : std::nan("");
    INFO("angle " << name);
    REQUIRE(std::isfinite(angle));
    CHECK(tr.s[j] == Approx(std::sin(angle)).margin(1e-15));
    CHECK(tr.c[j] == Approx(std::cos(angle)).margin(1e-15));
  }
}

TEST_CASE("the torques that share full_ss's sines and cosines equal each model on its own", "[generated][trig]") {
  const ParameterSet robot = load_parameters(BIPED_ROBOT_FILE);
  const TorqueModels m = torque_models(robot);
  std::mt19937 rng(12);
  for (int n = 0; n < 100; ++n) {
    const Q q = random_vector<Q>(rng, 0.6), qd = random_vector<Q>(rng, 2), qdd = random_vector<Q>(rng, 5);
    const auto leg = [](const Q& v, int d1, int th2) { return StanceTorso::Vector<double>(v(d1), v(th2), v(th3)); };
    const StanceTorso::Vector<double> front =
        bipedgen::paper_biped::stance_torso::inverse_dynamics(m.stance, leg(q, d1L, th2L), leg(qd, d1L, th2L), leg(qdd, d1L, th2L));
    const StanceTorso::Vector<double> rear =
        bipedgen::paper_biped::stance_torso::inverse_dynamics(m.stance, leg(q, d1R, th2R), leg(qd, d1R, th2R), leg(qdd, d1R, th2R));
    const Swing::Vector<double> swing = bipedgen::paper_biped::swing::inverse_dynamics(m.swing, Swing::Vector<double>(q(d1R), q(th2R)),
                                                                                       Swing::Vector<double>(qd(d1R), qd(th2R)),
                                                                                       Swing::Vector<double>(qdd(d1R), qdd(th2R)));
    const Q single = decoupled_torques(m, q, qd, qdd, false, 1);
    Q expected;
    expected << front(0), front(1), front(2), swing(0), swing(1);
    CHECK(difference(single, expected) < 1e-14);
    const double kappa = 0.3;
    const Q both = decoupled_torques(m, q, qd, qdd, true, kappa);
    expected << kappa * front(0), kappa * front(1), kappa * front(2) + (1 - kappa) * rear(2), (1 - kappa) * rear(0), (1 - kappa) * rear(1);
    CHECK(difference(both, expected) < 1e-14);
  }
}
