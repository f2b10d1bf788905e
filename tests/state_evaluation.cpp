#include "state_evaluation.hpp"

namespace bipedgen::test {
using namespace GiNaC;

StateEvaluator::StateEvaluator(const RobotDescription& robot, const Mechanics& m, unsigned seed)
    : robot_(robot), mechanics_(m), ring_(*m.kinematics.ring), rng_(seed) {
  randomize_parameters();
}

void StateEvaluator::randomize_parameters() {
  std::uniform_real_distribution<double> positive(0.2, 2.0), angle(-0.3, 0.3);
  for (const Parameter& p : robot_.parameters) {
    const double v = p.kind == ParameterKind::angle ? angle(rng_) : positive(rng_);
    parameters_[p.symbol] = p.name == "g" ? 9.81 : v;
  }
}

State StateEvaluator::random_state() {
  const long n = static_cast<long>(mechanics_.dof());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (long i = 0; i < n; ++i) {
    s.q(i) = u(rng_);
    s.qd(i) = 2 * u(rng_);
    s.qdd(i) = 3 * u(rng_);
  }
  return s;
}

double StateEvaluator::value(const ex& ring_polynomial, const State& s) const {
  exmap values = parameters_;
  const auto& q = mechanics_.kinematics.q;
  for (size_t i = 0; i < q.size(); ++i) {
    values[q[i].q] = s.q(static_cast<long>(i));
    values[q[i].qd] = s.qd(static_cast<long>(i));
    values[q[i].qdd] = s.qdd(static_cast<long>(i));
  }
  const ex v = evalf(ring_.to_trig(ring_polynomial).subs(values).subs(values));
  if (!is_a<numeric>(v)) throw std::runtime_error("not numeric after substitution: " + std::to_string(v.nops()));
  return ex_to<numeric>(v).to_double();
}

double StateEvaluator::parameter(const char* name) const {
  return ex_to<numeric>(parameters_.at(robot_.parameter(name).symbol)).to_double();
}

Eigen::MatrixXd StateEvaluator::value(const matrix& m, const State& s) const {
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) out(i, j) = value(m(i, j), s);
  return out;
}

}  // namespace bipedgen::test
