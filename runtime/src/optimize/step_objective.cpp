#include "biped/optimize/step_objective.hpp"

#include <array>
#include <cmath>

namespace biped {

namespace {
// d pos / d p
double smooth_positive_slope(double power) { return 0.5 * (1 + power / std::hypot(power, kPowerSmoothing)); }

// 1 / (m g L): the cost of transport's per-node scale.
double per_weight_and_length(const ProblemSpec& problem, const StanceModel& model) { return 1 / (model.weight * problem.step_length); }

struct ObjectiveText {
  const char* name;         // as the problem file spells it
  const char* description;  // for a figure's axis
};
// Indexed by Objective.
constexpr std::array<ObjectiveText, 3> kObjectives = {{
    {"torque_squared", "integral of |tau|^2 over one step"},
    {"cost_of_transport", "cost of transport, positive joint work / (m g L)"},
    {"zmp_margin", "integral of (COP offset / half sole)^2 over one step"},
}};

// 1 / (l / 2)^2: the centre of pressure's offset as a fraction of the half sole.
double per_half_sole_squared(const ProblemSpec& problem) { return 4 / (problem.sole_length * problem.sole_length); }
}  // namespace

const char* objective_name(Objective objective) { return kObjectives.at(static_cast<size_t>(objective)).name; }

const char* objective_description(Objective objective) { return kObjectives.at(static_cast<size_t>(objective)).description; }

double smooth_positive(double power) { return 0.5 * (power + std::hypot(power, kPowerSmoothing)); }

double node_cost(const ProblemSpec& problem, const StanceModel& model, const Q& qd, const Q& tau, double cop_square) {
  if (problem.objective == Objective::torque_squared) return tau.squaredNorm();
  if (problem.objective == Objective::zmp_margin)
    return cop_square * per_half_sole_squared(problem) + kZmpTorqueRegularisation * tau.squaredNorm();
  double work_rate = 0;
  for (int j = 0; j < Transcription::kDof; ++j) work_rate += smooth_positive(tau(j) * qd(j));
  return work_rate * per_weight_and_length(problem, model) + kTorqueRegularisation * tau.squaredNorm();
}

template <int Columns>
CostGradient<Columns> node_cost_gradient(const ProblemSpec& problem, const StanceModel& model, const Q& qd, const Q& tau,
                                         const Eigen::Matrix<double, Transcription::kDof, Columns>& tau_jacobian,
                                         const Eigen::Matrix<double, 1, Columns>& cop_square_gradient) {
  if (problem.objective == Objective::torque_squared) return 2 * tau_jacobian.transpose() * tau;
  if (problem.objective == Objective::zmp_margin)
    return per_half_sole_squared(problem) * cop_square_gradient.transpose() + 2 * kZmpTorqueRegularisation * tau_jacobian.transpose() * tau;
  // d pos(tau_j q'_j) = pos'(.) (q'_j d tau_j + tau_j d q'_j)
  CostGradient<Columns> g = CostGradient<Columns>::Zero();
  for (int j = 0; j < Transcription::kDof; ++j) {
    const double slope = smooth_positive_slope(tau(j) * qd(j));
    g += slope * qd(j) * tau_jacobian.row(j).transpose();
    g(Transcription::kDof + j) += slope * tau(j);
  }
  return g * per_weight_and_length(problem, model) + 2 * kTorqueRegularisation * tau_jacobian.transpose() * tau;
}

template CostGradient<Transcription::kNodeVariables> node_cost_gradient(
    const ProblemSpec&, const StanceModel&, const Q&, const Q&,
    const Eigen::Matrix<double, Transcription::kDof, Transcription::kNodeVariables>&,
    const Eigen::Matrix<double, 1, Transcription::kNodeVariables>&);
template CostGradient<Transcription::kNodeVariables + Transcription::kForceVariables> node_cost_gradient(
    const ProblemSpec&, const StanceModel&, const Q&, const Q&,
    const Eigen::Matrix<double, Transcription::kDof, Transcription::kNodeVariables + Transcription::kForceVariables>&,
    const Eigen::Matrix<double, 1, Transcription::kNodeVariables + Transcription::kForceVariables>&);

NodeGradient node_cost_gradient(const ProblemSpec& problem, const StanceModel& model, const Q& qd, const Q& tau,
                                const TorqueJacobian& tau_jacobian, const CopOffset& cop) {
  return node_cost_gradient<Transcription::kNodeVariables>(problem, model, qd, tau, tau_jacobian, 2 * cop.x * cop.gradient);
}

}  // namespace biped
