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
constexpr int kJointState = Transcription::kNodeVariables;
constexpr const auto& kJoints = fs::kCoordinateNames;
// The leg swap as an index map: coordinate i of the next step is coordinate swapped(i) of this one.
constexpr std::array<int, kDof> kSwapped = {d1R, th2R, th3, d1L, th2L};
constexpr int kLoadTransferRows = 3;

// The lower triangle of an n x n block.
int triangle(int n) { return n * (n + 1) / 2; }

NodeState joint_state(const NodeVariables& v) {
  NodeState s;
  s.q = v.segment<kDof>(0);
  s.qd = v.segment<kDof>(kDof);
  s.qdd = v.segment<kDof>(Eigen::Index{2} * kDof);
  return s;
}
}  // namespace

ConstraintLayout::ConstraintLayout(const Transcription& t, const ProblemSpec& p)
    : double_support_nodes(t.double_support_nodes()),
      last_node(t.intervals()),
      periodicity(10 * t.intervals()),
      touchdown(periodicity + 15),
      // the paper lets the load jump onto the front sole at touch-down (its kappa-blend)
      has_load_transfer(t.double_support_nodes() > 0 && !p.paper.on),
      load_transfer(touchdown + 4),
      nodes(load_transfer + (has_load_transfer ? kLoadTransferRows : 0)),
      total(node_row(last_node + 1)) {
  for (int k = 0; k <= t.nodes(); ++k) {
    paper_first.push_back(total);
    if (p.paper.on && k < t.nodes()) total += paper_row_count(t, k);
  }
}

int ConstraintLayout::node_row(int k) const {
  if (k <= double_support_nodes) return nodes + k * kDoubleSupportRows;
  return nodes + double_support_nodes * kDoubleSupportRows + (k - double_support_nodes) * kNodeRows;
}

std::string ConstraintLayout::describe(int row) const {
  if (row < periodicity) {
    const int k = row / 10, i = row % 10;
    return fmt::format("collocation of {} {} on interval {}", i < 5 ? "q'" : "q", kJoints[i % 5], k);
  }
  if (row < touchdown) {
    const int i = row - periodicity;
    return fmt::format("periodicity of {}{} with the legs swapped", i < 5 ? "q_" : (i < 10 ? "qd_" : "qdd_"), kJoints[i % 5]);
  }
  if (row < load_transfer) {
    constexpr std::array<const char*, 4> what = {"touch-down sole x = step_length", "touch-down sole y = 0",
                                                 "touch-down sole velocity x = 0", "touch-down sole velocity y = 0"};
    return what[static_cast<size_t>(row - touchdown)];
  }
  if (row < nodes) {
    constexpr std::array<const char*, kLoadTransferRows> what = {"front sole unloaded at touch-down (Fx = 0)",
                                                                 "front sole unloaded at touch-down (Fy = its foot's weight)",
                                                                 "front sole unloaded at touch-down (moment = 0)"};
    return what[static_cast<size_t>(row - load_transfer)];
  }
  if (row >= paper_first.front()) {
    int k = 0;
    while (paper_row(k + 1) <= row) ++k;
    const int first = k == last_node ? stance_knee_rate : zmp_on_reference;  // first_paper_row's
    return fmt::format("{} at node {}", kPaperRowNames.at(static_cast<size_t>(first + row - paper_row(k))), k);
  }
  int k = 0;
  while (node_row(k + 1) <= row) ++k;
  const auto r = static_cast<size_t>(row - node_row(k));
  return fmt::format("{} at node {}", k < double_support_nodes ? kDoubleSupportRowNames.at(r) : kNodeRowNames.at(r), k);
}

GaitNlp::GaitNlp(const StanceModel& model, const ProblemSpec& problem, NlpPoint initial)
    : model_(model), problem_(problem), t_(problem), layout_(t_, problem), initial_(std::move(initial)) {
  if (problem_.paper.lower_body && problem_.pins.empty())
    throw bipedgen::InternalError("GaitNlp: paper_lower_body without the scripted gait's pins (paper_lower_body_pins)");
  if (problem_.paper.on)
    for (int k = 0; k < t_.nodes(); ++k) zmp_reference_.push_back(paper_zmp_reference(problem_, t_, k));
  std::vector<double> zero(static_cast<size_t>(t_.variables()), 0.0);
  jacobian_entries(zero.data(), [&](int, int, double) { ++nonzeros_; });
  for (int k = 0; k < t_.nodes(); ++k) {
    const int v = t_.double_support(k) ? kDoubleSupportColumns : kJointState;
    hessian_nonzeros_ += triangle(v) + (t_.free_double_support() ? v : 0);
  }
  if (t_.free_double_support()) ++hessian_nonzeros_;  // the double-support time with itself
}

NodeVariables GaitNlp::node_variables(const double* x, int k) const {
  NodeVariables v(t_.double_support(k) ? kDoubleSupportColumns : kJointState);
  for (int j = 0; j < v.size(); ++j) v(j) = x[column(k, j)];
  return v;
}

int GaitNlp::column(int k, int j) const { return j < kJointState ? k * kJointState + j : t_.force(k, j - kJointState); }

NodeBlock GaitNlp::node_block(int k, const NodeVariables& v, const StepTiming& timing) const {
  NodeBlock b;
  const NodeState s = joint_state(v);
  const double w = timing.weight(k);
  if (problem_.paper.on) b.paper = paper_rows(model_, s, zmp_reference_[static_cast<size_t>(k)]);
  if (t_.double_support(k)) {
    const DoubleSupportConstraints c =
        double_support_constraints(model_, problem_,
                                   {s, v.tail<Transcription::kForceVariables>(),
                                    kSoleStabilisation / t_.h()});  // h: the even spacing, also with a free double-support time
    b.value = c.value;
    b.jacobian = c.jacobian;
    b.tau = c.tau;
    b.front = c.front;
    b.cost = w * node_cost(problem_, model_, s.qd, c.tau, c.cop_square);
    b.cost_gradient = w * node_cost_gradient<kDoubleSupportColumns>(problem_, model_, s.qd, c.tau, c.tau_jacobian, c.cop_square_gradient);
    return b;
  }
  const NodeConstraints c = node_constraints(model_, problem_, s);
  b.value = c.value;
  b.jacobian = c.jacobian;
  b.tau = c.tau;
  b.cost = w * node_cost(problem_, model_, s.qd, c.tau, c.cop.x * c.cop.x);
  b.cost_gradient = w * node_cost_gradient(problem_, model_, s.qd, c.tau, c.tau_jacobian, c.cop);
  return b;
}

bool GaitNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                           IndexStyleEnum& index_style) {
  n = t_.variables();
  m = layout_.total;
  nnz_jac_g = nonzeros_;
  nnz_h_lag = hessian_nonzeros_;  // the Gauss-Newton blocks, one per node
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
  for (int k = 0; k < t_.double_support_nodes(); ++k) {
    // the rear sole pushes (Fy >= 0); at lift-off it carries nothing
    const bool lift_off = k == t_.lift_off();
    for (int a = 0; a < Transcription::kForceVariables; ++a) {
      x_l[t_.force(k, a)] = lift_off || a == 1 ? 0.0 : -kInfinity;
      x_u[t_.force(k, a)] = lift_off ? 0.0 : kInfinity;
    }
  }
  for (const VariablePin& pin : problem_.pins) x_l[pin.variable] = x_u[pin.variable] = pin.value;  // paper_lower_body
  if (t_.free_double_support()) {
    x_l[t_.double_support_time()] = problem_.double_support_min * problem_.step_period();
    x_u[t_.double_support_time()] = problem_.double_support_max * problem_.step_period();
  }
  constraint_bounds(g_l, g_u);
  return true;
}

void GaitNlp::constraint_bounds(double* g_l, double* g_u) const {
  std::fill(g_l, g_l + layout_.nodes, 0.0);  // collocation, periodicity, touch-down and load transfer are equalities
  std::fill(g_u, g_u + layout_.nodes, 0.0);
  std::fill(g_l + layout_.paper_row(0), g_l + layout_.total, 0.0);  // and the paper's rows
  std::fill(g_u + layout_.paper_row(0), g_u + layout_.total, 0.0);
  for (int k = 0; k < t_.nodes(); ++k) {
    const int first = layout_.node_row(k);
    if (t_.double_support(k)) {
      const DoubleSupportBounds b = double_support_bounds(problem_, k, t_);
      std::copy(b.lower.begin(), b.lower.end(), g_l + first);
      std::copy(b.upper.begin(), b.upper.end(), g_u + first);
    } else {
      const Bounds b = node_bounds(problem_, k, t_);
      std::copy(b.lower.begin(), b.lower.end(), g_l + first);
      std::copy(b.upper.begin(), b.upper.end(), g_u + first);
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
  // the values alone: no Jacobians for IPOPT's line search
  const StepTiming timing = t_.timing(x);
  double f = 0;
  for (int k = 0; k < t_.nodes(); ++k) {
    const NodeState s = node_state(x, k);
    if (t_.double_support(k)) {
      const DoubleSupportValues v =
          double_support_values(model_, {s, Eigen::Vector3d(x[t_.force(k, 0)], x[t_.force(k, 1)], x[t_.force(k, 2)])});
      f += timing.weight(k) * node_cost(problem_, model_, s.qd, v.tau, v.cop_square);
    } else {
      const double cop_x = problem_.objective == Objective::zmp_margin ? stance_cop_x(model_, s) : 0;
      f += timing.weight(k) * node_cost(problem_, model_, s.qd, fs::inverse_dynamics(model_.k, s.q, s.qd, s.qdd), cop_x * cop_x);
    }
  }
  return f;
}

bool GaitNlp::eval_f(Ipopt::Index /*n*/, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number& obj_value) {
  obj_value = objective(x);
  return true;
}

bool GaitNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Number* grad_f) {
  std::fill(grad_f, grad_f + n, 0.0);
  const StepTiming timing = t_.timing(x);
  for (int k = 0; k < t_.nodes(); ++k) {
    const NodeBlock b = node_block(k, node_variables(x, k), timing);
    for (int j = 0; j < b.cost_gradient.size(); ++j) grad_f[column(k, j)] = b.cost_gradient(j);
    // a free double-support time moves every node's weight: the cost per unit weight times that
    if (t_.free_double_support()) grad_f[t_.double_support_time()] += timing.weight_derivative(k) * b.cost / timing.weight(k);
  }
  return true;
}

void GaitNlp::constraints(const double* x, double* g) const {
  const StepTiming timing = t_.timing(x);
  for (int k = 0; k < t_.intervals(); ++k) {
    const double h = timing.h(k);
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
      g[layout_.periodicity + offset + i] = x[offset + i] - x[last * kJointState + offset + kSwapped[static_cast<size_t>(i)]];
    }
  const NodeState end = node_state(x, last);
  const fs::Point<double> sole = fs::soleR_position(model_.k, end.q), velocity = fs::soleR_jacobian(model_.k, end.q) * end.qd;
  g[layout_.touchdown + 0] = sole(0) - problem_.step_length;
  g[layout_.touchdown + 1] = sole(1);
  g[layout_.touchdown + 2] = velocity(0);
  g[layout_.touchdown + 3] = velocity(1);
  for (int k = 0; k < t_.nodes(); ++k) {
    const NodeBlock b = node_block(k, node_variables(x, k), timing);
    std::copy(b.value.begin(), b.value.end(), g + layout_.node_row(k));
    if (k == 0 && layout_.has_load_transfer) std::copy(b.front.value.begin(), b.front.value.end(), g + layout_.load_transfer);
    if (problem_.paper.on) {
      const int first = first_paper_row(t_, k), own = paper_row_count(t_, k);
      std::copy(b.paper.value.begin() + first, b.paper.value.begin() + first + own, g + layout_.paper_row(k));
    }
  }
}

bool GaitNlp::eval_g(Ipopt::Index /*n*/, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Index /*m*/, Ipopt::Number* g) {
  constraints(x, g);
  return true;
}

template <class Emit>
void GaitNlp::jacobian_entries(const double* x, Emit&& emit) const {
  const StepTiming timing = t_.timing(x);
  for (int k = 0; k < t_.intervals(); ++k) {
    const double h = timing.h(k), dh = timing.dh(k);
    const NodeState a = node_state(x, k), b = node_state(x, k + 1);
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
      if (!t_.free_double_support()) continue;
      const int time = t_.double_support_time();
      emit(rv, time, -(a.qdd(i) + b.qdd(i)) / 2 * dh);
      emit(rp, time, (-a.qd(i) - h / 3 * (2 * a.qdd(i) + b.qdd(i))) * dh);
    }
  }
  const int last = t_.intervals();
  for (int part = 0; part < 3; ++part)
    for (int i = 0; i < kDof; ++i) {
      const int offset = part * kDof, row = layout_.periodicity + offset + i;
      emit(row, offset + i, 1.0);
      emit(row, last * kJointState + offset + kSwapped[static_cast<size_t>(i)], -1.0);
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
    const NodeBlock b = node_block(k, node_variables(x, k), timing);
    const int first = layout_.node_row(k);
    if (k == 0 && layout_.has_load_transfer)
      for (int r = 0; r < kLoadTransferRows; ++r)
        for (int j = 0; j < b.front.jacobian.cols(); ++j) emit(layout_.load_transfer + r, column(k, j), b.front.jacobian(r, j));
    for (int r = 0; r < b.jacobian.rows(); ++r)
      for (int j = 0; j < b.jacobian.cols(); ++j) emit(first + r, column(k, j), b.jacobian(r, j));
    if (problem_.paper.on) {
      const int first = first_paper_row(t_, k), own = paper_row_count(t_, k);
      for (int r = 0; r < own; ++r)
        for (int j = 0; j < kJointState; ++j) emit(layout_.paper_row(k) + r, column(k, j), b.paper.jacobian(first + r, j));
    }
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

NodeVariables GaitNlp::node_lagrangian_gradient(int k, const NodeVariables& v, double obj_factor, const double* lambda,
                                                const StepTiming& timing) const {
  const NodeBlock b = node_block(k, v, timing);
  const Eigen::Map<const Eigen::VectorXd> multipliers(lambda + layout_.node_row(k), b.jacobian.rows());
  NodeVariables g = obj_factor * b.cost_gradient + b.jacobian.transpose() * multipliers;
  if (k == 0 && layout_.has_load_transfer) {
    const Eigen::Map<const Eigen::Vector3d> load(lambda + layout_.load_transfer);
    g += b.front.jacobian.transpose() * load;
  }
  if (problem_.paper.on) {
    const int first = first_paper_row(t_, k), own = paper_row_count(t_, k);
    const Eigen::Map<const Eigen::VectorXd> paper(lambda + layout_.paper_row(k), own);
    g.head<kJointState>() += b.paper.jacobian.middleRows(first, own).transpose() * paper;
  }
  if (k == t_.intervals()) {  // the touch-down rows: position (q) and velocity (q, q')
    const NodeState s = joint_state(v);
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
  int e = 0;
  const StepTiming timing = values != nullptr ? t_.timing(x) : StepTiming{};
  for (int k = 0; k < t_.nodes(); ++k) {
    const int v = t_.double_support(k) ? kDoubleSupportColumns : kJointState;
    NodeJacobian block(v, v);
    if (values != nullptr) {
      const NodeVariables at = node_variables(x, k);
      for (int j = 0; j < v; ++j) {
        NodeVariables up = at, down = at;
        const double delta = 1e-6 * std::max(1.0, std::abs(at(j)));
        up(j) += delta;
        down(j) -= delta;
        block.col(j) =
            (node_lagrangian_gradient(k, up, obj_factor, lambda, timing) - node_lagrangian_gradient(k, down, obj_factor, lambda, timing)) /
            (2 * delta);
      }
      block = (0.5 * (block + block.transpose())).eval();
    }
    for (int r = 0; r < v; ++r)
      for (int c = 0; c <= r; ++c, ++e) {
        if (values == nullptr) {
          iRow[e] = column(k, r);
          jCol[e] = column(k, c);
        } else {
          values[e] = block(r, c);
        }
      }
  }
  if (!t_.free_double_support()) return true;
  const int time = t_.double_support_time();  // the last variable: its row is below every other
  for (int k = 0; k < t_.nodes(); ++k) {
    const int v = t_.double_support(k) ? kDoubleSupportColumns : kJointState;
    const NodeVariables row = values != nullptr ? double_support_time_hessian(k, x, obj_factor, lambda, timing) : NodeVariables::Zero(v);
    for (int j = 0; j < v; ++j, ++e) {
      if (values == nullptr) {
        iRow[e] = time;
        jCol[e] = column(k, j);
      } else {
        values[e] = row(j);
      }
    }
  }
  if (values == nullptr) {
    iRow[e] = jCol[e] = time;
  } else {
    values[e] = double_support_time_curvature(x, lambda, timing);
  }
  return true;
}

// The collocation rows of interval j: velocity  q'_{j+1} - q'_j - h/2 (q''_j + q''_{j+1}),
// position  q_{j+1} - q_j - h q'_j - h^2/6 (2 q''_j + q''_{j+1}), h = h(T_ds) linear in T_ds.
NodeVariables GaitNlp::double_support_time_hessian(int k, const double* x, double obj_factor, const double* lambda,
                                                   const StepTiming& timing) const {
  const NodeBlock b = node_block(k, node_variables(x, k), timing);
  NodeVariables row = obj_factor * timing.weight_derivative(k) / timing.weight(k) * b.cost_gradient;
  for (int i = 0; i < kDof; ++i) {
    if (k < t_.intervals()) {  // node k starts interval k
      const double h = timing.h(k), dh = timing.dh(k), velocity = lambda[10 * k + i], position = lambda[10 * k + 5 + i];
      row(kDof + i) -= dh * position;
      row(2 * kDof + i) -= dh * (velocity / 2 + 2 * h / 3 * position);
    }
    if (k > 0) {  // and ends interval k - 1
      const int j = k - 1;
      const double h = timing.h(j), dh = timing.dh(j), velocity = lambda[10 * j + i], position = lambda[10 * j + 5 + i];
      row(2 * kDof + i) -= dh * (velocity / 2 + h / 3 * position);
    }
  }
  return row;
}

double GaitNlp::double_support_time_curvature(const double* x, const double* lambda, const StepTiming& timing) const {
  double curvature = 0;  // the objective is linear in T_ds (its weights are)
  for (int j = 0; j < t_.intervals(); ++j) {
    const NodeState a = node_state(x, j), b = node_state(x, j + 1);
    const double dh = timing.dh(j);
    for (int i = 0; i < kDof; ++i) curvature -= lambda[10 * j + 5 + i] * dh * dh * (2 * a.qdd(i) + b.qdd(i)) / 3;
  }
  return curvature;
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
