// The physics checks of `bipedgen verify` (physics_check.hpp): every check passes on a robot
// that is not the paper's (tests/data/slider_chain.yaml), and a Mechanics broken on purpose
// fails exactly the checks that must see it.
#include <catch2/catch.hpp>

#include <array>
#include <map>
#include <string>

#include "bipedgen/lagrange.hpp"
#include "bipedgen/model_file.hpp"
#include "bipedgen/physics_check.hpp"

using namespace bipedgen;

namespace {
const std::string kSliderChain = std::string(BIPEDGEN_TEST_DATA) + "/slider_chain.yaml";

// The verdicts by check name (one model's).
std::map<std::string, PhysicsVerdict> by_check(const std::vector<PhysicsVerdict>& verdicts) {
  std::map<std::string, PhysicsVerdict> out;
  for (const PhysicsVerdict& v : verdicts) out.emplace(v.check, v);
  return out;
}

// The chain model of the slider chain, derived, to be broken by a test.
struct Derived {
  RobotDescription robot = load_robot(kSliderChain);
  TrigRing ring = robot.ring();
  Mechanics mechanics = derive_mechanics(build_kinematics(robot, "chain", ring));
  // A ring polynomial from text in the robot's symbols.
  GiNaC::ex ring_polynomial(const std::string& text) const { return ring.from_expression(GiNaC::parser(robot.symbols())(text)); }
};

constexpr std::array<const char*, 6> kChecks = {"H_symmetric", "H_positive_definite", "Hdot_minus_2C_skew",
                                                "G_is_dP_dq",  "energy_balance",      "c_is_Cqd"};
}  // namespace

TEST_CASE("every physics check passes on a robot that is not the paper's", "[physics]") {
  const std::vector<PhysicsVerdict> verdicts = check_physics(load_robot(kSliderChain));
  REQUIRE(verdicts.size() == 12);  // two models, six checks each
  for (size_t i = 0; i < verdicts.size(); ++i) {
    const PhysicsVerdict& v = verdicts[i];
    INFO(v.id << ": " << v.detail << " (" << v.residual << ")");
    CHECK(v.model == (i < 6 ? "chain" : "arm"));
    CHECK(v.check == kChecks[i % 6]);
    CHECK(v.id == v.model + "." + v.check);
    CHECK(v.pass);
    if (v.check == "H_positive_definite") {
      CHECK(v.residual > 1e-6);
    } else if (v.check == "energy_balance") {
      CHECK(v.residual <= 1e-10);
    } else {
      CHECK(v.residual == 0);  // an exact identity that holds
    }
  }
}

TEST_CASE("the physics checks are deterministic", "[physics]") {
  const RobotDescription robot = load_robot(kSliderChain);
  const std::vector<PhysicsVerdict> a = check_physics(robot), b = check_physics(robot);
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].residual == b[i].residual);  // bit for bit
    CHECK(a[i].detail == b[i].detail);
  }
}

TEST_CASE("an asymmetric H fails the symmetry, the skew and the energy checks", "[physics]") {
  Derived d;
  d.mechanics.H(0, 1) = d.ring.reduce(d.mechanics.H(0, 1) + d.ring_polynomial("m2*b2*sin(a2)"));
  const auto v = by_check(check_mechanics(d.robot, d.mechanics));
  CHECK_FALSE(v.at("H_symmetric").pass);
  CHECK(v.at("H_symmetric").detail.find("(1,2)") != std::string::npos);
  CHECK(v.at("H_symmetric").residual > 1e-3);
  CHECK_FALSE(v.at("Hdot_minus_2C_skew").pass);
  CHECK_FALSE(v.at("energy_balance").pass);
  CHECK(v.at("G_is_dP_dq").pass);  // untouched
  CHECK(v.at("c_is_Cqd").pass);
}

TEST_CASE("a symmetric but wrong H fails the skew and the energy checks", "[physics]") {
  Derived d;
  d.mechanics.H(1, 1) = d.ring.reduce(d.mechanics.H(1, 1) + d.ring_polynomial("m3*b3^2*cos(a3)^2"));
  const auto v = by_check(check_mechanics(d.robot, d.mechanics));
  CHECK(v.at("H_symmetric").pass);
  CHECK(v.at("H_positive_definite").pass);
  CHECK_FALSE(v.at("Hdot_minus_2C_skew").pass);
  CHECK_FALSE(v.at("energy_balance").pass);
}

TEST_CASE("a negated H fails the definiteness check", "[physics]") {
  Derived d;
  d.mechanics.H = d.mechanics.H.mul_scalar(-1);
  const auto v = by_check(check_mechanics(d.robot, d.mechanics));
  CHECK(v.at("H_symmetric").pass);
  CHECK_FALSE(v.at("H_positive_definite").pass);
  CHECK(v.at("H_positive_definite").residual < 0);
}

TEST_CASE("a wrong G or c fails its identity and the energy check", "[physics]") {
  SECTION("G with a term too many") {
    Derived d;
    d.mechanics.G(2, 0) = d.ring.reduce(d.mechanics.G(2, 0) + d.ring_polynomial("m2*g*b2*sin(a2)"));
    const auto v = by_check(check_mechanics(d.robot, d.mechanics));
    CHECK_FALSE(v.at("G_is_dP_dq").pass);
    CHECK(v.at("G_is_dP_dq").detail.find("(3)") != std::string::npos);
    CHECK_FALSE(v.at("energy_balance").pass);
    CHECK(v.at("c_is_Cqd").pass);
  }
  SECTION("c with a sign flipped") {
    Derived d;
    d.mechanics.c(1, 0) = -d.mechanics.c(1, 0);
    const auto v = by_check(check_mechanics(d.robot, d.mechanics));
    CHECK_FALSE(v.at("c_is_Cqd").pass);
    CHECK_FALSE(v.at("energy_balance").pass);
    CHECK(v.at("G_is_dP_dq").pass);
  }
}
