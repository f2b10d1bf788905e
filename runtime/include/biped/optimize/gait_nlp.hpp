#pragma once
// One periodic step as an IPOPT nonlinear program (the old Ipopt::TNLP interface
// of Debian's 3.11): variables and linear collocation of transcription.hpp,
// periodicity with the legs swapped, touch-down of the swing sole at the step
// length with zero velocity (no impact); the node constraints of
// double_support_constraints.hpp over the first part of the step if it has
// double support (the front sole unloaded at its first node, the rear sole at its
// last: the load passes from one sole to the other without a jump, so the
// torques are continuous too; with paper_constraints it may jump at touch-down), of node_constraints.hpp over single support;
// objective of step_objective.hpp.
// Gradients and the sparse constraint Jacobian are exact (the generator's
// emitted derivatives). The Hessian of the Lagrangian is block diagonal (one
// 15 x 15 block per node: the collocation and periodicity rows are linear);
// each block is the central difference of the exact gradient of that node's
// part of the Lagrangian (objective, node constraints, touch-down, load
// transfer), 30 (36 in double support) evaluations of the emitted Jacobians. Measured first on the default problem:
// IPOPT's limited-memory quasi-Newton and the objective's Gauss-Newton term
// alone both stopped at 3000 iterations without converging.
#include <IpTNLP.hpp>
#include <string>
#include <vector>

#include "biped/optimize/double_support_constraints.hpp"
#include "biped/optimize/node_constraints.hpp"
#include "biped/optimize/paper_constraints.hpp"

namespace biped {

// Where each group of constraint rows starts, for the solver and for messages.
struct ConstraintLayout {
  ConstraintLayout(const Transcription& t, const ProblemSpec& p);
  int double_support_nodes, last_node;
  int collocation = 0, periodicity, touchdown;
  bool has_load_transfer;  // the front sole unloaded at touch-down: with double support, unless paper_constraints
  int load_transfer, nodes;
  // paper_constraints: node k's rows (paper_row_count of them) from paper_row(k), after the nodes' own rows
  std::vector<int> paper_first;
  int total;  // after the others: node_row needs them
  [[nodiscard]] int paper_row(int k) const { return paper_first[static_cast<size_t>(k)]; }
  // The first row of node k's path constraints (their number is its phase's).
  [[nodiscard]] int node_row(int k) const;
  // What row r constrains, e.g. "torque th2L at node 12".
  [[nodiscard]] std::string describe(int row) const;
};

// Up to a double-support node's 18 rows and 18 columns, on the stack.
using NodeValues = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kDoubleSupportRows, 1>;
using NodeVariables = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kDoubleSupportColumns, 1>;
using NodeJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kDoubleSupportRows, kDoubleSupportColumns>;

// One node's share of the NLP: its path constraints, its objective term (weighted), and at the
// first double-support node the load-transfer rows, all over the node's own variables.
struct NodeBlock {
  NodeValues value;
  NodeJacobian jacobian;
  double cost = 0;
  NodeVariables cost_gradient;
  Q tau;
  FrontLoad front;  // double support only
  PaperRows paper;  // paper_constraints only
};

class GaitNlp : public Ipopt::TNLP {
 public:
  GaitNlp(const StanceModel& model, const ProblemSpec& problem, NlpPoint initial);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L, Ipopt::Number* z_U,
                          Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac, Ipopt::Index* iRow,
                  Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m, const Ipopt::Number* lambda,
              bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  [[nodiscard]] const std::vector<double>& solution() const { return solution_.x; }
  [[nodiscard]] const NlpPoint& solution_point() const { return solution_; }
  [[nodiscard]] const Transcription& transcription() const { return t_; }
  [[nodiscard]] const ConstraintLayout& layout() const { return layout_; }
  // Constraint values and bounds at x (for the report of the worst violation).
  void constraints(const double* x, double* g) const;
  void constraint_bounds(double* g_l, double* g_u) const;
  [[nodiscard]] double objective(const double* x) const;

 private:
  // Calls emit(row, column, value) for every structural non-zero, in one fixed order.
  template <class Emit>
  void jacobian_entries(const double* x, Emit&& emit) const;
  // Node k's variables: (q, q', q''), then the rear sole's force in double support; and where they sit in x.
  [[nodiscard]] NodeVariables node_variables(const double* x, int k) const;
  [[nodiscard]] int column(int k, int j) const;
  // The weight of its objective term is the quadrature weight at `timing` (its share of the step).
  [[nodiscard]] NodeBlock node_block(int k, const NodeVariables& v, const StepTiming& timing) const;
  // The gradient with respect to node k's variables of node k's part of the Lagrangian.
  [[nodiscard]] NodeVariables node_lagrangian_gradient(int k, const NodeVariables& v, double obj_factor, const double* lambda,
                                                       const StepTiming& timing) const;
  // A free double-support time's row of the Lagrangian's Hessian: against node k's variables (its
  // objective term's weight and the collocation rows of the intervals beside it), and itself.
  [[nodiscard]] NodeVariables double_support_time_hessian(int k, const double* x, double obj_factor, const double* lambda,
                                                          const StepTiming& timing) const;
  [[nodiscard]] double double_support_time_curvature(const double* x, const double* lambda, const StepTiming& timing) const;

  StanceModel model_;
  ProblemSpec problem_;
  Transcription t_;
  ConstraintLayout layout_;
  std::vector<double> zmp_reference_;  // at each node, with paper_constraints
  NlpPoint initial_, solution_;
  int nonzeros_ = 0, hessian_nonzeros_ = 0;
};

}  // namespace biped
