#include "biped/optimize/gait_nlp.hpp"

#include "biped/optimize/step_objective.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace biped {

namespace fs = bipedgen::paper_biped::full_ss;

namespace {
constexpr int kDof = Transcription::kDof;
constexpr const auto& kJoints = fs::kCoordinateNames;
// The leg swap as an index map: coordinate i of the next step is coordinate swapped(i) of this one.
constexpr std::array<int, kDof> kSwapped = {d1R, th2R, th3, d1L, th2L};
// The lower triangle of one node's 15 x 15 block.
constexpr int kHessianBlock = Transcription::kNodeVariables * (Transcription::kNodeVariables + 1) / 2;
}  // namespace

std::string ConstraintLayout::describe(int row) const {
  if (row < periodicity) {
    const int k = row / 10, i = row % 10;
    return fmt::format("collocation of {} {} on interval {}", i < 5 ? "q'" : "q", kJoints[i % 5], k);
  }
  if (row < touchdown) {
    const int i = row - periodicity;
    return fmt::format("periodicity of {}{} with the legs swapped", i < 5 ? "q_" : (i < 10 ? "qd_" : "qdd_"), kJoints[i % 5]);
  }
  if (row < nodes) {
    constexpr std::array<const char*, 4> what = {"touch-down sole x = step_length", "touch-down sole y = 0",
                                                 "touch-down sole velocity x = 0", "touch-down sole velocity y = 0"};
    return what[static_cast<size_t>(row - touchdown)];
  }
  const int k = (row - nodes) / kNodeRows, r = (row - nodes) % kNodeRows;
  return fmt::format("{} at node {}", kNodeRowNames[static_cast<size_t>(r)], k);
}

GaitNlp::GaitNlp(const StanceModel& model, const ProblemSpec& problem, NlpPoint initial)
    : model_(model), problem_(problem), t_(problem.nodes, problem.step_period()), layout_(problem.nodes), initial_(std::move(initial)) {
  std::vector<double> zero(static_cast<size_t>(t_.variables()), 0.0);
  jacobian_entries(zero.data(), [&](int, int, double) { ++nonzeros_; });
}

bool GaitNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                           IndexStyleEnum& index_style) {
  n = t_.variables();
  m = layout_.total;
  nnz_jac_g = nonzeros_;
  nnz_h_lag = t_.nodes() * kHessianBlock;  // the Gauss-Newton blocks, one per node
  index_style = C_STYLE;
  return true;
}

bool GaitNlp::get_bounds_info(Ipopt::Index /*n*/, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index /*m*/, Ipopt::Number* g_l,
                              Ipopt::Number* g_u) {
  const double angle = 1.5, rack = 1.5 * model_.R;  // |angle| < 1.5 rad: keeps the guess's branch of the kinematics
  for (int k = 0; k < t_.nodes(); ++k) {
    for (int i = 0; i < kDof; ++i) {
      const double range = (i == d1L || i == d1R) ? rack : angle, rate = problem_.rate_limit[static_cast<size_t>(i)];
      x_l[Transcription::q(k, i)] = -range;
      x_u[Transcription::q(k, i)] = range;
      x_l[Transcription::qd(k, i)] = -rate;
      x_u[Transcription::qd(k, i)] = rate;
      x_l[Transcription::qdd(k, i)] = -kInfinity;
      x_u[Transcription::qdd(k, i)] = kInfinity;
    }
  }
  constraint_bounds(g_l, g_u);
  return true;
}

void GaitNlp::constraint_bounds(double* g_l, double* g_u) const {
  std::fill(g_l, g_l + layout_.nodes, 0.0);  // collocation, periodicity and touch-down are equalities
  std::fill(g_u, g_u + layout_.nodes, 0.0);
  for (int k = 0; k < t_.nodes(); ++k) {
    const Bounds b = node_bounds(problem_, k, t_.intervals());
    for (int r = 0; r < kNodeRows; ++r) {
      g_l[layout_.nodes + k * kNodeRows + r] = b.lower(r);
      g_u[layout_.nodes + k * kNodeRows + r] = b.upper(r);
    }
  }
}

bool GaitNlp::get_starting_point(Ipopt::Index n, bool /*init_x*/, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L, Ipopt::Number* z_U,
                                 Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) {
  std::copy(initial_.x.begin(), initial_.x.begin() + n, x);
  if ((init_z || init_lambda) && !initial_.has_multipliers()) return false;  // asked for a warm start it was not given
  if (init_z) {
    std::copy(initial_.z_L.begin(), initial_.z_L.begin() + n, z_L);
    std::copy(initial_.z_U.begin(), initial_.z_U.begin() + n, z_U);
  }
  if (init_lambda) std::copy(initial_.lambda.begin(), initial_.lambda.begin() + m, lambda);
  return true;
}

double GaitNlp::objective(const double* x) const {
  double f = 0;
  for (int k = 0; k < t_.nodes(); ++k) {
    const NodeState s = node_state(x, k);
    const double cop_x = problem_.objective == Objective::zmp_margin ? stance_cop_x(model_, s) : 0;
    f += t_.weight(k) * node_cost(problem_, model_, s.qd, fs::inverse_dynamics(model_.k, s.q, s.qd, s.qdd), cop_x);
  }
  return f;
}

bool GaitNlp::eval_f(Ipopt::Index /*n*/, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number& obj_value) {
  obj_value = objective(x);
  return true;
}

bool GaitNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number* grad_f) {
  std::fill(grad_f, grad_f + n, 0.0);
  for (int k = 0; k < t_.nodes(); ++k) {
    const NodeState s = node_state(x, k);
    const NodeTorque torque = node_torque(model_.k, s);
    const CopOffset cop = problem_.objective == Objective::zmp_margin ? stance_cop_offset(model_, s) : CopOffset{};
    const NodeGradient g = t_.weight(k) * node_cost_gradient(problem_, model_, s.qd, torque.tau, torque.jacobian, cop);
    for (int j = 0; j < Transcription::kNodeVariables; ++j) grad_f[k * Transcription::kNodeVariables + j] = g(j);
  }
  return true;
}

void GaitNlp::constraints(const double* x, double* g) const {
  const double h = t_.h();
  for (int k = 0; k < t_.intervals(); ++k) {
    const NodeState a = node_state(x, k), b = node_state(x, k + 1);
    const Q velocity = b.qd - a.qd - h / 2 * (a.qdd + b.qdd), position = b.q - a.q - h * a.qd - h * h / 6 * (2 * a.qdd + b.qdd);
    for (int i = 0; i < kDof; ++i) {
      g[10 * k + i] = velocity(i);
      g[10 * k + 5 + i] = position(i);
    }
  }
  const int last = t_.intervals();
  for (int part = 0; part < 3; ++part)
    for (int i = 0; i < kDof; ++i) {
      const int offset = part * kDof;
      g[layout_.periodicity + offset + i] =
          x[offset + i] - x[last * Transcription::kNodeVariables + offset + kSwapped[static_cast<size_t>(i)]];
    }
  const NodeState end = node_state(x, last);
  const fs::Point<double> sole = fs::soleR_position(model_.k, end.q), velocity = fs::soleR_jacobian(model_.k, end.q) * end.qd;
  g[layout_.touchdown + 0] = sole(0) - problem_.step_length;
  g[layout_.touchdown + 1] = sole(1);
  g[layout_.touchdown + 2] = velocity(0);
  g[layout_.touchdown + 3] = velocity(1);
  for (int k = 0; k < t_.nodes(); ++k) {
    const NodeConstraints c = node_constraints(model_, problem_, node_state(x, k));
    for (int r = 0; r < kNodeRows; ++r) g[layout_.nodes + k * kNodeRows + r] = c.value(r);
  }
}

bool GaitNlp::eval_g(Ipopt::Index /*n*/, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Index /*m*/, Ipopt::Number* g) {
  constraints(x, g);
  return true;
}

template <class Emit>
void GaitNlp::jacobian_entries(const double* x, Emit&& emit) const {
  const double h = t_.h();
  for (int k = 0; k < t_.intervals(); ++k) {
    for (int i = 0; i < kDof; ++i) {
      const int rv = 10 * k + i, rp = 10 * k + 5 + i;
      emit(rv, Transcription::qd(k, i), -1.0);
      emit(rv, Transcription::qd(k + 1, i), 1.0);
      emit(rv, Transcription::qdd(k, i), -h / 2);
      emit(rv, Transcription::qdd(k + 1, i), -h / 2);
      emit(rp, Transcription::q(k, i), -1.0);
      emit(rp, Transcription::q(k + 1, i), 1.0);
      emit(rp, Transcription::qd(k, i), -h);
      emit(rp, Transcription::qdd(k, i), -h * h / 3);
      emit(rp, Transcription::qdd(k + 1, i), -h * h / 6);
    }
  }
  const int last = t_.intervals();
  for (int part = 0; part < 3; ++part)
    for (int i = 0; i < kDof; ++i) {
      const int offset = part * kDof, row = layout_.periodicity + offset + i;
      emit(row, offset + i, 1.0);
      emit(row, last * Transcription::kNodeVariables + offset + kSwapped[static_cast<size_t>(i)], -1.0);
    }
  const NodeState end = node_state(x, last);
  const fs::PointJacobian<double> J = fs::soleR_jacobian(model_.k, end.q), Jv = fs::soleR_velocity_jacobian(model_.k, end.q, end.qd);
  for (int a = 0; a < 2; ++a)
    for (int j = 0; j < kDof; ++j) emit(layout_.touchdown + a, Transcription::q(last, j), J(a, j));
  for (int a = 0; a < 2; ++a) {
    for (int j = 0; j < kDof; ++j) emit(layout_.touchdown + 2 + a, Transcription::q(last, j), Jv(a, j));
    for (int j = 0; j < kDof; ++j) emit(layout_.touchdown + 2 + a, Transcription::qd(last, j), J(a, j));
  }
  for (int k = 0; k < t_.nodes(); ++k) {
    const NodeConstraints c = node_constraints(model_, problem_, node_state(x, k));
    for (int r = 0; r < kNodeRows; ++r)
      for (int j = 0; j < Transcription::kNodeVariables; ++j)
        emit(layout_.nodes + k * kNodeRows + r, k * Transcription::kNodeVariables + j, c.jacobian(r, j));
  }
}

bool GaitNlp::eval_jac_g(Ipopt::Index /*n*/, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Index /*m*/, Ipopt::Index /*nele_jac*/,
                         Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  int e = 0;
  if (values == nullptr) {
    std::vector<double> zero(static_cast<size_t>(t_.variables()), 0.0);
    jacobian_entries(zero.data(), [&](int row, int column, double) {
      iRow[e] = row;
      jCol[e] = column;
      ++e;
    });
  } else {
    jacobian_entries(x, [&](int, int, double value) { values[e++] = value; });
  }
  return true;
}

Eigen::Matrix<double, Transcription::kNodeVariables, 1> GaitNlp::node_lagrangian_gradient(int k, const NodeState& s, double obj_factor,
                                                                                          const double* lambda) const {
  const NodeConstraints c = node_constraints(model_, problem_, s);
  Eigen::Map<const Eigen::Matrix<double, kNodeRows, 1>> multipliers(lambda + layout_.nodes + static_cast<ptrdiff_t>(k) * kNodeRows);
  Eigen::Matrix<double, Transcription::kNodeVariables, 1> g =
      obj_factor * t_.weight(k) * node_cost_gradient(problem_, model_, s.qd, c.tau, c.tau_jacobian, c.cop) +
      c.jacobian.transpose() * multipliers;
  if (k == t_.intervals()) {  // the touch-down rows: position (q) and velocity (q, q')
    const fs::PointJacobian<double> J = fs::soleR_jacobian(model_.k, s.q), Jv = fs::soleR_velocity_jacobian(model_.k, s.q, s.qd);
    const Eigen::Vector2d position(lambda[layout_.touchdown], lambda[layout_.touchdown + 1]),
        velocity(lambda[layout_.touchdown + 2], lambda[layout_.touchdown + 3]);
    g.head<kDof>() += J.transpose() * position + Jv.transpose() * velocity;
    g.segment<kDof>(kDof) += J.transpose() * velocity;
  }
  return g;
}

bool GaitNlp::eval_h(Ipopt::Index /*n*/, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number obj_factor, Ipopt::Index /*m*/,
                     const Ipopt::Number* lambda, bool /*new_lambda*/, Ipopt::Index /*nele_hess*/, Ipopt::Index* iRow, Ipopt::Index* jCol,
                     Ipopt::Number* values) {
  constexpr int v = Transcription::kNodeVariables;
  int e = 0;
  for (int k = 0; k < t_.nodes(); ++k) {
    Eigen::Matrix<double, v, v> block;
    if (values != nullptr) {
      const NodeState s = node_state(x, k);
      for (int j = 0; j < v; ++j) {
        NodeState up = s, down = s;
        double& u = j < kDof ? up.q(j) : (j < 2 * kDof ? up.qd(j - kDof) : up.qdd(j - 2 * kDof));
        double& d = j < kDof ? down.q(j) : (j < 2 * kDof ? down.qd(j - kDof) : down.qdd(j - 2 * kDof));
        const double delta = 1e-6 * std::max(1.0, std::abs(u));
        u += delta;
        d -= delta;
        block.col(j) =
            (node_lagrangian_gradient(k, up, obj_factor, lambda) - node_lagrangian_gradient(k, down, obj_factor, lambda)) / (2 * delta);
      }
      block = (0.5 * (block + block.transpose())).eval();
    }
    for (int r = 0; r < v; ++r)
      for (int c = 0; c <= r; ++c, ++e) {
        if (values == nullptr) {
          iRow[e] = k * v + r;
          jCol[e] = k * v + c;
        } else {
          values[e] = block(r, c);
        }
      }
  }
  return true;
}

void GaitNlp::finalize_solution(Ipopt::SolverReturn /*status*/, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_L,
                                const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* /*g*/, const Ipopt::Number* lambda,
                                Ipopt::Number /*obj_value*/, const Ipopt::IpoptData* /*ip_data*/,
                                Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) {
  solution_.x.assign(x, x + n);
  solution_.z_L.assign(z_L, z_L + n);
  solution_.z_U.assign(z_U, z_U + n);
  solution_.lambda.assign(lambda, lambda + m);
}

}  // namespace biped
