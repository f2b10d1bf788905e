// `biped optimize` as a program: the default problem solves, and the step it
// writes is re-checked here independently of the optimiser, by the generated
// model evaluated on gait.csv's columns (torques, centre of pressure, forces,
// the swing sole) and by the samples' own consistency (q and q' the exact
// integrals of the piecewise-linear q''). Bad and infeasible problems exit 2
// with no gait written.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <vector>

#include "biped/io/parameter_file.hpp"
#include "biped/io/problem_file.hpp"
#include "biped/optimize/step_objective.hpp"
#include "biped/planning/generated_models.hpp"
#include "biped/planning/state.hpp"
#include "figure_check.hpp"
#include "run_command.hpp"

namespace fs = bipedgen::paper_biped::full_ss;

namespace {

std::string optimize(const std::string& problem, const std::filesystem::path& out) {
  return std::string(BIPED_EXE) + " optimize --params " + BIPED_ROBOT_FILE + " --problem " + problem + " --out " + out.string();
}

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  [[nodiscard]] double at(size_t row, const std::string& column) const {
    for (size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == column) return rows[row][c];
    FAIL("no column " << column);
    return 0;
  }
  [[nodiscard]] biped::Q vector(size_t row, const std::string& prefix) const {
    biped::Q v;
    for (int i = 0; i < fs::kDof; ++i) v(i) = at(row, prefix + fs::kCoordinateNames[i]);
    return v;
  }
};

Table read_csv(const std::filesystem::path& file) {
  Table t;
  std::ifstream in(file);
  std::string line, cell;
  std::getline(in, line);
  for (std::stringstream header(line); std::getline(header, cell, ',');) t.columns.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::stringstream fields(line); std::getline(fields, cell, ',');)
      row.push_back(cell == "SS" ? 0.0 : (cell == "DS" ? 1.0 : std::stod(cell)));  // the phase: 1 in double support
    t.rows.push_back(row);
  }
  return t;
}

// What the step in DIR integrates to, from gait.csv's columns alone.
struct StepIntegrals {
  double torque_squared = 0;      // integral of |tau|^2 (trapezoidal over the nodes)
  double positive_work = 0;       // integral of sum_j max(0, tau_j q'_j)
  double cop_offset_squared = 0;  // integral of (x_cop / (sole_length / 2))^2, single support
  double cop_margin_min = 1e300;  // m, least distance of the centre of pressure to the sole's edge, single support
  int double_support_rows = 0;
};

// Re-evaluates the step written in `out` by the generated model on gait.csv's columns: every
// constraint of the problem holds, q and q' integrate q'', the step closes with the legs swapped.
StepIntegrals recheck_step(const std::filesystem::path& out, const biped::ProblemSpec& p) {
  const biped::ParameterSet robot = biped::load_parameters(BIPED_ROBOT_FILE);
  const auto k = biped::constants_of<biped::FullSingleSupport>(robot);
  const double foot_weight = robot.values.at("m0") * robot.values.at("g"), R = robot.values.at("R"), beta = robot.values.at("beta");
  const Table t = read_csv(out / "gait.csv");
  REQUIRE(t.rows.size() == static_cast<size_t>(p.nodes + 1));
  const double tol = 1e-5;  // IPOPT's constraint tolerance is 1e-7 on the scaled rows
  const size_t last = t.rows.size() - 1;
  size_t lift_off = 0;  // the first single-support row
  while (lift_off < last && t.at(lift_off, "phase") == 1.0) ++lift_off;
  StepIntegrals integrals;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    INFO("row " << i);
    const biped::Q q = t.vector(i, "q_"), qd = t.vector(i, "qd_"), qdd = t.vector(i, "qdd_");
    // the trapezoidal weight from the written times (a free double-support time spaces its nodes apart from single support's)
    const double weight =
        ((i > 0 ? t.at(i, "time") - t.at(i - 1, "time") : 0) + (i < last ? t.at(i + 1, "time") - t.at(i, "time") : 0)) / 2;
    const biped::Q tau = t.vector(i, "tau_coupled_");
    for (int j = 0; j < fs::kDof; ++j) {
      CHECK(std::abs(tau(j)) <= p.torque_limit[static_cast<size_t>(j)] * (1 + tol));
      CHECK(std::abs(qd(j)) <= p.rate_limit[static_cast<size_t>(j)] * (1 + tol));
      integrals.positive_work += weight * std::max(0.0, tau(j) * qd(j));
    }
    integrals.torque_squared += weight * tau.squaredNorm();
    // the whole reaction the motion needs: its centre of pressure from the emitted ZMP (the fixed
    // foot's weight added at the sole centre), its horizontal force sum m a_x over the generated centres of mass
    const double force = fs::zmp_vertical_force(k, q, qd, qdd) + foot_weight, cop = fs::zmp_moment(k, q, qd, qdd) / force;
    CHECK(cop == Approx(t.at(i, "x_zmp")).margin(1e-9));
    const fs::BodyPoints<double> acc = fs::com_accelerations(k, q, qd, qdd);
    const std::map<std::string, double> masses{{"shankL", robot.values.at("m1")}, {"thighL", robot.values.at("m2")},
                                               {"hipmass", robot.values.at("m")}, {"torso", robot.values.at("m3")},
                                               {"thighR", robot.values.at("m2")}, {"shankR", robot.values.at("m1")},
                                               {"footR", robot.values.at("m0")}};
    double fx = 0;
    for (int b = 0; b < fs::kBodies; ++b) fx += masses.at(fs::kBodyNames[b]) * acc(0, b);
    const fs::Point<double> sole = fs::soleR_position(k, q);
    CHECK(sole(0) == Approx(t.at(i, "swing_x")).margin(1e-12));
    CHECK(beta + q(biped::d1L) / R - q(biped::th2L) >= -tol);
    CHECK(beta + q(biped::d1R) / R - q(biped::th2R) >= -tol);
    if (t.at(i, "phase") == 1.0) {
      // double support: the torques are the closed chain's, tau = ID - J^T f, so the difference lies in
      // J^T's range; f is the rear sole's force, pushing, inside its friction cone; the front sole
      // carries the rest; the rear sole stays on the floor a step behind
      const fs::PointJacobian<double> J = fs::soleR_jacobian(k, q);
      const biped::Q difference = fs::inverse_dynamics(k, q, qd, qdd) - tau;
      const Eigen::Vector2d rear = (J * J.transpose()).ldlt().solve(J * difference);
      CHECK((J.transpose() * rear - difference).norm() < 1e-6 * (1 + difference.norm()));
      const double front_normal = force - rear(1);
      CHECK(rear(1) >= -tol);
      CHECK(front_normal >= -tol);
      CHECK(std::abs(rear(0)) <= p.friction * rear(1) + tol);
      CHECK(std::abs(fx - rear(0)) <= p.friction * front_normal + tol);
      CHECK(t.at(i, "kappa") == Approx(front_normal / force).margin(1e-9));
      CHECK((sole - fs::Point<double>(-p.step_length, 0)).norm() < 1e-4);     // docs/optimize.md: 0.03 mm
      CHECK(cop >= -p.step_length - p.sole_length / 2 + p.cop_margin - tol);  // inside the support polygon
      CHECK(cop <= p.sole_length / 2 - p.cop_margin + tol);
      ++integrals.double_support_rows;
    } else {  // single support: the stance sole carries everything; the torques are full_ss's inverse dynamics
      CHECK((fs::inverse_dynamics(k, q, qd, qdd) - tau).norm() < 1e-9 * (1 + tau.norm()));
      CHECK(force >= p.normal_force_min - tol);
      CHECK(std::abs(cop) <= p.sole_length / 2 - p.cop_margin + tol);
      integrals.cop_offset_squared += weight * cop * cop * 4 / (p.sole_length * p.sole_length);
      integrals.cop_margin_min = std::min(integrals.cop_margin_min, p.sole_length / 2 - std::abs(cop));
      CHECK(std::abs(fx) <= p.friction * force + tol);
      // the swing sole over the middle of single support (lift-off is the first row after double support)
      const double s = static_cast<double>(i - lift_off) / static_cast<double>(p.nodes - lift_off);
      if (i > lift_off && i < last) CHECK(sole(1) >= (std::abs(s - 0.5) <= p.clearance_window / 2 ? p.swing_clearance : 0.0) - tol);
      CHECK(t.at(i, "kappa") == 1.0);
    }
    // q' and q'' are the rates of q: with q'' linear between samples, q' and q (a cubic spline) are its exact integrals
    if (i < last) {
      const double h = t.at(i + 1, "time") - t.at(i, "time");
      const biped::Q a1 = t.vector(i + 1, "qdd_");
      CHECK((t.vector(i + 1, "qd_") - qd - h / 2 * (qdd + a1)).norm() < tol);
      CHECK((t.vector(i + 1, "q_") - q - h * qd - h * h / 6 * (2 * qdd + a1)).norm() < tol);
    }
  }
  // touch-down: the swing sole at the step length on the floor, at rest; then the legs swap and the step repeats
  const biped::Q q_end = t.vector(last, "q_"), qd_end = t.vector(last, "qd_");
  CHECK((fs::soleR_position(k, q_end) - fs::Point<double>(p.step_length, 0)).norm() < tol);
  CHECK((fs::soleR_jacobian(k, q_end) * qd_end).norm() < tol);
  for (const char* prefix : {"q_", "qd_", "qdd_"}) CHECK((t.vector(0, prefix) - biped::swap_legs(t.vector(last, prefix))).norm() < tol);
  CHECK(t.at(last, "time") / p.step_length * p.speed == Approx(1.0).epsilon(1e-12));
  return integrals;
}

// The scripted step's least-effort cost from `biped gait`'s gait.csv in DIR: the coupled torques
// squared over step 0, at the file's sample period.
double scripted_torque_squared(const std::filesystem::path& dir) {
  const Table scripted = read_csv(dir / "gait.csv");
  double cost = 0;
  const double dt = scripted.at(1, "time") - scripted.at(0, "time");
  for (size_t i = 0; i < scripted.rows.size() && scripted.at(i, "step") == 0; ++i)
    cost += scripted.vector(i, "tau_coupled_").squaredNorm() * dt;
  return cost;
}

// The robot's weight, from its parameter file: two legs of foot, shank and thigh, the hip mass, the torso.
double robot_weight() {
  const biped::ParameterSet r = biped::load_parameters(BIPED_ROBOT_FILE);
  return (2 * (r.values.at("m0") + r.values.at("m1") + r.values.at("m2")) + r.values.at("m") + r.values.at("m3")) * r.values.at("g");
}

// A problem file with `key: value` in place of its own line for the key (added if it has none),
// in a file of its own named after `name`.
std::filesystem::path problem_with(const std::string& source, const std::string& key, const std::string& value, const std::string& name) {
  auto file = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".yaml");
  std::ifstream in(source);
  std::ofstream out(file);
  bool replaced = false;
  for (std::string line; std::getline(in, line);) {
    const bool ours = line.rfind(key + ":", 0) == 0;
    replaced = replaced || ours;
    out << (ours ? key + ": " + value : line) << '\n';
  }
  if (!replaced) out << key << ": " << value << '\n';
  return file;
}

// The bundled problem with another objective, in a file of its own.
std::filesystem::path bundled_problem_with(const std::string& objective) {
  return problem_with(std::string(BIPED_CONFIG_DIR) + "/optimize.yaml", "objective", objective, objective + "_problem");
}

}  // namespace

TEST_CASE("biped optimize solves the default problem, and its gait.csv meets every constraint when re-evaluated", "[optimize][cli]") {
  const auto out = test::fresh_dir("biped_optimize_out_");
  const std::string problem_file = std::string(BIPED_CONFIG_DIR) + "/optimize.yaml";
  const test::CommandResult r = test::run_command(optimize(problem_file, out));
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("EXIT:") == std::string::npos);  // IPOPT's output is in the log, not on stdout
  CHECK(std::filesystem::file_size(out / "ipopt.log") > 1000);
  const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  for (const char* key : {"speed", "step_length", "step_period", "objective", "cost", "cost_of_transport", "torque_peak", "cop_margin_min",
                          "max_constraint_violation", "solve_time_s", "iterations"})
    CHECK(summary.contains(key));
  CHECK(summary["objective"] == "torque_squared");
  // the six figures of biped gait, for the optimised step
  test::check_figures(out, {"joints", "swing_path", "torso", "zmp", "torques", "stick_figures"});
  const biped::ProblemSpec p = biped::load_problem(problem_file);
  const StepIntegrals step = recheck_step(out, p);
  CHECK(step.torque_squared == Approx(summary["cost"].get<double>()).epsilon(1e-9));
  CHECK(step.positive_work / (robot_weight() * p.step_length) == Approx(summary["cost_of_transport"].get<double>()).epsilon(1e-9));
  // README and docs/optimize.md: cost 256 (cost of transport 0.1406) in 33 iterations
  CHECK(summary["cost"].get<double>() == Approx(256).epsilon(0.01));
  CHECK(summary["cost_of_transport"].get<double>() == Approx(0.1406).epsilon(0.01));
  CHECK(std::abs(summary["iterations"].get<int>() - 33) <= 4);
  std::filesystem::remove_all(out);
}

TEST_CASE("biped optimize with double support: the closed chain's step meets every constraint when re-evaluated", "[optimize][cli]") {
  const auto out = test::fresh_dir("biped_optimize_double_support_");
  const auto problem_file =
      problem_with(std::string(BIPED_CONFIG_DIR) + "/optimize.yaml", "double_support_fraction", "0.2", "double_support");
  const biped::ProblemSpec p = biped::load_problem(problem_file.string());
  const test::CommandResult r = test::run_command(optimize(problem_file.string(), out));
  std::filesystem::remove(problem_file);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  CHECK(summary["double_support_fraction"].get<double>() == Approx(0.2));
  const StepIntegrals step = recheck_step(out, p);
  CHECK(step.double_support_rows == 8);  // rows 0..7 of 40 intervals; row 8 is the lift-off
  CHECK(step.torque_squared == Approx(summary["cost"].get<double>()).epsilon(1e-9));
  CHECK(std::abs(summary["iterations"].get<int>() - 64) <= 6);  // README and docs/optimize.md: 64 iterations
  CHECK(summary["cop_margin_min"].get<double>() >= p.cop_margin - 1e-6);
  // the load passes without a jump: at touch-down (row 0) the front sole carries only its foot (at lift-off the
  // rear sole carries nothing: kappa 1 in the lift-off row, checked with single support's rows)
  const Table t = read_csv(out / "gait.csv");
  const biped::ParameterSet robot = biped::load_parameters(BIPED_ROBOT_FILE);
  const auto k = biped::constants_of<biped::FullSingleSupport>(robot);
  const biped::Q q = t.vector(0, "q_"), qd = t.vector(0, "qd_"), qdd = t.vector(0, "qdd_");
  const double foot_weight = robot.values.at("m0") * robot.values.at("g"), force = fs::zmp_vertical_force(k, q, qd, qdd) + foot_weight;
  CHECK(t.at(0, "kappa") * force == Approx(foot_weight).margin(1e-4));
  // double_support.csv: the rear sole's force at each double-support node, the one gait.csv's torques
  // imply (tau = ID - J^T f, recovered here from them), its centre of pressure inside the rear sole
  const Table rear = read_csv(out / "double_support.csv");
  REQUIRE(rear.rows.size() == 9);  // nodes 0..8, the last the lift-off
  for (size_t i = 0; i < rear.rows.size(); ++i) {
    INFO("double-support row " << i);
    CHECK(rear.at(i, "time") == t.at(i, "time"));
    const biped::Q qi = t.vector(i, "q_");
    const fs::PointJacobian<double> J = fs::soleR_jacobian(k, qi);
    const biped::Q difference = fs::inverse_dynamics(k, qi, t.vector(i, "qd_"), t.vector(i, "qdd_")) - t.vector(i, "tau_coupled_");
    const Eigen::Vector2d implied = (J * J.transpose()).ldlt().solve(J * difference);
    CHECK(rear.at(i, "rear_fx") == Approx(implied(0)).margin(1e-6 * (1 + implied.norm())));
    CHECK(rear.at(i, "rear_fy") == Approx(implied(1)).margin(1e-6 * (1 + implied.norm())));
    if (rear.at(i, "rear_fy") > 1)
      CHECK(std::abs(rear.at(i, "rear_moment") / rear.at(i, "rear_fy")) <= p.sole_length / 2 - p.cop_margin + 1e-5);
  }
  CHECK(rear.at(8, "rear_fy") == 0.0);  // unloaded at lift-off
  std::filesystem::remove_all(out);
}

TEST_CASE("biped optimize with a free double-support fraction: within its bounds, no dearer than a fixed fraction inside them",
          "[optimize][cli]") {
  const auto solve = [](const std::string& fraction, const std::string& name) {
    const auto out = test::fresh_dir("biped_optimize_" + name + "_");
    const auto problem_file = problem_with(std::string(BIPED_CONFIG_DIR) + "/optimize.yaml", "double_support_fraction", fraction, name);
    const biped::ProblemSpec p = biped::load_problem(problem_file.string());
    const test::CommandResult r = test::run_command(optimize(problem_file.string(), out));
    std::filesystem::remove(problem_file);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const StepIntegrals step = recheck_step(out, p);
    const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
    CHECK(step.torque_squared == Approx(summary["cost"].get<double>()).epsilon(1e-9));
    std::filesystem::remove_all(out);
    return std::pair{summary, step};
  };
  // {0.1, 0.3}: 8 intervals of 40 in double support, as the fixed 0.2, whose step is the free one's at
  // T_ds = 0.2 T: the free optimum is no dearer. Measured: 562.5 at the lower bound, 0.1 (fixed 0.2: 1025.3;
  // fixed 0.1, on 4 intervals: 562.8)
  const auto [free, free_step] = solve("{min: 0.1, max: 0.3}", "free_ds");
  const auto [fixed, fixed_step] = solve("0.2", "fixed_ds");
  CHECK(free_step.double_support_rows == 8);
  const double fraction = free["double_support_fraction"].get<double>();
  CHECK(fraction >= 0.1 - 1e-9);
  CHECK(fraction <= 0.3 + 1e-9);
  CHECK(free["cost"].get<double>() <= fixed["cost"].get<double>() * (1 + 1e-6));
  CHECK(free["cost"].get<double>() < 0.9 * fixed["cost"].get<double>());  // and the freedom is used
  // README and docs/optimize.md: the optimiser keeps 0.1, cost 0.55x the fixed 0.2's, 57 iterations
  CHECK(fraction == Approx(0.1).margin(1e-6));
  CHECK(free["cost"].get<double>() / fixed["cost"].get<double>() == Approx(0.55).margin(0.01));
  CHECK(std::abs(free["iterations"].get<int>() - 57) <= 6);

  // the scripted gait's fraction is fixed: no start from it (exit 2, nothing written)
  const auto problem_file = problem_with(std::string(BIPED_CONFIG_DIR) + "/optimize_scripted_point.yaml", "double_support_fraction",
                                         "{min: 0.1, max: 0.3}", "free_scripted");
  const auto none = test::fresh_dir("biped_free_scripted_");
  const test::CommandResult bad = test::run_command(optimize(problem_file.string(), none) + " --from-scripted --gait " + BIPED_GAIT_FILE);
  std::filesystem::remove(problem_file);
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::Contains("double_support_fraction is free"));
  CHECK_FALSE(std::filesystem::exists(none));
}

namespace {
// The bundled problem solved twice, with torque_squared (its own objective) and with another,
// each step re-checked by recheck_step; the folders go when this does.
struct ObjectivePair {
  biped::ProblemSpec problem;
  std::filesystem::path least_effort, other;
  StepIntegrals effort, step;
  nlohmann::json summary;  // the other objective's
  ObjectivePair(const ObjectivePair&) = delete;
  ObjectivePair& operator=(const ObjectivePair&) = delete;
  ObjectivePair(ObjectivePair&&) = delete;
  ObjectivePair& operator=(ObjectivePair&&) = delete;
  ~ObjectivePair() {
    for (const auto* d : {&least_effort, &other}) std::filesystem::remove_all(*d);
  }
  explicit ObjectivePair(const std::string& objective)
      : least_effort(test::fresh_dir("biped_optimize_effort_")), other(test::fresh_dir("biped_optimize_" + objective + "_")) {
    const auto problem_file = bundled_problem_with(objective);
    problem = biped::load_problem(problem_file.string());
    REQUIRE(biped::objective_name(problem.objective) == objective);
    REQUIRE(test::run_command(optimize(std::string(BIPED_CONFIG_DIR) + "/optimize.yaml", least_effort)).status == 0);
    const test::CommandResult r = test::run_command(optimize(problem_file.string(), other));
    std::filesystem::remove(problem_file);
    INFO(r.err);
    REQUIRE(r.status == 0);
    summary = nlohmann::json::parse(std::ifstream(other / "summary.json"));
    CHECK(summary["objective"] == objective);
    CHECK(std::filesystem::exists(other / "ipopt_least_effort.log"));  // solved from the least-effort step
    effort = recheck_step(least_effort, problem);
    step = recheck_step(other, problem);
  }
};

}  // namespace

TEST_CASE("biped optimize with objective cost_of_transport walks on less positive work than the least-effort step", "[optimize][cli]") {
  const ObjectivePair run("cost_of_transport");
  const biped::ProblemSpec& p = run.problem;
  const double scale = 1 / (robot_weight() * p.step_length);
  const double cot = run.step.positive_work * scale, cost = run.summary["cost"].get<double>();
  CHECK(cot == Approx(run.summary["cost_of_transport"].get<double>()).epsilon(1e-9));
  // the objective is the smoothed cost of transport, above it by at most e/2 per joint over the step, and the regularisation
  const double smoothing = 5 * biped::kPowerSmoothing / 2 * p.step_period() * scale,
               regularisation = biped::kTorqueRegularisation * run.step.torque_squared;
  CHECK(cost >= cot + regularisation - 1e-9);
  CHECK(cost <= cot + regularisation + smoothing + 1e-9);
  CHECK(cot < 0.9 * run.effort.positive_work * scale);
  // README and docs/optimize.md: 0.0177 against the least-effort step's 0.1406 (measured 2026-12-19;
  // 0.0117 when the objective came, before later changes to the NLP)
  CHECK(cot == Approx(0.0177).epsilon(0.05));
  CHECK(run.step.torque_squared > run.effort.torque_squared);  // each is the other's worse: neither optimum is the other
}

TEST_CASE("biped optimize with objective zmp_margin keeps the centre of pressure nearer the sole's middle than the least-effort step",
          "[optimize][cli]") {
  const ObjectivePair run("zmp_margin");
  const biped::ProblemSpec& p = run.problem;
  // the cost is the centre of pressure's mean-square offset in half soles plus the small torque term
  CHECK(run.summary["cost"].get<double>() ==
        Approx(run.step.cop_offset_squared + biped::kZmpTorqueRegularisation * run.step.torque_squared).epsilon(1e-6));
  CHECK(run.summary["cop_margin_min"].get<double>() == Approx(run.step.cop_margin_min).margin(1e-9));
  // the least-effort step leans on its margin (cop_margin); this one keeps the centre of pressure
  // within a fifth of the half sole of the middle (measured: 6 mm of 100 mm)
  CHECK(run.effort.cop_margin_min < p.cop_margin + 1e-4);
  CHECK(run.step.cop_margin_min > 0.8 * p.sole_length / 2);
  CHECK(run.step.cop_margin_min == Approx(0.0939).margin(1e-3));  // README and docs/optimize.md: 93.9 mm
  CHECK(run.step.cop_offset_squared < 0.1 * run.effort.cop_offset_squared);
  CHECK(run.step.torque_squared > run.effort.torque_squared);
}

TEST_CASE("biped optimize reports an infeasible problem with the violated constraint, and writes no gait", "[optimize][cli]") {
  const auto out = test::fresh_dir("biped_optimize_infeasible_");
  const auto problem = std::filesystem::temp_directory_path() / ("weak_robot_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(problem) << "speed: 0.7\nstep_length: 0.4\nsole_length: 0.2\ncop_margin: 0.02\nswing_clearance: 0.03\nfriction: 0.7\n"
                            "torque_limit: {d1L: 1, th2L: 1, th3: 1, d1R: 1, th2R: 1}\n"
                            "rate_limit: {d1L: 2, th2L: 10, th3: 10, d1R: 2, th2R: 10}\nnodes: 20\n";
  const test::CommandResult r = test::run_command(optimize(problem.string(), out));
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("no feasible step") && Catch::Contains("violated most"));
  CHECK_FALSE(std::filesystem::exists(out / "gait.csv"));
  CHECK_FALSE(std::filesystem::exists(out / "summary.json"));
  std::filesystem::remove(problem);
  std::filesystem::remove_all(out);
}

TEST_CASE("biped optimize names the file, key and line of a bad problem file, and writes nothing", "[optimize][cli]") {
  const auto out = test::fresh_dir("biped_optimize_bad_");
  const auto problem = std::filesystem::temp_directory_path() / ("bad_problem_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(problem) << "speed: 0.7\nstep_length: 0.4\nsole_length: 0.2\ncop_margin: 0.2\n";
  const test::CommandResult r = test::run_command(optimize(problem.string(), out));
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains(problem.string() + ":4") && Catch::Contains("cop_margin"));
  CHECK_FALSE(std::filesystem::exists(out));
  std::filesystem::remove(problem);
}

TEST_CASE("the problem file's double_support_fraction: from 0 to 0.5, and at least two intervals when there is any", "[optimize]") {
  std::ifstream in(std::string(BIPED_CONFIG_DIR) + "/optimize.yaml");
  const std::string bundled((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const int line = static_cast<int>(std::count(bundled.begin(), bundled.end(), '\n')) + 1;
  const auto parse = [&](const std::string& value) {
    return biped::parse_problem(bundled + "double_support_fraction: " + value + "\n", "p.yaml");
  };
  CHECK(parse("0.2").double_support_intervals() == 8);
  CHECK(parse("0").double_support_intervals() == 0);
  const std::string where = "p.yaml:" + std::to_string(line);
  CHECK_THROWS_WITH(parse("0.6"), Catch::Contains(where) && Catch::Contains("double_support_fraction") && Catch::Contains("from 0 to 0.5"));
  CHECK_THROWS_WITH(parse("-0.1"), Catch::Contains("from 0 to 0.5"));
  CHECK_THROWS_WITH(parse("0.02"), Catch::Contains(where) && Catch::Contains("fewer than 2 of the 40 intervals"));
}

TEST_CASE("biped optimize --sweep solves each speed warm-started, as a cold start would, and marks the scripted gait",
          "[optimize][cli][sweep]") {
  const auto out = test::fresh_dir("biped_sweep_out_");
  const std::string problem_file = std::string(BIPED_CONFIG_DIR) + "/optimize.yaml";
  const test::CommandResult r = test::run_command(optimize(problem_file, out) + " --sweep 0.6:0.8:0.1");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Catch::Contains("[3/3] 0.80 m/s"));  // progress on stderr
  const Table sweep = read_csv(out / "sweep.csv");
  REQUIRE(sweep.rows.size() == 3);
  for (size_t i = 0; i < 3; ++i) {
    CHECK(sweep.at(i, "speed") == Approx(0.6 + 0.1 * static_cast<double>(i)));
    CHECK(sweep.at(i, "feasible") == 1);
    CHECK(sweep.at(i, "max_constraint_violation") < 1e-6);
  }
  CHECK(sweep.at(0, "warm_start") == 0);
  CHECK(sweep.at(1, "warm_start") == 1);
  CHECK(sweep.at(2, "warm_start") == 1);
  const auto summary = nlohmann::json::parse(std::ifstream(out / "sweep_summary.json"));
  CHECK(summary["fastest_feasible_speed"].get<double>() == Approx(0.8));

  // the warm-started 0.7 m/s step is the optimum a cold start finds (the bundled problem's speed)
  const auto cold_dir = test::fresh_dir("biped_sweep_cold_");
  REQUIRE(test::run_command(optimize(problem_file, cold_dir)).status == 0);
  const auto cold = nlohmann::json::parse(std::ifstream(cold_dir / "summary.json"));
  const auto warm = nlohmann::json::parse(std::ifstream(out / "speed_0.70" / "summary.json"));
  CHECK(warm["cost"].get<double>() == Approx(cold["cost"].get<double>()).epsilon(1e-5));
  CHECK(sweep.at(1, "cost") == Approx(warm["cost"].get<double>()).epsilon(1e-12));

  // the scripted gait's point: its cost from biped gait's own gait.csv (the coupled torques over step 0)
  const auto gait_dir = test::fresh_dir("biped_sweep_gait_");
  REQUIRE(test::run_command(std::string(BIPED_EXE) + " gait --params " + BIPED_ROBOT_FILE + " --gait " + BIPED_GAIT_FILE + " --out " +
                            gait_dir.string())
              .status == 0);
  const double cost = scripted_torque_squared(gait_dir);
  CHECK(summary["scripted_gait"]["cost"].get<double>() == Approx(cost).epsilon(1e-9));
  CHECK(summary["scripted_gait"]["cost"].get<double>() > 10 * sweep.at(2, "cost"));  // the optimum is far cheaper
  for (const auto* d : {&out, &cold_dir, &gait_dir}) std::filesystem::remove_all(*d);

  // bad ranges: exit 2 naming the option, nothing written
  for (const char* range : {"1:0.5:0.1", "0.1:100:0.001", "0.1:1", "a:1:0.1", "0:1:0.1"}) {
    const auto none = test::fresh_dir("biped_sweep_bad_");
    const test::CommandResult bad = test::run_command(optimize(problem_file, none) + " --sweep " + range);
    INFO(range << ": " << bad.err);
    CHECK(bad.status == 2);
    CHECK_THAT(bad.err, Catch::Contains("--sweep"));
    CHECK_FALSE(std::filesystem::exists(none));
  }
}

TEST_CASE("biped optimize --from-scripted starts at the scripted gait's point and ends below its cost, every constraint met",
          "[optimize][cli][scripted]") {
  // the scripted step's cost from biped gait's own gait.csv: the coupled torques squared over step 0
  const auto gait_dir = test::fresh_dir("biped_scripted_gait_");
  REQUIRE(test::run_command(std::string(BIPED_EXE) + " gait --params " + BIPED_ROBOT_FILE + " --gait " + BIPED_GAIT_FILE + " --out " +
                            gait_dir.string())
              .status == 0);
  const double scripted_cost = scripted_torque_squared(gait_dir);

  const std::string problem_file = std::string(BIPED_CONFIG_DIR) + "/optimize_scripted_point.yaml";
  const auto out = test::fresh_dir("biped_scripted_start_");
  const test::CommandResult r = test::run_command(optimize(problem_file, out) + " --from-scripted --gait " + BIPED_GAIT_FILE);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  CHECK(summary["start"] == "scripted gait");
  CHECK(summary["scripted_cost"].get<double>() == Approx(scripted_cost).epsilon(1e-9));
  CHECK(scripted_cost == Approx(9713).epsilon(1e-3));  // README and docs/optimize.md: the scripted step's 9713
  // README and docs/optimize.md: cost 0.012x the scripted step's at its own speed, step and double support
  CHECK(summary["cost_ratio_to_scripted"].get<double>() == Approx(0.012).epsilon(0.1));
  CHECK(summary["cost_ratio_to_scripted"].get<double>() == Approx(summary["cost"].get<double>() / scripted_cost).epsilon(1e-9));
  const biped::ProblemSpec p = biped::load_problem(problem_file);
  const StepIntegrals step = recheck_step(out, p);
  CHECK(step.double_support_rows == 8);
  CHECK(step.torque_squared == Approx(summary["cost"].get<double>()).epsilon(1e-9));

  // a problem at another speed cannot start there: exit 2 naming the key, nothing written
  const auto none = test::fresh_dir("biped_scripted_bad_");
  const test::CommandResult bad =
      test::run_command(optimize(std::string(BIPED_CONFIG_DIR) + "/optimize.yaml", none) + " --from-scripted --gait " + BIPED_GAIT_FILE);
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::Contains("optimize.yaml: speed is 0.7 m/s") && Catch::Contains("scripted gait"));
  CHECK_FALSE(std::filesystem::exists(none));
  for (const auto* d : {&gait_dir, &out}) std::filesystem::remove_all(*d);
}

namespace {
// The paper's ZMP reference as gait.yaml asks for it (section 4; written out here, not taken from
// the runtime): a minimum-jerk passage from the rear sole's front margin to the front sole's
// rear one in double support, then heel to toe by single_support_travel in single support.
double paper_reference(double t, double step_length, double step_period, double double_support_time, double travel) {
  const auto min_jerk = [](double s) { return s * s * s * (10 - 15 * s + 6 * s * s); };
  const double half = travel / 2;
  if (t < double_support_time) return -step_length + half + (step_length - 2 * half) * min_jerk(t / double_support_time);
  return -half + travel * min_jerk((t - double_support_time) / (step_period - double_support_time));
}
}  // namespace

TEST_CASE("biped optimize with paper_constraints keeps the scripted gait's straight knee, alpha and ZMP reference, below its cost",
          "[optimize][cli][scripted]") {
  const auto gait_dir = test::fresh_dir("biped_paper_gait_");
  REQUIRE(test::run_command(std::string(BIPED_EXE) + " gait --params " + BIPED_ROBOT_FILE + " --gait " + BIPED_GAIT_FILE + " --out " +
                            gait_dir.string())
              .status == 0);
  const std::string problem_file = std::string(BIPED_CONFIG_DIR) + "/optimize_paper.yaml";
  const auto out = test::fresh_dir("biped_paper_point_");
  const test::CommandResult r = test::run_command(optimize(problem_file, out) + " --from-scripted --gait " + BIPED_GAIT_FILE);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const biped::ProblemSpec p = biped::load_problem(problem_file);
  REQUIRE(p.paper.on);
  recheck_step(out, p);  // and every constraint of the problem itself

  const biped::ParameterSet robot = biped::load_parameters(BIPED_ROBOT_FILE);
  const double R = robot.values.at("R"), beta = robot.values.at("beta"), alpha = 14 * std::numbers::pi / 180;  // gait.yaml's alpha_deg
  const Table t = read_csv(out / "gait.csv"), scripted = read_csv(gait_dir / "gait.csv");
  const double period = p.step_period(), double_support_time = 0.2 * period;
  size_t lift_off = 0;
  while (t.at(lift_off, "phase") == 1.0) ++lift_off;
  CHECK(static_cast<int>(lift_off) == p.double_support_intervals());
  for (size_t i = 0; i < t.rows.size(); ++i) {
    INFO("row " << i);
    const double time = t.at(i, "time");
    CHECK(beta + t.at(i, "q_d1L") / R - t.at(i, "q_th2L") == Approx(0).margin(1e-6));  // the stance knee straight
    CHECK(t.at(i, "qd_d1L") / R - t.at(i, "qd_th2L") == Approx(0).margin(1e-6));
    const double reference = paper_reference(time, p.step_length, period, double_support_time, 0.10);
    CHECK(t.at(i, "x_zmp") == Approx(reference).margin(1e-6));  // x_zmp re-derived from the model by recheck_step
    CHECK(t.at(i, "zmp_reference") == Approx(reference).margin(1e-12));
    // the scripted gait's own reference at the same instant, where a node falls on a sample (every other one)
    const double sample = time / (scripted.at(1, "time") - scripted.at(0, "time"));
    if (std::abs(sample - std::round(sample)) < 1e-6 && i + 1 < t.rows.size())
      CHECK(scripted.at(static_cast<size_t>(std::lround(sample)), "zmp_reference") == Approx(reference).margin(1e-9));
  }
  CHECK(beta + t.at(lift_off, "q_d1R") / R - t.at(lift_off, "q_th2R") == Approx(alpha).margin(1e-6));  // the rear knee at lift-off

  const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  CHECK(summary["paper_constraints"] == true);
  CHECK(summary["scripted_cost"].get<double>() == Approx(scripted_torque_squared(gait_dir)).epsilon(1e-9));
  // README and docs/optimize.md: 0.122x (the scripted gait is one feasible point of this problem)
  CHECK(summary["cost_ratio_to_scripted"].get<double>() == Approx(0.122).epsilon(0.05));

  // another alpha than the scripted gait's cannot start from it: exit 2 naming the key, nothing written
  const auto other = problem_with(problem_file, "alpha_deg", "10", "paper_alpha");
  const auto none = test::fresh_dir("biped_paper_bad_");
  const test::CommandResult bad = test::run_command(optimize(other.string(), none) + " --from-scripted --gait " + BIPED_GAIT_FILE);
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::Contains("alpha_deg is 10 deg") && Catch::Contains("scripted gait"));
  CHECK_FALSE(std::filesystem::exists(none));
  std::filesystem::remove(other);
  for (const auto* d : {&gait_dir, &out}) std::filesystem::remove_all(*d);
}

// The scripted gait's state at `time` (linear between its 1 ms samples), step 0.
biped::Q scripted_at(const Table& scripted, double time, const std::string& prefix) {
  const double dt = scripted.at(1, "time") - scripted.at(0, "time");
  const size_t i = std::min(static_cast<size_t>(time / dt), scripted.rows.size() - 2);
  const double w = (time - scripted.at(i, "time")) / dt;
  return (1 - w) * scripted.vector(i, prefix) + w * scripted.vector(i + 1, prefix);
}

TEST_CASE("biped optimize with paper_lower_body finds biped gait's torso from the ZMP reference: the scripted motion again",
          "[optimize][cli][scripted]") {
  const auto gait_dir = test::fresh_dir("biped_paper_motion_gait_");
  REQUIRE(test::run_command(std::string(BIPED_EXE) + " gait --params " + BIPED_ROBOT_FILE + " --gait " + BIPED_GAIT_FILE + " --out " +
                            gait_dir.string())
              .status == 0);
  const std::string problem_file = std::string(BIPED_CONFIG_DIR) + "/optimize_paper_motion.yaml";
  const auto out = test::fresh_dir("biped_paper_motion_");
  const test::CommandResult r = test::run_command(optimize(problem_file, out) + " --gait " + BIPED_GAIT_FILE);  // a cold start
  INFO(r.err);
  REQUIRE(r.status == 0);
  const biped::ProblemSpec p = biped::load_problem(problem_file);
  REQUIRE(p.paper.lower_body);
  recheck_step(out, p);
  // Every node against the scripted gait at its instant: the lower body is held at most nodes, but
  // the torso is the optimiser's, from the ZMP rows, where biped gait solves the paper's periodic
  // torso problem (torso_balance.hpp); the last node, the touch-down, is the next step's first.
  const Table t = read_csv(out / "gait.csv"), scripted = read_csv(gait_dir / "gait.csv");
  biped::Q worst = biped::Q::Zero();
  double zmp_worst = 0;
  for (size_t i = 0; i + 1 < t.rows.size(); ++i) {
    INFO("row " << i << ", t = " << t.at(i, "time"));
    const biped::Q q = t.vector(i, "q_"), s = scripted_at(scripted, t.at(i, "time"), "q_");
    for (int j : {biped::d1L, biped::d1R}) CHECK(q(j) == Approx(s(j)).margin(5e-4));                // m
    for (int j : {biped::th2L, biped::th3, biped::th2R}) CHECK(q(j) == Approx(s(j)).margin(5e-3));  // rad
    worst = worst.cwiseMax((q - s).cwiseAbs());
    const double dt = scripted.at(1, "time") - scripted.at(0, "time");
    const size_t k = std::min(static_cast<size_t>(t.at(i, "time") / dt), scripted.rows.size() - 2);
    const double w = (t.at(i, "time") - scripted.at(k, "time")) / dt;
    zmp_worst = std::max(zmp_worst, std::abs(t.at(i, "x_zmp") - ((1 - w) * scripted.at(k, "x_zmp") + w * scripted.at(k + 1, "x_zmp"))));
  }
  // docs/optimize.md and the README: th3 within 1.8 mrad of the scripted torso (a band with a floor:
  // the torso was not copied), th2L 0.51 mrad, th2R 1.5 mrad, the rolls 0.05 mm, the ZMP 1 um
  CHECK(worst(biped::th3) == Approx(1.8e-3).epsilon(0.1));
  CHECK(worst(biped::th2L) == Approx(0.51e-3).epsilon(0.1));
  CHECK(worst(biped::th2R) == Approx(1.5e-3).epsilon(0.1));
  CHECK(std::max(worst(biped::d1L), worst(biped::d1R)) == Approx(0.05e-3).epsilon(0.1));
  CHECK(zmp_worst < 1e-6);
  const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  CHECK(summary["cost_ratio_to_scripted"].get<double>() == Approx(0.851).epsilon(0.02));  // README: 0.851x
  CHECK(std::abs(summary["iterations"].get<int>() - 17) <= 4);                            // README: 17 iterations

  // the scripted lower body is of one speed: not in a sweep (exit 2, nothing written)
  const auto none = test::fresh_dir("biped_paper_motion_sweep_");
  const test::CommandResult sweep = test::run_command(optimize(problem_file, none) + " --sweep 0.1:0.2:0.1");
  CHECK(sweep.status == 2);
  CHECK_THAT(sweep.err, Catch::Contains("paper_lower_body") && Catch::Contains("--sweep"));
  CHECK_FALSE(std::filesystem::exists(none));
  for (const auto* d : {&gait_dir, &out}) std::filesystem::remove_all(*d);
}

TEST_CASE("the problem file's paper_constraints: true or false, with double support, alpha_deg and zmp_reference only with it",
          "[optimize]") {
  std::ifstream in(std::string(BIPED_CONFIG_DIR) + "/optimize.yaml");
  const std::string bundled((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto parse = [&](const std::string& extra) { return biped::parse_problem(bundled + extra, "p.yaml"); };
  const biped::ProblemSpec p =
      parse("double_support_fraction: 0.2\npaper_constraints: true\nzmp_reference: {shape: linear, single_support_travel: 0.08}\n");
  CHECK(p.paper.on);
  CHECK(p.paper.alpha == Approx(14 * std::numbers::pi / 180));  // the paper's, by default
  CHECK(p.paper.zmp_shape == biped::ZmpShape::linear);
  CHECK(p.paper.zmp_single_support_travel == 0.08);
  CHECK_FALSE(parse("").paper.on);
  CHECK_THROWS_WITH(parse("paper_constraints: yes please\n"), Catch::Contains("paper_constraints") && Catch::Contains("true or false"));
  CHECK_THROWS_WITH(parse("paper_constraints: true\n"), Catch::Contains("paper_constraints") && Catch::Contains("needs double support"));
  CHECK_THROWS_WITH(parse("alpha_deg: 14\n"), Catch::Contains("alpha_deg") && Catch::Contains("only with paper_constraints: true"));
  CHECK_FALSE(p.paper.lower_body);
  CHECK(parse("double_support_fraction: 0.2\npaper_constraints: true\npaper_lower_body: true\n").paper.lower_body);
  CHECK_THROWS_WITH(parse("paper_lower_body: true\n"),
                    Catch::Contains("paper_lower_body") && Catch::Contains("only with paper_constraints: true"));
  CHECK_THROWS_WITH(parse("double_support_fraction: 0.2\npaper_constraints: true\npaper_lower_body: 1\n"),
                    Catch::Contains("paper_lower_body") && Catch::Contains("true or false"));
  CHECK_THROWS_WITH(parse("double_support_fraction: 0.2\npaper_constraints: true\nalpha_deg: 95\n"),
                    Catch::Contains("alpha_deg") && Catch::Contains("between 0 and 90"));
  CHECK_THROWS_WITH(parse("double_support_fraction: 0.2\npaper_constraints: true\nzmp_reference: {single_support_travel: 0.3}\n"),
                    Catch::Contains("zmp_reference.single_support_travel") && Catch::Contains("shorter than the sole"));
}
