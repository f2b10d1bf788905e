#pragma once
// `biped optimize --robot NAME` on a robot of the generic core: the step of walk_nlp.hpp solved
// by IPOPT from a guess built from the problem's start pose, and measured.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include <IpTNLP.hpp>

#include "biped/model/robot.hpp"
#include "biped/walker/walk_nlp.hpp"
#include "biped/walker/walk_solution.hpp"

namespace biped {

struct IpoptRun {
  int status = 0;  // Ipopt::ApplicationReturnStatus
  bool converged = false;
  int iterations = 0;
  double seconds = 0;
};
// IPOPT on nlp with the project's options, its log in log_file ("": none; nothing on stdout).
IpoptRun run_ipopt(const Ipopt::SmartPtr<Ipopt::TNLP>& nlp, const std::string& log_file);

// The guess: the start pose moved (least squares, Gauss-Newton) until the swing foot is on the
// floor a step length behind the stance foot, the step's end the state the leg swap turns into
// it (then the swing foot is a step length ahead), and every node on the straight line between
// them at constant rates.
template <class View>
std::vector<double> walk_guess(const Robot<View>& r, const WalkProblem& problem, const WalkNlp<View>& nlp) {
  using Vector = typename View::template Vector<double>;
  Vector q0;
  for (int i = 0; i < View::dof; ++i) q0(i) = problem.start_pose[static_cast<size_t>(i)];
  const Eigen::Vector2d target(-problem.step_length, 0);
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector2d e = contact_positions(r.k, q0).col(View::swing_contact) - target;
    if (e.norm() < 1e-12) break;
    const Eigen::Matrix<double, 2, View::dof> J = contact_jacobians(r.k, q0).template middleRows<2>(2 * View::swing_contact);
    q0 -= J.transpose() * (J * J.transpose()).ldlt().solve(e);
  }
  const Vector qN = nlp.unswapped(q0);
  const double T = problem.step_period();
  std::vector<double> x(static_cast<size_t>(nlp.variables()));
  for (int k = 0; k < nlp.nodes(); ++k) {
    const double s = static_cast<double>(k) / (nlp.nodes() - 1);
    typename WalkNlp<View>::State st{q0 + s * (qN - q0), (qN - q0) / T, Vector::Zero()};
    WalkNlp<View>::set_state(x, k, st);
  }
  return x;
}

// The solved step's measures and columns.
template <class View>
WalkSolution measure_walk(const Robot<View>& r, const WalkProblem& problem, const WalkNlp<View>& nlp, const std::vector<double>& x) {
  WalkSolution out;
  out.robot = View::robot;
  out.model = View::name;
  out.problem_file = problem.file;
  out.parameter_file = r.file;
  for (int i = 0; i < View::dof; ++i) out.coordinates.emplace_back(View::coordinate_names[i]);
  for (int j = 0; j < View::actuated; ++j) out.motors.emplace_back(View::coordinate_names[View::actuated_coordinates[j]]);
  out.speed = problem.speed;
  out.step_length = problem.step_length;
  out.step_period = problem.step_period();
  out.friction = problem.friction;
  out.torque_limit = problem.torque_limit;
  out.cost = nlp.objective(x.data());
  out.normal_force_min = std::numeric_limits<double>::infinity();
  for (int k = 0; k < nlp.nodes(); ++k) {
    const auto s = WalkNlp<View>::state(x.data(), k);
    const auto n = nlp.node(s);
    out.time.push_back(k * nlp.h());
    out.q.emplace_back(s.q);
    out.qd.emplace_back(s.qd);
    out.qdd.emplace_back(s.qdd);
    out.u.emplace_back(n.u);
    out.reaction.push_back(n.reaction);
    out.swing_foot.emplace_back(contact_positions(r.k, s.q).col(View::swing_contact));
    out.torque_max = std::max(out.torque_max, n.u.cwiseAbs().maxCoeff());
    out.friction_needed = std::max(out.friction_needed, std::abs(n.reaction(0)) / n.reaction(1));
    out.normal_force_min = std::min(out.normal_force_min, n.reaction(1));
  }
  out.swing_height_mid = out.swing_foot[static_cast<size_t>(nlp.mid_node())](1);
  const int m = nlp.constraints_count();
  std::vector<double> g(static_cast<size_t>(m)), lo(g.size()), up(g.size());
  nlp.constraints(x.data(), g.data());
  nlp.constraint_bounds(lo.data(), up.data());
  for (int row = 0; row < m; ++row) {
    const auto i = static_cast<size_t>(row);
    const double amount = std::max(lo[i] - g[i], g[i] - up[i]);
    if (amount > out.worst_violation) out.worst_violation = amount, out.worst_constraint = nlp.describe(row);
  }
  out.x = x;
  return out;
}

// Throws InfeasibleProblem naming the problem file and the constraint violated most when IPOPT
// does not converge.
[[noreturn]] void throw_no_walk(const std::string& problem_file, const IpoptRun& run, const WalkSolution& at);

template <class View>
WalkSolution optimize_walk(const Robot<View>& r, const WalkProblem& problem, const std::string& log_file,
                           const std::vector<double>& start = {}) {
  Ipopt::SmartPtr<WalkNlp<View>> nlp = new WalkNlp<View>(r, problem, {});
  std::vector<double> x0 = start.empty() ? walk_guess(r, problem, *nlp) : start;
  if (x0.size() != static_cast<size_t>(nlp->variables()))
    throw std::invalid_argument("optimize_walk: the start has the wrong number of variables");
  nlp = new WalkNlp<View>(r, problem, std::move(x0));
  const IpoptRun run = run_ipopt(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)), log_file);
  if (!run.converged) {
    const WalkSolution at = nlp->solution().empty() ? WalkSolution{} : measure_walk(r, problem, *nlp, nlp->solution());
    throw_no_walk(problem.file, run, at);
  }
  WalkSolution out = measure_walk(r, problem, *nlp, nlp->solution());
  out.iterations = run.iterations;
  out.solve_time_s = run.seconds;
  return out;
}

}  // namespace biped
