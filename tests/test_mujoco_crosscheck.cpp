// The generated H, c and G against MuJoCo's on the same robot (the MJCF the
// generated header writes from the model file's chain, for the same
// parameters), for 1000 random parameter sets and states per model; and a
// negative control that must fail.
#include <catch2/catch.hpp>

#include <random>

#include "biped/mujoco/mujoco_dynamics.hpp"
#include "biped/planning/generated_models.hpp"

using namespace biped;

namespace {

ParameterSet random_robot(std::mt19937& rng) {
  std::uniform_real_distribution<double> mass(0.2, 15.0), length(0.05, 0.6), inertia(0.001, 0.5), angle(-0.2, 0.2);
  ParameterSet p{"random", {}};
  for (const char* n : {"m0", "m1", "m2", "m", "m3"}) p.values[n] = mass(rng);
  for (const char* n : {"I1", "I2", "I3"}) p.values[n] = inertia(rng);
  for (const char* n : {"b1", "b2", "b3", "l1", "l2"}) p.values[n] = length(rng);
  p.values["R"] = std::uniform_real_distribution<double>(0.03, 0.2)(rng);
  p.values["beta"] = angle(rng);
  p.values["g"] = 9.81;
  return p;
}

double scaled_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

struct Worst {
  double H = 0, c = 0, G = 0;
};

// rolling_sign -1: the map with the rolling constraint reversed (d = -R theta: the hinges'
// share of the first coordinate, a rack travel, negated), a deliberately wrong map.
template <class Model>
Worst compare(const char* name, int trials, double rolling_sign) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> angle(-0.8, 0.8), rack(-0.05, 0.05), base(-0.5, 0.5), rate(-3, 3);
  Worst worst;
  for (int t = 0; t < trials; ++t) {
    const ParameterSet p = random_robot(rng);
    MujocoModel model = mujoco_model(p, name);
    for (int r = 0; r < model.J.rows(); ++r) {
      if (std::string(Model::qpos_names[r]).ends_with("_hinge")) model.J(r, Model::free_base ? 3 : 0) *= rolling_sign;
    }
    MujocoDynamics mj(model);
    const auto k = biped::constants_of<Model>(p);
    typename Model::template Vector<double> q, qd;
    for (int i = 0; i < Model::dof; ++i) {
      const bool on_base = Model::free_base && i < 3;  // a free base's x and y reach further than a rack
      q(i) = Model::coordinate_is_angle[i] ? angle(rng) : on_base ? base(rng) : rack(rng);
      qd(i) = rate(rng);
    }
    typename Model::template Matrix<double> H;
    typename Model::template Vector<double> c, G;
    dynamics(k, q, qd, H, c, G);
    const MujocoDynamics::Result r = mj.evaluate(q, qd);
    worst.H = std::max(worst.H, scaled_error(r.H, H));
    worst.c = std::max(worst.c, scaled_error(r.c, c));
    worst.G = std::max(worst.G, scaled_error(r.G, G));
  }
  return worst;
}

void check_agreement(const Worst& w) {
  // printed always (ctest -V, or the test binary's output): the figures docs/mujoco.md quotes come from here
  WARN("worst scaled errors against MuJoCo: H " << w.H << ", c " << w.c << ", G " << w.G);
  CHECK(w.H < 1e-12);
  CHECK(w.c < 1e-12);
  CHECK(w.G < 1e-12);
}

}  // namespace

TEST_CASE("MuJoCo agrees with the generated stance_torso to 1e-12", "[mujoco]") {
  check_agreement(compare<StanceTorso>("stance_torso", 1000, 1.0));
}

TEST_CASE("MuJoCo agrees with the generated swing to 1e-12", "[mujoco]") { check_agreement(compare<Swing>("swing", 1000, 1.0)); }

TEST_CASE("MuJoCo agrees with the generated full_ss to 1e-12", "[mujoco]") {
  check_agreement(compare<FullSingleSupport>("full_ss", 1000, 1.0));
}

TEST_CASE("MuJoCo agrees with the generated floating view to 1e-12", "[mujoco]") {
  check_agreement(compare<bipedgen::paper_biped::floating::Traits>("floating", 1000, 1.0));
}

TEST_CASE("negative control: the rolling constraint reversed in the map fails the cross-check", "[mujoco]") {
  for (const Worst& w :
       {compare<StanceTorso>("stance_torso", 20, -1.0), compare<Swing>("swing", 20, -1.0), compare<FullSingleSupport>("full_ss", 20, -1.0),
        compare<bipedgen::paper_biped::floating::Traits>("floating", 20, -1.0)}) {
    CHECK(w.H > 1e-3);
  }
}
