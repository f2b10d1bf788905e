// The planned walk on the default robot and gait: the paper's constraints,
// continuity, the ZMP held in the sole, periodicity, and the ZMP against an
// independent Newton-Euler computation; and the rejections.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "biped/io/gait_file.hpp"
#include "biped/io/gait_output.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/planning/gait_spec.hpp"
#include "biped/planning/generated_models.hpp"
#include "biped/planning/support_polygon.hpp"
#include "biped/planning/walk.hpp"
#include "biped/planning/zmp_reference.hpp"

using namespace biped;
namespace fs = bipedgen::paper_biped::full_ss;

namespace {
const ParameterSet& robot() {
  static const ParameterSet p = load_parameters(BIPED_ROBOT_FILE);
  return p;
}
const GaitSpec& gait() {
  static const GaitSpec g = load_gait(BIPED_GAIT_FILE);
  return g;
}
const Walk& walk() {
  static const Walk w = plan_walk(robot(), gait());
  return w;
}
std::string gait_text() {
  std::ifstream in(BIPED_GAIT_FILE);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
std::string replaced(const std::string& from, const std::string& to) {
  std::string t = gait_text();
  const size_t at = t.find(from);
  REQUIRE(at != std::string::npos);
  return t.replace(at, from.size(), to);
}
std::string gait_error(const std::string& text) {
  try {
    parse_gait(text, "gait.yaml");
  } catch (const GaitError& e) {
    return e.what();
  }
  FAIL("no error");
  return "";
}
}  // namespace

TEST_CASE("the default walk keeps the ZMP inside the support polygon at every sample", "[gait]") {
  const Walk& w = walk();
  REQUIRE(w.summary.steps >= 4);
  REQUIRE(w.samples.size() == static_cast<size_t>(w.summary.steps * gait().samples_per_step()));
  for (const WalkSample& s : w.samples) {
    const bool ds = s.phase == Phase::double_support;
    INFO("t = " << s.t);
    CHECK(support_polygon(gait(), s.stance_x, ds).margin(s.x_zmp) > 0);
    CHECK(std::abs(s.x_zmp - s.zmp_reference) < 1e-8);  // the torso puts it where it is asked to be
  }
  CHECK(w.summary.zmp_margin_min > 0);
}

TEST_CASE("the torso motion is periodic", "[gait]") {
  CHECK(walk().summary.torso_periodicity_residual < 1e-8);
  // and the paper's forward marching, from its three start angles, is not
  for (const TorsoMarch& m : walk().marches) CHECK((m.trajectory.diverged || m.trajectory.periodicity_residual > 1e-3));
}

TEST_CASE("double support: rear sole on the ground, stance knee straight, rear knee bending to alpha", "[gait]") {
  const auto k = constants_of<FullSingleSupport>(robot());
  const double R = robot().values.at("R"), beta = robot().values.at("beta");
  double last_flex = 0;
  for (const LowerBodySample& s : walk().step_lower_body) {
    INFO("t = " << s.t);
    CHECK(s.q(th2L) == Approx(beta + s.q(d1L) / R).margin(1e-14));
    if (s.phase == Phase::double_support) {
      const Eigen::Vector2d sole = fs::soleR_position(k, s.q);
      CHECK(sole.x() == Approx(-gait().step_length).margin(1e-9));
      CHECK(sole.y() == Approx(0).margin(1e-9));
      const double flex = beta + s.q(d1R) / R - s.q(th2R);
      CHECK(flex >= last_flex - 1e-12);  // monotonic bending
      CHECK(flex <= gait().alpha + 1e-12);
      last_flex = flex;
    }
  }
  CHECK(last_flex == Approx(gait().alpha).epsilon(1e-3));
}

TEST_CASE("single support: swing foot above ground, no backward bending of the swing knee", "[gait]") {
  CHECK(walk().summary.swing_clearance_min > 0);
  CHECK(walk().summary.knee_flexion_min >= -1e-9);
  const auto k = constants_of<FullSingleSupport>(robot());
  for (const LowerBodySample& s : walk().step_lower_body) {
    if (s.phase != Phase::single_support) continue;
    const Eigen::Vector2d sole = fs::soleR_position(k, s.q);
    CHECK(sole.x() == Approx(s.swing_x).margin(1e-9));
    CHECK(sole.y() == Approx(s.swing_y).margin(1e-9));
    CHECK(s.swing_y >= 0);
  }
}

TEST_CASE("positions and velocities are continuous across phases and steps", "[gait]") {
  CHECK(walk().summary.q_jump_max < 1e-9);
  CHECK(walk().summary.qd_jump_max < 1e-9);
  // the analytic rates agree with central differences of the positions
  const auto& lb = walk().step_lower_body;
  const double dt = gait().sample_period;
  for (size_t i = 1; i + 1 < lb.size(); ++i) {
    if (lb[i - 1].phase != lb[i + 1].phase) continue;
    const Q fd = (lb[i + 1].q - lb[i - 1].q) / (2 * dt);
    const Q fdd = (lb[i + 1].q - 2 * lb[i].q + lb[i - 1].q) / (dt * dt);
    INFO("t = " << lb[i].t);
    CHECK((fd - lb[i].qd).cwiseAbs().maxCoeff() < 5e-4);  // O(dt^2 q''') near touch-down
    CHECK((fdd - lb[i].qdd).cwiseAbs().maxCoeff() < 5e-2);
  }
  // walk samples across a step boundary: legs swapped, the world frame continuous
  const auto& ws = walk().samples;
  const auto n = static_cast<size_t>(gait().samples_per_step());
  for (size_t b = n; b < ws.size(); b += n) {
    CHECK((ws[b].q - ws[b - 1].q).cwiseAbs().maxCoeff() < 1e-3);
    CHECK(std::abs(ws[b].x_zmp - ws[b - 1].x_zmp) < 1e-3);
  }
}

TEST_CASE("the generated ZMP equals the ZMP of the ground reaction by Newton-Euler on the whole robot", "[gait]") {
  // independent route: sum of m (a + g) and of the moments r x m (a + g) - I w', with the COM accelerations
  // taken by central differences of the generated COM *positions* along q(t + h) = q + h q' + h^2/2 q''
  // (their second derivative at h = 0 is the COM acceleration; the generated com_accelerations are not used).
  // (the paper's angles grow clockwise, towards +x: a body spun that way needs the ground's push behind it,
  // so its I w' moves the ZMP backwards; the sign is also checked against MuJoCo in test_walker.cpp)
  const auto p = biped::params_of(robot());
  const auto k = fs::constants(p);
  const auto masses = fs::body_masses(p);
  const double g = robot().values.at("g"), R = robot().values.at("R");
  for (size_t i = 0; i < walk().step_lower_body.size(); i += 97) {
    const WalkSample& s = walk().samples[i];  // step 0: stance = left, no swap
    const double h = 1e-4;                    // error O(h^2) from the path, O(eps / h^2) = 1e-8 from rounding
    const auto at = [&](double dt) { return fs::com_positions(k, Q(s.q + dt * s.qd + 0.5 * dt * dt * s.qdd)); };
    const fs::BodyPoints<double> r = at(0), a = (at(h) - 2 * r + at(-h)) / (h * h);
    // angular accelerations of the rotating bodies: shanks d1/R, thighs th2, torso th3 (fs::kBodyNames order)
    const std::array<double, fs::kBodies> w_dot = {s.qdd(d1L) / R, s.qdd(th2L), 0, s.qdd(th3), s.qdd(th2R), s.qdd(d1R) / R, 0};
    const std::array<double, fs::kBodies> inertia = {robot().values.at("I1"), robot().values.at("I2"), 0, robot().values.at("I3"),
                                                     robot().values.at("I2"), robot().values.at("I1"), 0};
    double fy = robot().values.at("m0") * g, moment = 0;  // the fixed stance foot: weight at x = 0
    for (int b = 0; b < fs::kBodies; ++b) {
      const double fx_b = masses(b) * a(0, b), fy_b = masses(b) * (a(1, b) + g);
      fy += fy_b;
      moment += r(0, b) * fy_b - r(1, b) * fx_b - inertia[static_cast<size_t>(b)] * w_dot[static_cast<size_t>(b)];
    }
    INFO("t = " << s.t);
    CHECK(s.x_zmp == Approx(moment / fy).margin(1e-6));  // m; the differences' error
  }
}

TEST_CASE("the torso torque is the same in the decoupled and the coupled model", "[gait]") {
  // the swing leg acts on the torso only through the hip, whose motion both models share
  CHECK(walk().summary.decoupling_torque_error[th3] < 1e-12);
  // while the legs' torques differ: the paper's decoupling is an approximation. docs/walk.md and the
  // README: off by up to 44 % of the legs' torques (d1L 0.44, th2L 0.44, d1R 0.36, th2R 0.22), the
  // kappa-blend up to 39 % (d1L 0.18, th2L 0.17, d1R 0.34, th2R 0.39): each held within 0.01
  const auto& decoupling = walk().summary.decoupling_torque_error;
  const auto& blend = walk().summary.blend_torque_error;
  const std::array<std::pair<int, double>, 4> single = {{{d1L, 0.44}, {th2L, 0.44}, {d1R, 0.36}, {th2R, 0.22}}};
  const std::array<std::pair<int, double>, 4> double_support = {{{d1L, 0.18}, {th2L, 0.17}, {d1R, 0.34}, {th2R, 0.39}}};
  for (const auto& [j, figure] : single) CHECK(decoupling[j] == Approx(figure).margin(0.01));
  for (const auto& [j, figure] : double_support) CHECK(blend[j] == Approx(figure).margin(0.01));
  CHECK(blend[th3] < 1e-12);
}

TEST_CASE("gait output is deterministic", "[gait]") { CHECK(gait_csv(plan_walk(robot(), gait())) == gait_csv(walk())); }

TEST_CASE("an unreachable step and an impossible balance are rejected with their messages", "[gait]") {
  const GaitSpec far = parse_gait(replaced("step_length: 0.20", "step_length: 1.5"), "gait.yaml");
  CHECK_THROWS_WITH(plan_walk(robot(), far), Catch::Contains("t = 0 s") && Catch::Contains("out of reach"));
  ParameterSet light = robot();
  light.values["m3"] = 0.3;  // a torso too light to balance the legs
  CHECK_THROWS_WITH(plan_walk(light, gait()), Catch::Contains("no torso motion") && Catch::Contains("t = "));
}

TEST_CASE("bad gait files are rejected with file, key and line", "[gait]") {
  CHECK_THAT(gait_error(replaced("step_period: 1.4", "step_period: -1")), Catch::Contains("'step_period'") && Catch::Contains("positive"));
  CHECK_THAT(gait_error(replaced("double_support_fraction: 0.2", "double_support_fraction: 1.5")),
             Catch::Contains("'double_support_fraction'"));
  CHECK_THAT(gait_error(replaced("steps: 4", "steps: 2.5")), Catch::Contains("'steps'"));
  CHECK_THAT(gait_error(replaced("steps: 4", "stepz: 4")), Catch::Contains("'stepz'") && Catch::Contains("unknown"));
  CHECK_THAT(gait_error(replaced("sole_length: 0.20\n", "")), Catch::Contains("'sole_length'") && Catch::Contains("missing"));
  CHECK_THAT(gait_error(replaced("shape: smooth", "shape: wavy")), Catch::Contains("zmp_reference.shape"));
  CHECK_THAT(gait_error(replaced("swing_clearance: 0.04", "swing_clearance: high")),
             Catch::Contains("gait.yaml:") && Catch::Contains("number"));
  CHECK_THAT(gait_error(replaced("sample_period: 0.001", "sample_period: 0.1")), Catch::Contains("too coarse"));
}

TEST_CASE("a gait that asks for too much work is refused before anything is allocated", "[gait][limits]") {
  // the crash and the 8 GB of a slip for milliseconds: refused with the number it would need and the limit
  for (const char* period : {"step_period: 999999999999999999999", "step_period: 5000"}) {
    const std::string e = gait_error(replaced("step_period: 1.4", period));
    CHECK_THAT(e, Catch::Contains("'step_period'") && Catch::Contains("samples") && Catch::Contains("the limit is 100000"));
  }
  CHECK_THAT(gait_error(replaced("steps: 4", "steps: 2000")), Catch::Contains("'steps'") && Catch::Contains("the limit is 2000000"));
  // the same check guards the planner for a spec built in code (e.g. --steps of biped simulate)
  GaitSpec many = gait();
  many.steps = 10000;
  CHECK_THROWS_WITH(plan_walk(robot(), many), Catch::Contains("the limit is 2000000"));
}
