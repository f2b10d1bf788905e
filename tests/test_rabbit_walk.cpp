// The generic core's walker on RABBIT (generator/models/rabbit.yaml, runtime/config/rabbit.yaml):
// the NLP's exact Jacobian and gradient against central differences, then `biped optimize
// --robot rabbit` as a program, its gait.csv re-checked by routes that share no code with the
// generator or the optimiser: RABBIT's kinematics, energy and centre of mass written out here by
// hand from the robot's numbers (Chevallereau et al. 2003, FROST's URDF), so that
//   - at every node the motors' power u . q'_motors equals dE/dt (E = T + P by hand): the
//     torques are the motion's, and the point foot's ankle carries none;
//   - the floor's force is the whole robot's m (a_com + g) (centre of mass by hand);
//   - the step is periodic with the legs swapped (the swap typed here by name), the swing foot
//     lands at the step length with zero velocity, clears 0.1 m at mid-step;
//   - |u| <= 100 N m and the force inside the friction cone (0.6).
// Bad input exits 2 with no gait written.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "biped/walker/walk_nlp.hpp"
#include "biped/walker/walk_optimizer.hpp"
#include "bipedgen/rabbit/models.hpp"
#include "figure_check.hpp"
#include "run_command.hpp"

namespace {

using View = bipedgen::rabbit::single_support::Traits;
using Vector5 = Eigen::Matrix<double, 5, 1>;

const std::string kParams = std::string(BIPED_CONFIG_DIR) + "/rabbit.yaml";
const std::string kProblem = std::string(BIPED_CONFIG_DIR) + "/rabbit_walk.yaml";

// RABBIT by hand: q = (torso from the vertical, stance hip, stance knee, swing hip, swing knee),
// hips relative to the torso, knees to their femur; links point up from foot to knee to hip.
struct Rabbit {
  double m_torso = 12, I_torso = 1.33, c_torso = 0.24;
  double m_femur = 6.8, I_femur = 0.47, l_femur = 0.4, c_femur = 0.11;
  double m_tibia = 3.2, I_tibia = 0.20, l_tibia = 0.4, c_tibia = 0.24, g = 9.81;

  static Eigen::Vector2d up(double a) { return {std::sin(a), std::cos(a)}; }
  struct Pose {
    std::array<Eigen::Vector2d, 5> com;
    std::array<double, 5> angle, mass, inertia;
    Eigen::Vector2d swing_foot;
  };
  [[nodiscard]] Pose pose(const Vector5& q) const {
    const double torso = q(0), femur_st = q(0) + q(1), tibia_st = femur_st + q(2), femur_sw = q(0) + q(3), tibia_sw = femur_sw + q(4);
    const Eigen::Vector2d knee_st = l_tibia * up(tibia_st), hip = knee_st + l_femur * up(femur_st);
    const Eigen::Vector2d knee_sw = hip - l_femur * up(femur_sw);
    Pose p;
    p.com = {knee_st - c_tibia * up(tibia_st), hip - c_femur * up(femur_st), hip + c_torso * up(torso), hip - c_femur * up(femur_sw),
             knee_sw - c_tibia * up(tibia_sw)};
    p.angle = {tibia_st, femur_st, torso, femur_sw, tibia_sw};
    p.mass = {m_tibia, m_femur, m_torso, m_femur, m_tibia};
    p.inertia = {I_tibia, I_femur, I_torso, I_femur, I_tibia};
    p.swing_foot = knee_sw - l_tibia * up(tibia_sw);
    return p;
  }
  // Each body's COM velocity and angular rate by central differences along q'.
  [[nodiscard]] double energy(const Vector5& q, const Vector5& qd) const {
    constexpr double e = 1e-6;
    const Pose p = pose(q), plus = pose(q + e * qd), minus = pose(q - e * qd);
    double E = 0;
    for (size_t b = 0; b < 5; ++b) {
      const Eigen::Vector2d v = (plus.com[b] - minus.com[b]) / (2 * e);
      const double w = (plus.angle[b] - minus.angle[b]) / (2 * e);
      E += 0.5 * p.mass[b] * v.squaredNorm() + 0.5 * p.inertia[b] * w * w + p.mass[b] * g * p.com[b](1);
    }
    return E;
  }
  [[nodiscard]] Eigen::Vector2d com(const Vector5& q) const {
    const Pose p = pose(q);
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    double m = 0;
    for (size_t b = 0; b < 5; ++b) c += p.mass[b] * p.com[b], m += p.mass[b];
    return c / m;
  }
  [[nodiscard]] double total_mass() const { return m_torso + 2 * m_femur + 2 * m_tibia; }
};

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  [[nodiscard]] double at(size_t row, const std::string& column) const {
    for (size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == column) return rows.at(row).at(c);
    FAIL("no column " << column);
    return 0;
  }
  [[nodiscard]] Vector5 vector(size_t row, const std::string& suffix) const {
    static const std::array<std::string, 5> names = {"th_torso", "hip_st", "knee_st", "hip_sw", "knee_sw"};
    Vector5 v;
    for (int i = 0; i < 5; ++i) v(i) = at(row, names[static_cast<size_t>(i)] + suffix);
    return v;
  }
};

Table read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  Table t;
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) t.columns.push_back(c);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<double> values;
    for (std::string c; std::getline(row, c, ',');) values.push_back(std::stod(c));
    t.rows.push_back(values);
  }
  return t;
}

std::string optimize(const std::string& extra, const std::filesystem::path& out) {
  return std::string(BIPED_EXE) + " optimize --robot rabbit" + extra + " --out " + out.string();
}

}  // namespace

TEST_CASE("RABBIT's walk NLP: exact Jacobian and gradient equal central differences", "[walker]") {
  const biped::Robot<View> robot = biped::load_robot<View>(kParams);
  std::vector<std::string> names(View::coordinate_names, View::coordinate_names + View::dof);
  biped::WalkProblem problem = biped::load_walk_problem(kProblem, names);
  problem.intervals = 6;  // a small problem: every column differenced
  biped::WalkNlp<View> nlp(robot, problem, {});
  std::vector<double> x = biped::walk_guess(robot, problem, nlp);
  for (size_t i = 0; i < x.size(); ++i) x[i] += 0.05 * std::sin(1.7 * static_cast<double>(i));  // off the guess's symmetries
  Ipopt::Index n = 0, m = 0, nnz = 0, nnz_h = 0;
  Ipopt::TNLP::IndexStyleEnum style{};
  nlp.get_nlp_info(n, m, nnz, nnz_h, style);
  std::vector<Ipopt::Index> rows(static_cast<size_t>(nnz)), cols(rows.size());
  std::vector<double> values(rows.size());
  nlp.eval_jac_g(n, x.data(), true, m, nnz, rows.data(), cols.data(), nullptr);
  nlp.eval_jac_g(n, x.data(), true, m, nnz, nullptr, nullptr, values.data());
  Eigen::MatrixXd exact = Eigen::MatrixXd::Zero(m, n), differenced(m, n);
  for (size_t e = 0; e < values.size(); ++e) exact(rows[e], cols[e]) += values[e];
  std::vector<double> grad(static_cast<size_t>(n));
  nlp.eval_grad_f(n, x.data(), true, grad.data());
  double worst = 0, worst_gradient = 0;
  for (Ipopt::Index j = 0; j < n; ++j) {
    std::vector<double> up = x, down = x;
    const double h = 1e-6 * std::max(1.0, std::abs(x[static_cast<size_t>(j)]));
    up[static_cast<size_t>(j)] += h;
    down[static_cast<size_t>(j)] -= h;
    std::vector<double> gu(static_cast<size_t>(m)), gd(gu.size());
    nlp.constraints(up.data(), gu.data());
    nlp.constraints(down.data(), gd.data());
    for (Ipopt::Index r = 0; r < m; ++r) differenced(r, j) = (gu[static_cast<size_t>(r)] - gd[static_cast<size_t>(r)]) / (2 * h);
    const double df = (nlp.objective(up.data()) - nlp.objective(down.data())) / (2 * h);
    worst_gradient = std::max(worst_gradient, std::abs(df - grad[static_cast<size_t>(j)]) / std::max(1.0, std::abs(df)));
  }
  std::string worst_row;
  for (Ipopt::Index r = 0; r < m; ++r) {
    const double e = (exact.row(r) - differenced.row(r)).cwiseAbs().maxCoeff() / std::max(1.0, differenced.row(r).cwiseAbs().maxCoeff());
    if (e > worst) worst = e, worst_row = nlp.describe(r);
  }
  WARN("RABBIT walk NLP: worst relative Jacobian error " << worst << " (" << worst_row << "), gradient " << worst_gradient);
  CHECK(worst < 1e-6);
  CHECK(worst_gradient < 1e-6);
  // a structural entry for every non-zero the differences see
  CHECK(((exact.array() == 0) && (differenced.array().abs() > 1e-6)).count() == 0);
}

TEST_CASE("biped optimize --robot rabbit: a periodic walk at 0.75 m/s, checked by hand-written mechanics", "[walker]") {
  const auto out = test::fresh_dir("bipedgen_rabbit_walk_");
  const test::CommandResult r = test::run_command(optimize("", out));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  CHECK(summary["robot"] == "rabbit");
  CHECK(summary["speed"].get<double>() == Approx(0.75));
  // the README's figures (docs/walker.md): cost 400 N^2 m^2 s, largest torque 78.5 N m, friction needed 0.508
  CHECK(summary["cost"].get<double>() == Approx(400.0).epsilon(0.05));
  CHECK(summary["torque_max"].get<double>() == Approx(78.5).epsilon(0.05));
  CHECK(summary["friction_needed"].get<double>() == Approx(0.508).epsilon(0.05));
  test::check_figures(out, {"walk_joints", "walk_torques", "walk_forces", "walk_swing_path"});
  const Table t = read_csv(out / "gait.csv");
  REQUIRE(t.rows.size() == 25);
  const Rabbit rabbit;
  const double weight = rabbit.total_mass() * rabbit.g;
  double worst_power = 0, worst_force = 0, power_scale = 0;
  for (size_t k = 0; k < t.rows.size(); ++k) {
    const Vector5 q = t.vector(k, ""), qd = t.vector(k, "_dot"), qdd = t.vector(k, "_ddot");
    // dE/dt along (q', q''): E's change along the node's tangent
    constexpr double e = 1e-5;
    const double dE = (rabbit.energy(q + e * qd, qd + e * qdd) - rabbit.energy(q - e * qd, qd - e * qdd)) / (2 * e);
    const double power =
        t.at(k, "u_hip_st") * qd(1) + t.at(k, "u_knee_st") * qd(2) + t.at(k, "u_hip_sw") * qd(3) + t.at(k, "u_knee_sw") * qd(4);
    worst_power = std::max(worst_power, std::abs(power - dE));
    power_scale = std::max(power_scale, std::abs(power));
    // the centre of mass's acceleration: J q'' + q'^T (d2 com) q', by differences along q' and q''
    const Eigen::Vector2d a = (rabbit.com(q + e * qd) - 2 * rabbit.com(q) + rabbit.com(q - e * qd)) / (e * e) +
                              (rabbit.com(q + e * qdd) - rabbit.com(q - e * qdd)) / (2 * e);
    const Eigen::Vector2d force = rabbit.total_mass() * (a + Eigen::Vector2d(0, rabbit.g));
    worst_force = std::max({worst_force, std::abs(force(0) - t.at(k, "Fx")), std::abs(force(1) - t.at(k, "Fy"))});
    CHECK(t.at(k, "Fy") > 0);
    CHECK(std::abs(t.at(k, "Fx")) <= 0.6 * t.at(k, "Fy") + 1e-6);
    for (const char* u : {"u_hip_st", "u_knee_st", "u_hip_sw", "u_knee_sw"}) CHECK(std::abs(t.at(k, u)) <= 100 + 1e-6);
    CHECK(t.at(k, "knee_st") >= -1e-7);
    CHECK(t.at(k, "knee_sw") >= -1e-7);
    CHECK(rabbit.pose(q).swing_foot(1) >= -1e-7);
  }
  WARN("RABBIT walk: power balance worst " << worst_power << " W (largest power " << power_scale << " W), floor force worst " << worst_force
                                           << " N (weight " << weight << " N)");
  CHECK(worst_power < 1e-3 * std::max(1.0, power_scale));
  CHECK(worst_force < 1e-3 * weight);
  // the swing foot: at mid-step 0.1 m up, at the end down at the step length with zero velocity
  const size_t last = t.rows.size() - 1, mid = last / 2;
  CHECK(rabbit.pose(t.vector(mid, "")).swing_foot(1) >= 0.1 - 1e-6);
  const Vector5 qN = t.vector(last, ""), qdN = t.vector(last, "_dot");
  CHECK(rabbit.pose(qN).swing_foot(0) == Approx(0.4).margin(1e-6));
  CHECK(rabbit.pose(qN).swing_foot(1) == Approx(0).margin(1e-6));
  const Eigen::Vector2d foot_velocity = (rabbit.pose(qN + 1e-6 * qdN).swing_foot - rabbit.pose(qN - 1e-6 * qdN).swing_foot) / 2e-6;
  CHECK(foot_velocity.norm() < 1e-5);
  // periodic with the legs swapped: the torso kept, stance and swing hips and knees exchanged
  const Vector5 q0 = t.vector(0, ""), qd0 = t.vector(0, "_dot");
  const Eigen::Matrix<int, 5, 1> from(0, 3, 4, 1, 2);
  for (int i = 0; i < 5; ++i) {
    CHECK(q0(i) == Approx(qN(from(i))).margin(1e-6));
    CHECK(qd0(i) == Approx(qdN(from(i))).margin(1e-6));
  }
  std::filesystem::remove_all(out);
}

TEST_CASE("biped optimize --robot: bad input exits 2 naming the file and key, and writes no gait", "[walker]") {
  const auto out = test::fresh_dir("bipedgen_rabbit_bad_");
  std::filesystem::create_directories(out);
  const auto problem = out / "bad_problem.yaml";
  std::string text;
  {
    std::ifstream in(kProblem);
    std::stringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  const auto write = [&](const std::string& content) { std::ofstream(problem) << content; };
  struct Case {
    std::string options, expected;
  };
  std::vector<Case> cases = {{"", "--robot nobody: no such robot"}};
  const size_t at = text.find("  knee_sw:");
  REQUIRE(at != std::string::npos);
  write(text.substr(0, at) + "  ankle: 0.1\n" + text.substr(at));
  cases.push_back({" --problem " + problem.string(), "start_pose.ankle"});
  for (const Case& c : cases) {
    const auto dir = out / "run";
    const std::string robot = c.options.empty() ? " --robot nobody" : " --robot rabbit";
    const test::CommandResult r = test::run_command(std::string(BIPED_EXE) + " optimize" + robot + c.options + " --out " + dir.string());
    INFO(c.options << "\n" << r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(c.expected) != std::string::npos);
    CHECK(test::files_under(dir).empty());
  }
  std::filesystem::remove_all(out);
}
