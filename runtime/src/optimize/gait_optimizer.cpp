#include "biped/optimize/gait_optimizer.hpp"

#include <fmt/format.h>
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "biped/optimize/double_support_constraints.hpp"
#include "biped/optimize/gait_nlp.hpp"
#include "biped/optimize/initial_guess.hpp"
#include "biped/optimize/paper_constraints.hpp"

namespace biped {

namespace fs = bipedgen::paper_biped::full_ss;

namespace {

struct Violation {
  double amount = 0;
  int row = -1;
};

Violation worst_violation(const GaitNlp& nlp, const std::vector<double>& x) {
  const int m = nlp.layout().total;
  std::vector<double> g(static_cast<size_t>(m)), lo(g.size()), up(g.size());
  nlp.constraints(x.data(), g.data());
  nlp.constraint_bounds(lo.data(), up.data());
  Violation v;
  for (size_t r = 0; r < g.size(); ++r) {
    const double amount = std::max(lo[r] - g[r], g[r] - up[r]);
    if (amount > v.amount) v = {amount, static_cast<int>(r)};
  }
  return v;
}

// The least distance of a loaded sole's centre of pressure to its edges; a sole with less
// than a thousandth of the weight on it is not loaded (its centre of pressure is 0 / 0 at lift-off).
double sole_margin(double half_sole, double cop_x, double normal, double weight) {
  return normal > 1e-3 * weight ? half_sole - std::abs(cop_x) : std::numeric_limits<double>::infinity();
}

OptimisedGait measure(const StanceModel& model, const ProblemSpec& p, const GaitNlp& nlp) {
  OptimisedGait out;
  out.problem = p;
  const Transcription& t = nlp.transcription();
  const std::vector<double>& x = nlp.solution();
  out.cost = nlp.objective(x.data());
  out.cop_margin_min = std::numeric_limits<double>::infinity();
  out.lift_off = t.lift_off();
  const StepTiming timing = t.timing(x.data());
  out.double_support_time = timing.time(t.lift_off());
  double work = 0;
  for (int k = 0; k < t.nodes(); ++k) {
    const NodeState s = node_state(x.data(), k);
    const double cop = stance_cop_x(model, s);
    Q tau = fs::inverse_dynamics(model.k, s.q, s.qd, s.qdd);
    double front_share = 1, margin = p.sole_length / 2 - std::abs(cop);
    if (t.double_support(k)) {
      const Eigen::Vector3d rear(x[t.force(k, 0)], x[t.force(k, 1)], x[t.force(k, 2)]);
      const DoubleSupportValues v = double_support_values(model, {s, rear});
      tau = v.tau;
      front_share = v.front(1) / (v.front(1) + rear(1));
      margin = std::min(sole_margin(p.sole_length / 2, v.front(2) / v.front(1), v.front(1), model.weight),
                        sole_margin(p.sole_length / 2, rear(2) / rear(1), rear(1), model.weight));
      out.rear_force.push_back(rear);
    }
    out.time.push_back(timing.time(k));
    out.nodes.push_back(s);
    out.tau.push_back(tau);
    out.cop.push_back(cop);
    out.zmp_reference.push_back(p.paper.on ? paper_zmp_reference(p, t, k) : cop);
    out.front_share.push_back(front_share);
    out.swing_sole.push_back(fs::soleR_position(model.k, s.q));
    out.cop_margin_min = std::min(out.cop_margin_min, margin);
    for (int i = 0; i < Transcription::kDof; ++i) {
      out.torque_peak[static_cast<size_t>(i)] = std::max(out.torque_peak[static_cast<size_t>(i)], std::abs(tau(i)));
      work += timing.weight(k) * std::max(0.0, tau(i) * s.qd(i));
    }
  }
  out.cost_of_transport = work / (model.weight * p.step_length);
  out.max_constraint_violation = worst_violation(nlp, x).amount;
  return out;
}

}  // namespace

NlpPoint warm_start(const OptimisedGait& neighbour, const ProblemSpec& problem) {
  const ProblemSpec& before = neighbour.problem;
  if (before.nodes != problem.nodes || before.step_length != problem.step_length ||
      before.double_support_intervals() != problem.double_support_intervals() || neighbour.solution.x.empty())
    throw bipedgen::InternalError("warm_start: the neighbour has other nodes, another step length or another double support");
  const double r = problem.speed / before.speed;
  NlpPoint start = neighbour.solution;
  std::vector<double>& x = start.x;
  const Transcription t(problem);
  for (int k = 0; k < t.nodes(); ++k) {
    for (int i = 0; i < Transcription::kDof; ++i) {
      x[static_cast<size_t>(Transcription::qd(k, i))] *= r;
      x[static_cast<size_t>(Transcription::qdd(k, i))] *= r * r;
    }
  }
  if (t.free_double_support()) x[static_cast<size_t>(t.double_support_time())] /= r;  // the same share of a shorter step
  return start;
}

namespace {
OptimisedGait solve(const StanceModel& model, const ProblemSpec& problem, const std::string& log_file, const NlpPoint& start_point,
                    KktOrdering ordering) {
  const Transcription t(problem);
  if (!start_point.x.empty() && start_point.x.size() != static_cast<size_t>(t.variables()))
    throw bipedgen::InternalError("optimise_gait: the start has the wrong number of variables");
  Ipopt::SmartPtr<GaitNlp> nlp =
      new GaitNlp(model, problem, start_point.x.empty() ? NlpPoint{initial_guess(model, problem, t), {}, {}, {}} : start_point);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);  // nothing on stdout
  app->Options()->SetStringValue("output_file", log_file);
  app->Options()->SetIntegerValue("file_print_level", 5);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetIntegerValue("mumps_pivot_order", static_cast<int>(ordering));
  app->Options()->SetNumericValue("tol", 1e-6);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-7);
  app->Options()->SetIntegerValue("max_iter", 500);  // the feasible problems measured converge in at most 150
  app->Options()->SetStringValue("sb", "yes");       // no banner
  if (start_point.has_multipliers()) {               // a neighbour's solution: start near its barrier's end, not afresh
    app->Options()->SetStringValue("warm_start_init_point", "yes");
    app->Options()->SetNumericValue("warm_start_bound_push", 1e-6);
    app->Options()->SetNumericValue("warm_start_mult_bound_push", 1e-6);
    app->Options()->SetNumericValue("mu_init", 1e-4);
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("IPOPT could not be initialised (its options)");
  const auto start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (status != Ipopt::Solve_Succeeded && status != Ipopt::Solved_To_Acceptable_Level) {
    const Violation v = nlp->solution().empty() ? Violation{} : worst_violation(*nlp, nlp->solution());
    throw InfeasibleProblem(
        fmt::format("{}: no feasible step found (IPOPT status {}, after {:.2f} s); the constraint violated most: {}, by {:.4g}",
                    problem.file, static_cast<int>(status), seconds, v.row < 0 ? "none" : nlp->layout().describe(v.row), v.amount));
  }
  OptimisedGait out = measure(model, problem, *nlp);
  out.solve_time_s = seconds;
  out.iterations = app->Statistics()->IterationCount();
  out.solution = nlp->solution_point();
  return out;
}

// IPOPT's log for the least-effort step solved first: ipopt.log -> ipopt_least_effort.log (none without a log).
std::string least_effort_log(const std::string& log_file) {
  if (log_file.empty()) return "";
  std::filesystem::path p(log_file);
  return (p.parent_path() / (p.stem().string() + "_least_effort" + p.extension().string())).string();
}
}  // namespace

OptimisedGait optimise_gait(const ParameterSet& robot, const ProblemSpec& problem, const std::string& log_file, const NlpPoint& start_point,
                            KktOrdering ordering) {
  const StanceModel model = stance_model_of(robot);
  if (!start_point.x.empty() || problem.objective == Objective::torque_squared)
    return solve(model, problem, log_file, start_point, ordering);
  // Measured on the bundled problem: from the cold guess IPOPT does not converge on the cost of
  // transport in 500 iterations; from the least-effort step it does (135). So that step first,
  // for zmp_margin too (its torque term is small: the least-effort step is a good start).
  ProblemSpec effort = problem;
  effort.objective = Objective::torque_squared;
  const OptimisedGait first = solve(model, effort, least_effort_log(log_file), {}, ordering);
  OptimisedGait out = solve(model, problem, log_file, first.solution, ordering);
  out.solve_time_s += first.solve_time_s;
  out.iterations += first.iterations;
  return out;
}

}  // namespace biped
