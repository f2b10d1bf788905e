#include "biped/walker/walk_optimizer.hpp"

#include <fmt/format.h>
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include <chrono>
#include <stdexcept>

#include "biped/optimize/ipopt_solve.hpp"

namespace biped {

IpoptRun run_ipopt(const Ipopt::SmartPtr<Ipopt::TNLP>& nlp, const std::string& log_file) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);  // nothing on stdout
  if (!log_file.empty()) {
    app->Options()->SetStringValue("output_file", log_file);
    app->Options()->SetIntegerValue("file_print_level", 5);
  }
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetIntegerValue("mumps_pivot_order", static_cast<int>(KktOrdering::amd));
  app->Options()->SetNumericValue("tol", 1e-6);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-7);
  app->Options()->SetIntegerValue("max_iter", 1000);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("IPOPT could not be initialised (its options)");
  const auto start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  IpoptRun run;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.status = static_cast<int>(status);
  run.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  if (IsValid(app->Statistics())) run.iterations = app->Statistics()->IterationCount();
  return run;
}

void throw_no_walk(const std::string& problem_file, const IpoptRun& run, const WalkSolution& at) {
  throw InfeasibleProblem(fmt::format(
      "{}: no feasible step found (IPOPT status {}, {} iterations, {:.2f} s); the constraint violated most: {}, by {:.4g}", problem_file,
      run.status, run.iterations, run.seconds, at.worst_constraint.empty() ? "none" : at.worst_constraint, at.worst_violation));
}

}  // namespace biped
