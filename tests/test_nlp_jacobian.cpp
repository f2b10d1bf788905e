// The whole NLP's first derivatives, every constraint row and every column, against central
// differences, on the bundled problems and double support's variants: IPOPT's sparse constraint
// Jacobian (eval_jac_g's structure, then its values) against central differences of eval_g, with
// no non-zero of the differences outside the declared structure; the objective's gradient
// (eval_grad_f) against central differences of eval_f. At a start perturbed by a seeded random
// amount (off the guess's symmetries, where a term may vanish by accident), on 20 intervals: the
// rows' form does not depend on the count, the problems' own 40 or 80 only make it slower.
//
// Step and tolerance: Richardson's extrapolation of central differences at steps h and h / 2,
// (4 D(h / 2) - D(h)) / 3, errs by about h^4 |g^(5)| / 480 (truncation) plus 3 eps |g| / h
// (rounding); h = eps^(1/5), about 7e-4 in each variable's own unit, makes both of order
// eps^(4/5) = 3e-13 of the row's scale s_r = 1 + max(|g_r|, max_j |dg_r/dx_j| by differences).
// An entry passes within kTolerance = 1e-8 s_r: above the worst measured (docs/optimize.md: 7e-11
// for the constraints, 3e-10 for cost_of_transport's gradient, whose smoothed max bends on a 1 W
// scale), far below what a wrong sign, a missing term or a misplaced column costs.
#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <utility>

#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/io/problem_file.hpp"
#include "biped/optimize/gait_nlp.hpp"
#include "biped/optimize/initial_guess.hpp"
#include "biped/optimize/paper_lower_body.hpp"
#include "biped/optimize/scripted_start.hpp"
#include "biped/planning/generated_models.hpp"
#include "biped/planning/walk.hpp"

namespace {

const double kStep = std::pow(std::numeric_limits<double>::epsilon(), 0.2);  // in each variable's own unit
constexpr double kTolerance = 1e-8;                                          // of the row's (the objective's) scale
constexpr int kIntervals = 20;

const biped::ParameterSet& robot() {
  static const biped::ParameterSet r = biped::load_parameters(BIPED_ROBOT_FILE);
  return r;
}

// A bundled problem file with `extra` keys appended, on kIntervals intervals.
biped::ProblemSpec bundled(const std::string& file, const std::string& extra = "") {
  std::ifstream in(std::string(BIPED_CONFIG_DIR) + "/" + file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(!text.empty());
  biped::ProblemSpec p = biped::parse_problem(text + extra, file);
  p.nodes = kIntervals;
  return p;
}

// x_i + u (1 + |x_i|), u uniform in +-2 %, seeded.
std::vector<double> perturbed(std::vector<double> x, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-0.02, 0.02);
  for (double& xi : x) xi += noise(rng) * (1 + std::abs(xi));
  return x;
}

// What variable j of the NLP is, for messages, e.g. "qd_th2L at node 3".
std::string variable_name(const biped::Transcription& t, int j) {
  constexpr int kJointState = biped::Transcription::kNodeVariables, kDof = biped::Transcription::kDof;
  constexpr std::array<const char*, 3> part = {"q_", "qd_", "qdd_"}, force = {"Fx", "Fy", "M"};
  const auto& names = bipedgen::paper_biped::full_ss::kCoordinateNames;
  if (j < t.nodes() * kJointState)
    return part[static_cast<size_t>(j % kJointState / kDof)] + std::string(names[static_cast<size_t>(j % kDof)]) + " at node " +
           std::to_string(j / kJointState);
  if (t.free_double_support() && j == t.double_support_time()) return "the double-support time";
  const int f = j - t.nodes() * kJointState;
  return std::string("rear sole ") + force[static_cast<size_t>(f % 3)] + " at node " + std::to_string(f / 3);
}

// One NLP's first derivatives at x: by its own functions and by central differences.
struct Derivatives {
  Eigen::MatrixXd jacobian, jacobian_by_differences;  // m x n, dense
  Eigen::Array<bool, Eigen::Dynamic, Eigen::Dynamic> declared;
  Eigen::VectorXd row_scale;
  Eigen::VectorXd gradient, gradient_by_differences;
  double objective_scale = 0;
};

// The step of variable j in its own unit: the rolling racks' d = R theta (their q, q', q'') move
// by R per radian, everything else (angles, forces, time) by 1 of its SI unit.
double step_unit(const biped::Transcription& t, int j) {
  if (j >= t.nodes() * biped::Transcription::kNodeVariables) return 1;
  const int coordinate = j % biped::Transcription::kNodeVariables % biped::Transcription::kDof;
  return coordinate == biped::d1L || coordinate == biped::d1R ? robot().values.at("R") : 1;
}

// Central differences of the constraints and the objective along variable j, step h.
struct Slope {
  Eigen::VectorXd g;
  double f = 0;
};

Slope central(biped::GaitNlp& nlp, const std::vector<double>& x, Ipopt::Index j, double h) {
  const auto n = static_cast<Ipopt::Index>(x.size());
  const auto m = static_cast<Ipopt::Index>(nlp.layout().total);
  std::vector<double> xu = x, xd = x;
  xu[static_cast<size_t>(j)] += h;
  xd[static_cast<size_t>(j)] -= h;
  const double step = xu[static_cast<size_t>(j)] - xd[static_cast<size_t>(j)];  // the step as represented
  Eigen::VectorXd gu(m), gd(m);
  double fu = 0, fd = 0;
  REQUIRE(nlp.eval_g(n, xu.data(), true, m, gu.data()));
  REQUIRE(nlp.eval_g(n, xd.data(), true, m, gd.data()));
  REQUIRE(nlp.eval_f(n, xu.data(), true, fu));
  REQUIRE(nlp.eval_f(n, xd.data(), true, fd));
  return {(gu - gd) / step, (fu - fd) / step};
}

Derivatives derivatives(biped::GaitNlp& nlp, const std::vector<double>& x) {
  Ipopt::Index n = 0, m = 0, nnz = 0, nnz_h = 0;
  Ipopt::TNLP::IndexStyleEnum style{};
  REQUIRE(nlp.get_nlp_info(n, m, nnz, nnz_h, style));
  REQUIRE(style == Ipopt::TNLP::C_STYLE);
  REQUIRE(static_cast<Ipopt::Index>(x.size()) == n);
  std::vector<Ipopt::Index> rows(static_cast<size_t>(nnz)), cols(rows.size());
  std::vector<double> values(rows.size());
  REQUIRE(nlp.eval_jac_g(n, x.data(), true, m, nnz, rows.data(), cols.data(), nullptr));
  REQUIRE(nlp.eval_jac_g(n, x.data(), true, m, nnz, nullptr, nullptr, values.data()));
  Derivatives d;
  d.jacobian = Eigen::MatrixXd::Zero(m, n);
  d.declared = decltype(d.declared)::Constant(m, n, false);
  std::set<std::pair<int, int>> seen;
  int out_of_range = 0, repeated = 0;
  for (size_t e = 0; e < rows.size(); ++e) {
    if (rows[e] < 0 || rows[e] >= m || cols[e] < 0 || cols[e] >= n) {
      ++out_of_range;
      continue;
    }
    repeated += seen.insert({rows[e], cols[e]}).second ? 0 : 1;
    d.jacobian(rows[e], cols[e]) += values[e];
    d.declared(rows[e], cols[e]) = true;
  }
  REQUIRE(out_of_range == 0);
  CHECK(repeated == 0);  // each entry declared once
  std::vector<double> g(static_cast<size_t>(m));
  REQUIRE(nlp.eval_g(n, x.data(), true, m, g.data()));
  double f = 0;
  REQUIRE(nlp.eval_f(n, x.data(), true, f));
  d.gradient.resize(n);
  REQUIRE(nlp.eval_grad_f(n, x.data(), true, d.gradient.data()));
  d.jacobian_by_differences.resize(m, n);
  d.gradient_by_differences.resize(n);
  for (Ipopt::Index j = 0; j < n; ++j) {  // Richardson's extrapolation of central differences at h and h / 2
    const double h = kStep * step_unit(nlp.transcription(), j);
    const Slope wide = central(nlp, x, j, h), narrow = central(nlp, x, j, h / 2);
    d.jacobian_by_differences.col(j) = (4 * narrow.g - wide.g) / 3;
    d.gradient_by_differences(j) = (4 * narrow.f - wide.f) / 3;
  }
  d.row_scale =
      1 +
      Eigen::Map<const Eigen::VectorXd>(g.data(), m).cwiseAbs().cwiseMax(d.jacobian_by_differences.cwiseAbs().rowwise().maxCoeff()).array();
  d.objective_scale = 1 + std::max(std::abs(f), d.gradient_by_differences.cwiseAbs().maxCoeff());
  return d;
}

// The worst scaled differences: over the declared entries, over the others (which must be zero),
// and over the gradient; with where they are.
struct Worst {
  double entry = 0, outside = 0, gradient = 0;
  int entry_row = -1, entry_column = -1, outside_row = -1, outside_column = -1, gradient_column = -1;
};

Worst worst(const Derivatives& d) {
  Worst w;
  for (Eigen::Index r = 0; r < d.jacobian.rows(); ++r)
    for (Eigen::Index j = 0; j < d.jacobian.cols(); ++j) {
      const double e = std::abs(d.jacobian(r, j) - d.jacobian_by_differences(r, j)) / d.row_scale(r);
      if (d.declared(r, j) && e > w.entry) w.entry = e, w.entry_row = static_cast<int>(r), w.entry_column = static_cast<int>(j);
      if (!d.declared(r, j) && e > w.outside) w.outside = e, w.outside_row = static_cast<int>(r), w.outside_column = static_cast<int>(j);
    }
  for (Eigen::Index j = 0; j < d.gradient.size(); ++j) {
    const double e = std::abs(d.gradient(j) - d.gradient_by_differences(j)) / d.objective_scale;
    if (e > w.gradient) w.gradient = e, w.gradient_column = static_cast<int>(j);
  }
  return w;
}

// The NLP of `p` at x: every derivative within kTolerance, and the same check failing on copies
// broken by a small amount (an entry, the structure, the gradient), so it is not hollow.
void check_derivatives(const std::string& name, const biped::ProblemSpec& p, const std::vector<double>& x) {
  biped::GaitNlp nlp(biped::stance_model_of(robot()), p, {x, {}, {}, {}});
  const Derivatives d = derivatives(nlp, x);
  const Worst w = worst(d);
  const biped::Transcription& t = nlp.transcription();
  const auto where = [&](int row, int column) {
    return row < 0 ? std::string("-") : nlp.layout().describe(row) + " by " + variable_name(t, column);
  };
  // printed always (ctest -V): the figures docs/optimize.md quotes come from here
  WARN(name << ": " << d.jacobian.rows() << " rows x " << d.jacobian.cols() << " columns, " << d.declared.count()
            << " declared; worst scaled error: entry " << w.entry << " (" << where(w.entry_row, w.entry_column)
            << "), outside the structure " << w.outside << " (" << where(w.outside_row, w.outside_column) << "), gradient " << w.gradient
            << " (by " << (w.gradient_column < 0 ? std::string("-") : variable_name(t, w.gradient_column)) << ")");
  CHECK(w.entry < kTolerance);
  CHECK(w.outside < kTolerance);
  CHECK(w.gradient < kTolerance);

  // broken copies, each by 10 kTolerance of its scale: node 0's first row's largest entry off, the same
  // entry left out of the structure, the gradient's largest entry off
  const int row = nlp.layout().nodes;
  Eigen::Index largest = 0;
  d.jacobian_by_differences.row(row).cwiseAbs().maxCoeff(&largest);
  REQUIRE(d.declared(row, largest));
  Derivatives broken = d;
  broken.jacobian(row, largest) += 10 * kTolerance * d.row_scale(row);
  CHECK(worst(broken).entry > kTolerance);
  broken = d;
  broken.declared(row, largest) = false;
  broken.jacobian(row, largest) = 0;
  CHECK(worst(broken).outside > kTolerance);
  broken = d;
  d.gradient.cwiseAbs().maxCoeff(&largest);
  broken.gradient(largest) += 10 * kTolerance * d.objective_scale;
  CHECK(worst(broken).gradient > kTolerance);
}

void check_at_cold_guess(const std::string& name, const biped::ProblemSpec& p, unsigned seed) {
  const biped::Transcription t(p);
  check_derivatives(name, p, perturbed(biped::initial_guess(biped::stance_model_of(robot()), p, t), seed));
}

}  // namespace

TEST_CASE("the whole NLP's Jacobian and gradient equal central differences: optimize.yaml, each objective", "[optimize][nlp_jacobian]") {
  for (const auto& [objective, which] :
       {std::pair{"torque_squared", biped::Objective::torque_squared}, std::pair{"cost_of_transport", biped::Objective::cost_of_transport},
        std::pair{"zmp_margin", biped::Objective::zmp_margin}}) {
    biped::ProblemSpec p = bundled("optimize.yaml");
    p.objective = which;
    check_at_cold_guess(std::string("optimize.yaml, ") + objective, p, 11);
  }
}

TEST_CASE("the whole NLP's Jacobian and gradient equal central differences: double support, fixed and free", "[optimize][nlp_jacobian]") {
  check_at_cold_guess("optimize_scripted_point.yaml", bundled("optimize_scripted_point.yaml"), 12);
  biped::ProblemSpec fixed = bundled("optimize.yaml", "double_support_fraction: 0.2\n");
  fixed.objective = biped::Objective::zmp_margin;  // its double-support term too
  check_at_cold_guess("optimize.yaml, double support 0.2, zmp_margin", fixed, 13);
  biped::ProblemSpec free_fraction = bundled("optimize.yaml", "double_support_fraction: {min: 0.1, max: 0.3}\n");
  free_fraction.objective = biped::Objective::cost_of_transport;
  check_at_cold_guess("optimize.yaml, free double support, cost_of_transport", free_fraction, 14);
}

TEST_CASE("the whole NLP's Jacobian and gradient equal central differences: the paper's constraints", "[optimize][nlp_jacobian][paper]") {
  check_at_cold_guess("optimize_paper.yaml", bundled("optimize_paper.yaml"), 15);
  // paper_lower_body: its pins (bounds) from the scripted gait, and the point near the scripted start
  biped::ProblemSpec p = bundled("optimize_paper_motion.yaml");
  const biped::Walk scripted = biped::plan_walk(robot(), biped::load_gait(BIPED_GAIT_FILE));
  const biped::NlpPoint start = biped::scripted_start(scripted, p, biped::stance_model_of(robot()));
  p.pins = biped::paper_lower_body_pins(start, biped::Transcription(p));
  check_derivatives("optimize_paper_motion.yaml, near the scripted start", p, perturbed(start.x, 16));
}
