// The problem file parser of `biped optimize --problem`, and the NLP it sets up on the bundled
// robot as the command does (paper_lower_body's pins from the bundled scripted gait): the
// bounds, the cold-start guess, and the objective, its gradient, the constraints and their Jacobian there.
#include <vector>

#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/io/problem_file.hpp"
#include "biped/optimize/gait_nlp.hpp"
#include "biped/optimize/initial_guess.hpp"
#include "biped/optimize/paper_lower_body.hpp"
#include "biped/optimize/scripted_start.hpp"
#include "biped/planning/walk.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const biped::ParameterSet robot = biped::load_parameters(BIPEDGEN_ROBOT_FILE);
  static const biped::StanceModel model = biped::stance_model_of(robot);
  return fuzz::accept_or_reject(data, size, [](const std::string& text) {
    biped::ProblemSpec problem = biped::parse_problem(text, "optimize.yaml");
    const biped::Transcription t(problem);
    if (problem.paper.lower_body) {
      static const biped::Walk scripted = biped::plan_walk(robot, biped::load_gait(BIPED_GAIT_FILE));
      problem.pins = biped::paper_lower_body_pins(biped::scripted_start(scripted, problem, model), t);
    }
    const Ipopt::SmartPtr<biped::GaitNlp> nlp = new biped::GaitNlp(model, problem, {biped::initial_guess(model, problem, t), {}, {}, {}});
    Ipopt::Index n = 0, m = 0, nnz_jac = 0, nnz_h = 0;
    Ipopt::TNLP::IndexStyleEnum style{};
    nlp->get_nlp_info(n, m, nnz_jac, nnz_h, style);
    std::vector<double> x(static_cast<size_t>(n)), x_l(x.size()), x_u(x.size()), grad(x.size());
    std::vector<double> g(static_cast<size_t>(m)), g_l(g.size()), g_u(g.size()), jac(static_cast<size_t>(nnz_jac));
    std::vector<Ipopt::Index> rows(jac.size()), cols(jac.size());
    nlp->get_bounds_info(n, x_l.data(), x_u.data(), m, g_l.data(), g_u.data());
    nlp->get_starting_point(n, true, x.data(), false, nullptr, nullptr, m, false, nullptr);
    double f = 0;
    nlp->eval_f(n, x.data(), true, f);
    nlp->eval_grad_f(n, x.data(), false, grad.data());
    nlp->eval_g(n, x.data(), false, m, g.data());
    nlp->eval_jac_g(n, nullptr, false, m, nnz_jac, rows.data(), cols.data(), nullptr);
    nlp->eval_jac_g(n, x.data(), false, m, nnz_jac, nullptr, nullptr, jac.data());
  });
}
