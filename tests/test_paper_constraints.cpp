// paper_constraints (optimize/paper_constraints.hpp): the rows' Jacobian against central
// differences of their values; where the NLP places the rows among the others (the whole NLP's
// Jacobian with them against central differences: test_nlp_jacobian.cpp); the reference
// continuous from one step to the next.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "biped/io/parameter_file.hpp"
#include "biped/io/problem_file.hpp"
#include "biped/optimize/gait_nlp.hpp"
#include "biped/optimize/initial_guess.hpp"

namespace {

using Variables = Eigen::Matrix<double, biped::Transcription::kNodeVariables, 1>;

biped::NodeState state_of(const Variables& v) { return {v.head<5>(), v.segment<5>(5), v.segment<5>(10)}; }

struct Fixture {
  biped::StanceModel model = biped::stance_model_of(biped::load_parameters(BIPED_ROBOT_FILE));
  biped::ProblemSpec problem = biped::load_problem(std::string(BIPED_CONFIG_DIR) + "/optimize_paper.yaml");
};

}  // namespace

TEST_CASE("the paper's rows and their Jacobian: central differences of the values", "[optimize][paper]") {
  const Fixture f;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-0.5, 0.5), rate(-3, 3), acceleration(-20, 20), where(-0.1, 0.1);
  for (int trial = 0; trial < 20; ++trial) {
    Variables v;
    for (int i = 0; i < 5; ++i) v(i) = angle(rng), v(5 + i) = rate(rng), v(10 + i) = acceleration(rng);
    v(0) *= f.model.R, v(3) *= f.model.R;
    const double reference = where(rng);
    const biped::PaperRows rows = biped::paper_rows(f.model, state_of(v), reference);
    Eigen::Matrix<double, biped::kPaperRows, biped::Transcription::kNodeVariables> by_differences;
    for (int j = 0; j < v.size(); ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(v(j)));
      Variables up = v, down = v;
      up(j) += h, down(j) -= h;
      by_differences.col(j) =
          (biped::paper_rows(f.model, state_of(up), reference).value - biped::paper_rows(f.model, state_of(down), reference).value) /
          (2 * h);
    }
    INFO("trial " << trial);
    CHECK((rows.jacobian - by_differences).norm() <= 1e-6 * (1 + rows.jacobian.norm()));
    // the ZMP row is zero exactly where the whole reaction's centre of pressure is the reference
    const double cop = biped::stance_cop_x(f.model, state_of(v));
    CHECK(biped::paper_rows(f.model, state_of(v), cop).value(biped::zmp_on_reference) == Approx(0).margin(1e-9 * (1 + std::abs(cop))));
  }
}

TEST_CASE(
    "the NLP with paper_constraints: the paper's rows after the nodes' own, a ZMP row per node but the last, the knee's rate at both ends",
    "[optimize][paper]") {
  const Fixture f;
  const biped::Transcription t(f.problem);
  biped::GaitNlp nlp(f.model, f.problem, {biped::initial_guess(f.model, f.problem, t), {}, {}, {}});
  Ipopt::Index n = 0, m = 0, nnz = 0, nnz_h = 0;
  Ipopt::TNLP::IndexStyleEnum style{};
  REQUIRE(nlp.get_nlp_info(n, m, nnz, nnz_h, style));
  CHECK(m == nlp.layout().total);
  CHECK(nlp.layout().total - nlp.layout().paper_row(0) == t.nodes() - 1 + 2);
  CHECK_THAT(nlp.layout().describe(nlp.layout().paper_row(0)), Catch::Contains("ZMP reference at node 0"));
  CHECK_THAT(nlp.layout().describe(m - 1),
             Catch::Contains("stance knee flexion rate") && Catch::Contains("node " + std::to_string(t.intervals())));
}

TEST_CASE("the paper's ZMP reference passes on to the next step without a jump", "[optimize][paper]") {
  const Fixture f;
  const biped::Transcription t(f.problem);
  // the step's end in its frame is the next step's start, one step length behind in the next frame
  CHECK(biped::paper_zmp_reference(f.problem, t, t.intervals()) - f.problem.step_length ==
        Approx(biped::paper_zmp_reference(f.problem, t, 0)).margin(1e-12));
  CHECK(biped::paper_zmp_reference(f.problem, t, t.lift_off()) == Approx(-0.05).margin(1e-12));  // the front sole's rear margin
}
