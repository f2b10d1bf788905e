// A plan read back from gait.csv (io/plan_file.hpp) and made a walk again
// (planning/planned_walk.hpp): the quintic fill-in is exact for quintics; the
// scripted walk written and read back is the walk plan_walk makes; a broken
// file, or one outside the robot's limits, is an error naming its line and column.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>

#include "biped/io/gait_file.hpp"
#include "biped/io/gait_output.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/io/plan_file.hpp"
#include "biped/planning/quintic_hermite.hpp"
#include "bipedgen/common/input_error.hpp"
#include "csv_cell.hpp"

using namespace biped;

TEST_CASE("the quintic Hermite fill-in reproduces a quintic and its derivatives", "[plan]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 20; ++trial) {
    std::array<double, 6> a{};
    for (double& x : a) x = u(rng);
    // p(t) = sum a_i t^i on [t0, t0 + h], evaluated by Horner with its derivatives
    const auto p = [&](double t) {
      Motion1 m{0, 0, 0};
      for (int i = 5; i >= 0; --i) {
        m.qdd = m.qdd * t + 2 * m.qd;
        m.qd = m.qd * t + m.q;
        m.q = m.q * t + a[static_cast<size_t>(i)];
      }
      return m;
    };
    const double t0 = u(rng), h = 0.05 + std::abs(u(rng));
    for (double s : {0.0, 0.13, 0.5, 0.77, 1.0}) {
      const Motion1 got = quintic_hermite(p(t0), p(t0 + h), h, s), want = p(t0 + s * h);
      CHECK(got.q == Approx(want.q).margin(1e-12));
      CHECK(got.qd == Approx(want.qd).margin(1e-11));
      CHECK(got.qdd == Approx(want.qdd).margin(1e-9));
    }
  }
}

namespace {
struct ScriptedWalk {
  ParameterSet robot = load_parameters(BIPED_ROBOT_FILE);
  GaitSpec gait = load_gait(BIPED_GAIT_FILE);
  [[nodiscard]] Walk with_steps(int steps) const {
    GaitSpec g = gait;
    g.steps = steps;
    return plan_walk(robot, g);
  }
};
const ScriptedWalk& scripted() {
  static const ScriptedWalk s;
  return s;
}
// The bundled robot's limits on the bundled gait's soles.
const PlanLimits& limits() {
  static const PlanLimits l(scripted().robot, scripted().gait.sole_length);
  return l;
}

// parse_planned_step's message for `text`, or "accepted".
std::string error_of(const std::string& text) {
  try {
    (void)parse_planned_step(text, "plan/gait.csv", limits());
  } catch (const bipedgen::InputError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST_CASE("a scripted walk written to gait.csv and read back is the walk plan_walk makes", "[plan]") {
  const Walk two = scripted().with_steps(2), four = scripted().with_steps(4);
  const PlannedStep step = parse_planned_step(gait_csv(two), "gait.csv", limits());
  CHECK(step.step_length == Approx(scripted().gait.step_length).epsilon(1e-12));
  CHECK(step.step_period == Approx(scripted().gait.step_period).epsilon(1e-12));
  CHECK(step.double_support_time == Approx(scripted().gait.double_support_time()).margin(1e-12));

  const Walk back = walk_from_step(step, scripted().gait, 4);
  REQUIRE(back.samples.size() == four.samples.size() + 1);  // and the closing state
  double worst = 0;
  for (size_t i = 0; i < four.samples.size(); ++i) {
    const WalkSample &a = four.samples[i], &b = back.samples[i];
    CHECK(b.step == a.step);
    CHECK(b.phase == a.phase);
    worst = std::max({worst, std::abs(a.t - b.t), (a.q - b.q).cwiseAbs().maxCoeff(), (a.qd - b.qd).cwiseAbs().maxCoeff(),
                      (a.qdd - b.qdd).cwiseAbs().maxCoeff(), std::abs(a.stance_x - b.stance_x), std::abs(a.swing_x - b.swing_x),
                      std::abs(a.x_zmp - b.x_zmp)});
  }
  CHECK(worst < 1e-9);
  // the closing state: step 4 would start where step 0 did, legs as after four swaps, one walk length on
  const WalkSample& last = back.samples.back();
  CHECK(last.t == Approx(4 * scripted().gait.step_period));
  CHECK((last.q - four.samples.front().q).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("between the nodes of a coarse plan, q and q' are the integrals of q''", "[plan]") {
  // every 25th sample of the scripted step: the fill-in's q'' must integrate to its q' and q
  const Walk two = scripted().with_steps(2);
  PlannedStep step = parse_planned_step(gait_csv(two), "gait.csv", limits());
  std::vector<WalkSample> coarse;
  for (size_t i = 0; i < step.nodes.size(); i += 25) coarse.push_back(step.nodes[i]);
  coarse.push_back(step.nodes.back());
  step.nodes = coarse;
  const Walk w = walk_from_step(step, scripted().gait, 1);
  const double dt = w.gait.sample_period;
  double worst_qd = 0, worst_q = 0;
  for (size_t i = 1; i + 1 < w.samples.size(); ++i) {
    const WalkSample &a = w.samples[i - 1], &b = w.samples[i], &c = w.samples[i + 1];
    worst_qd = std::max(worst_qd, ((c.qd - a.qd) / (2 * dt) - b.qdd).cwiseAbs().maxCoeff());
    worst_q = std::max(worst_q, ((c.q - a.q) / (2 * dt) - b.qd).cwiseAbs().maxCoeff());
  }
  // central differences of a smooth motion at 1 ms: errors of order dt^2 times the third derivative
  CHECK(worst_qd < 0.05);
  CHECK(worst_q < 1e-3);
}

TEST_CASE("a broken gait.csv is an error naming its line and column", "[plan]") {
  const std::string good = gait_csv(scripted().with_steps(2));
  CHECK_THAT(error_of(""), Catch::Contains("plan/gait.csv") && Catch::Contains("no header"));
  CHECK_THAT(error_of(test::with_cell(good, 1, 4, "q_knee")), Catch::Contains("q_knee") && Catch::Contains("not a gait.csv column"));
  CHECK_THAT(error_of(test::with_cell(good, 5, 3, "0.1x")), Catch::Contains("plan/gait.csv:5") && Catch::Contains("q_d1L"));
  CHECK_THAT(error_of(test::with_cell(good, 7, 3, "1e400")), Catch::Contains("plan/gait.csv:7") && Catch::Contains("q_d1L"));
  CHECK_THAT(error_of(test::with_cell(good, 6, 2, "XS")), Catch::Contains("plan/gait.csv:6") && Catch::Contains("phase"));
  CHECK_THAT(error_of(test::with_cell(good, 9, 0, "0")), Catch::Contains("plan/gait.csv:9") && Catch::Contains("increase"));
  CHECK_THAT(error_of(test::with_cell(good, 2, 31, "0.1")), Catch::Contains("swing_x") && Catch::Contains("behind"));
  CHECK_THAT(error_of(good.substr(0, good.find('\n', good.size() / 2)) + "\n1,0,SS\n"), Catch::Contains("too few columns"));
  // one step whose last row is not where the next would start
  std::istringstream rows(good);
  std::string step0, row;
  while (std::getline(rows, row))
    if (row.rfind("time,", 0) == 0 || row.find(",0,") == row.find(',')) step0 += row + "\n";
  CHECK_THAT(error_of(step0), Catch::Contains("the next step starts in"));
  CHECK(error_of(good) == "accepted");
}

TEST_CASE("a gait.csv outside the robot's limits is refused, naming the line, the column and the limit broken", "[plan]") {
  const std::string good = gait_csv(scripted().with_steps(2));
  REQUIRE(error_of(good) == "accepted");
  struct Rejection {
    size_t line, column;  // the cell changed (line 1: the header; columns from 0, gait.csv's order)
    std::string value, key, fragment;
  };
  // line 5: the fourth row, in double support; columns 3-7 q, 8-12 q', 13-17 q'', 18 x_zmp, 20 kappa,
  // 28 tau_coupled_th3, 31 swing_x, 32 swing_y
  const std::vector<Rejection> table = {
      {5, 3, "1e300", "q_d1L", "1e+300 m breaks |q_d1L| <= 0.1 m (the rolling contact soleL rolls on its sole, 0.2 m long"},
      {5, 6, "-0.15", "q_d1R", "-0.15 m breaks |q_d1R| <= 0.1 m (the rolling contact soleR"},
      {5, 6, "-0.15", "q_d1R", "half of it each way from the centre) by 0.05 m"},
      {5, 5, "4", "q_th3", "4 rad breaks |q_th3| <= pi rad (an absolute angle from the vertical: beyond it a pose repeats) by 0.858 rad"},
      {5, 4, "-1e300", "q_th2L", "breaks |q_th2L| <= pi rad"},
      {5, 4, "1", "q_th2L", "the model's limit knee_flexion_L >= 0 is -"},
      {5, 7, "1", "q_th2R", "the model's limit knee_flexion_R >= 0 is -"},
      {5, 20, "1.5", "kappa", "1.5 is no share of the load (the front sole's, within [0, 1]): outside by 0.5"},
      {5, 20, "-0.25", "kappa", "outside by 0.25"},
      {2, 31, "-1e300", "swing_x", "-1e+300 m, where this row's q puts the swing sole (soleR) at -0.2 m"},
      {5, 32, "0.5", "swing_y", "off by 0.5 m"},
      {5, 8, "1e300", "qd_d1L", "1e+300 is more than the two rows can hold"},
      {5, 15, "-1e300", "qdd_th3", "which breaks |q_th3| <= pi rad"},
      {5, 12, "1e6", "qd_th2R", "(the motion between lines 4 and 5)"},
      {5, 3, "nan", "q_d1L", "expected a finite number"},
      {5, 10, "inf", "qd_th3", "expected a finite number"},
      {5, 18, "-inf", "x_zmp", "expected a finite number"},
      {5, 28, "1e400", "tau_coupled_th3", "out of range"},
  };
  for (const Rejection& r : table) {
    INFO("line " << r.line << ", column " << r.column << " = " << r.value);
    const std::string message = error_of(test::with_cell(good, r.line, r.column, r.value));
    CHECK_THAT(message,
               Catch::StartsWith("plan/gait.csv:" + std::to_string(r.line) + ": key '" + r.key + "': ") && Catch::Contains(r.fragment));
  }
}

TEST_CASE("biped optimize's brisk step keeps the limits on its own soles, not on soles half as long", "[plan]") {
  std::ifstream in(std::string(BIPEDGEN_TEST_DATA) + "/brisk_step_gait.csv");
  const std::string brisk((std::istreambuf_iterator<char>(in)), {});
  REQUIRE(brisk.size() > 1000);
  CHECK_NOTHROW(parse_planned_step(brisk, "brisk/gait.csv", limits()));
  // its swing rack travels 8.3 cm: on 0.1 m soles the gear would roll off the rack
  CHECK_THROWS_WITH(parse_planned_step(brisk, "brisk/gait.csv", PlanLimits(scripted().robot, 0.1)),
                    Catch::Contains("key 'q_d1R'") && Catch::Contains("|q_d1R| <= 0.05 m"));
}
