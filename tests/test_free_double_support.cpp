// A free double-support fraction (the double-support time T_ds a variable of the NLP): the
// sparse constraint Jacobian's T_ds column and the objective's gradient against central
// differences, and the Hessian's T_ds row against central differences of the Lagrangian's exact
// gradient (objective gradient + J^T lambda) in T_ds; the intervals' timing itself.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <random>

#include "biped/io/parameter_file.hpp"
#include "biped/io/problem_file.hpp"
#include "biped/optimize/gait_nlp.hpp"
#include "biped/optimize/initial_guess.hpp"

namespace {

struct Fixture {
  biped::StanceModel model = biped::stance_model_of(biped::load_parameters(BIPED_ROBOT_FILE));
  biped::ProblemSpec problem = [] {
    std::ifstream in(std::string(BIPED_CONFIG_DIR) + "/optimize.yaml");
    const std::string bundled((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return biped::parse_problem(bundled + "double_support_fraction: {min: 0.1, max: 0.3}\n", "free.yaml");
  }();
};

// A point off the guess's symmetries, T_ds away from its middle.
std::vector<double> perturbed_guess(const Fixture& f, const biped::Transcription& t) {
  std::vector<double> x = biped::initial_guess(f.model, f.problem, t);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> noise(-0.02, 0.02);
  for (double& xi : x) xi += noise(rng) * (1 + std::abs(xi));
  x[static_cast<size_t>(t.double_support_time())] = 0.17 * f.problem.step_period();
  return x;
}

// obj_factor * grad f + J^T lambda at x.
std::vector<double> lagrangian_gradient(biped::GaitNlp& nlp, const std::vector<double>& x, double obj_factor,
                                        const std::vector<double>& lambda) {
  Ipopt::Index n = 0, m = 0, nnz = 0, nnz_h = 0;
  Ipopt::TNLP::IndexStyleEnum style{};
  nlp.get_nlp_info(n, m, nnz, nnz_h, style);
  std::vector<double> g(static_cast<size_t>(n));
  nlp.eval_grad_f(n, x.data(), true, g.data());
  for (double& gi : g) gi *= obj_factor;
  std::vector<Ipopt::Index> rows(static_cast<size_t>(nnz)), cols(rows.size());
  std::vector<double> values(rows.size());
  nlp.eval_jac_g(n, x.data(), true, m, nnz, rows.data(), cols.data(), nullptr);
  nlp.eval_jac_g(n, x.data(), true, m, nnz, nullptr, nullptr, values.data());
  for (size_t e = 0; e < rows.size(); ++e) g[static_cast<size_t>(cols[e])] += values[e] * lambda[static_cast<size_t>(rows[e])];
  return g;
}

}  // namespace

TEST_CASE("a free double-support time spaces the nodes: D intervals of T_ds / D, the rest of the step evenly", "[optimize][free_ds]") {
  const Fixture f;
  REQUIRE(f.problem.double_support_free());
  const biped::Transcription t(f.problem);
  CHECK(t.lift_off() == 8);  // the middle of the bounds, 0.2 of 40 intervals
  std::vector<double> x(static_cast<size_t>(t.variables()), 0.0);
  const double T = f.problem.step_period(), t_ds = 0.13 * T;
  x[static_cast<size_t>(t.double_support_time())] = t_ds;
  const biped::StepTiming timing = t.timing(x.data());
  CHECK(timing.time(t.lift_off()) == Approx(t_ds));
  CHECK(timing.time(t.intervals()) == Approx(T));
  double total = 0;
  for (int k = 0; k < t.nodes(); ++k) total += timing.weight(k);
  CHECK(total == Approx(T));             // the weights integrate 1 over the step
  for (int k = 0; k < t.nodes(); ++k) {  // and their derivatives are those of the spacing
    std::vector<double> up = x, down = x;
    up[static_cast<size_t>(t.double_support_time())] += 1e-6;
    down[static_cast<size_t>(t.double_support_time())] -= 1e-6;
    CHECK(timing.weight_derivative(k) == Approx((t.timing(up.data()).weight(k) - t.timing(down.data()).weight(k)) / 2e-6).margin(1e-9));
  }
}

TEST_CASE("with a free double-support time the NLP's Jacobian, gradient and Hessian row of T_ds equal central differences",
          "[optimize][free_ds]") {
  const Fixture f;
  const biped::Transcription t(f.problem);
  const std::vector<double> x = perturbed_guess(f, t);
  biped::GaitNlp nlp(f.model, f.problem, {x, {}, {}, {}});
  Ipopt::Index n = 0, m = 0, nnz = 0, nnz_h = 0;
  Ipopt::TNLP::IndexStyleEnum style{};
  REQUIRE(nlp.get_nlp_info(n, m, nnz, nnz_h, style));
  REQUIRE(n == t.double_support_time() + 1);
  const int time = t.double_support_time();
  // the constraints are quadratic in T_ds, the objective linear, the Lagrangian's gradient so too: central
  // differences are exact for them but for rounding, which a large step keeps small
  const double step = 1e-3 * x[static_cast<size_t>(time)];
  std::vector<double> up = x, down = x;
  up[static_cast<size_t>(time)] += step;
  down[static_cast<size_t>(time)] -= step;

  // the constraints' column of T_ds
  std::vector<Ipopt::Index> rows(static_cast<size_t>(nnz)), cols(rows.size());
  std::vector<double> values(rows.size());
  REQUIRE(nlp.eval_jac_g(n, x.data(), true, m, nnz, rows.data(), cols.data(), nullptr));
  REQUIRE(nlp.eval_jac_g(n, x.data(), true, m, nnz, nullptr, nullptr, values.data()));
  Eigen::VectorXd analytic = Eigen::VectorXd::Zero(m);
  for (size_t e = 0; e < rows.size(); ++e)
    if (cols[e] == time) analytic(rows[e]) += values[e];
  std::vector<double> g_up(static_cast<size_t>(m)), g_down(g_up.size());
  nlp.constraints(up.data(), g_up.data());
  nlp.constraints(down.data(), g_down.data());
  for (Ipopt::Index r = 0; r < m; ++r) {
    INFO(nlp.layout().describe(r));
    CHECK(analytic(r) == Approx((g_up[static_cast<size_t>(r)] - g_down[static_cast<size_t>(r)]) / (2 * step)).margin(1e-6));
  }
  CHECK(analytic.head(nlp.layout().periodicity).cwiseAbs().maxCoeff() > 0);  // the collocation rows do depend on it

  // the objective's gradient in T_ds
  std::vector<double> grad(static_cast<size_t>(n));
  REQUIRE(nlp.eval_grad_f(n, x.data(), true, grad.data()));
  const double by_difference = (nlp.objective(up.data()) - nlp.objective(down.data())) / (2 * step);
  CHECK(grad[static_cast<size_t>(time)] == Approx(by_difference).epsilon(1e-6));
  CHECK(std::abs(by_difference) > 0);

  // the Hessian's row of T_ds: d/dT_ds of the Lagrangian's exact gradient, with some multipliers
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<double> lambda(static_cast<size_t>(m));
  for (double& l : lambda) l = unit(rng);
  const double obj_factor = 0.7;
  const std::vector<double> l_up = lagrangian_gradient(nlp, up, obj_factor, lambda),
                            l_down = lagrangian_gradient(nlp, down, obj_factor, lambda);
  std::vector<Ipopt::Index> h_rows(static_cast<size_t>(nnz_h)), h_cols(h_rows.size());
  std::vector<double> h_values(h_rows.size());
  REQUIRE(nlp.eval_h(n, x.data(), true, obj_factor, m, lambda.data(), true, nnz_h, h_rows.data(), h_cols.data(), nullptr));
  REQUIRE(nlp.eval_h(n, x.data(), true, obj_factor, m, lambda.data(), true, nnz_h, nullptr, nullptr, h_values.data()));
  Eigen::VectorXd row = Eigen::VectorXd::Zero(n);
  int entries = 0;
  for (size_t e = 0; e < h_rows.size(); ++e) {
    CHECK(h_rows[e] >= h_cols[e]);  // the lower triangle
    if (h_rows[e] == time) row(h_cols[e]) += h_values[e], ++entries;
  }
  CHECK(entries == t.nodes() * 15 + t.double_support_nodes() * 3 + 1);
  for (Ipopt::Index j = 0; j < n; ++j) {
    INFO("variable " << j);
    const double expected = (l_up[static_cast<size_t>(j)] - l_down[static_cast<size_t>(j)]) / (2 * step);
    CHECK(row(j) == Approx(expected).margin(1e-5 * (1 + std::abs(expected))));
  }
}

TEST_CASE("the problem file's free double_support_fraction is a mapping of min and max within 0.5 and not for the paper's constraints",
          "[optimize][free_ds]") {
  std::ifstream in(std::string(BIPED_CONFIG_DIR) + "/optimize.yaml");
  const std::string bundled((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto parse = [&](const std::string& extra) { return biped::parse_problem(bundled + extra, "p.yaml"); };
  const biped::ProblemSpec p = parse("double_support_fraction: {min: 0.1, max: 0.3}\n");
  CHECK(p.double_support_free());
  CHECK(p.double_support_min == 0.1);
  CHECK(p.double_support_max == 0.3);
  CHECK_FALSE(parse("double_support_fraction: 0.2\n").double_support_free());
  CHECK_THROWS_WITH(parse("double_support_fraction: {min: 0.3, max: 0.1}\n"),
                    Catch::Contains("double_support_fraction") && Catch::Contains("0 < min < max <= 0.5"));
  CHECK_THROWS_WITH(parse("double_support_fraction: {min: 0.1, max: 0.3, step: 2}\n"), Catch::Contains("step"));
  CHECK_THROWS_WITH(parse("double_support_fraction: {min: 0.1, max: 0.3}\npaper_constraints: true\n"),
                    Catch::Contains("paper_constraints") && Catch::Contains("fixed double_support_fraction"));
}
