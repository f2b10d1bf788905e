// Double support on the closed chain (optimize/double_support_constraints.hpp): every row's
// Jacobian over the node's (q, q', q'', Fx, Fy, M), the load-transfer rows' and the zmp_margin
// term's gradient, against central differences of the values; each objective's double-support
// gradient against central differences of its cost; and the physics of the torques: they balance
// the motion with the rear sole's force through J^T (the power check: along the closed chain
// the force does no work, so the torques' power is the rate of the energy the generator derived).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "biped/io/parameter_file.hpp"
#include "biped/optimize/double_support_constraints.hpp"
#include "biped/optimize/step_objective.hpp"

namespace fs = bipedgen::paper_biped::full_ss;

namespace {

constexpr int kColumns = biped::kDoubleSupportColumns;
using Variables = Eigen::Matrix<double, kColumns, 1>;

biped::DoubleSupportState state_of(const Variables& v, double stabilisation) {
  return {{v.head<5>(), v.segment<5>(5), v.segment<5>(10)}, v.tail<3>(), stabilisation};
}

Variables random_variables(std::mt19937& rng, double R) {
  std::uniform_real_distribution<double> angle(-0.5, 0.5), rate(-3, 3), acceleration(-20, 20), force(-60, 60);
  Variables v;
  for (int i = 0; i < 5; ++i) v(i) = angle(rng), v(5 + i) = rate(rng), v(10 + i) = acceleration(rng);
  v(0) *= R, v(3) *= R;  // the racks d1 travel R theta
  v(15) = force(rng), v(16) = 100 + force(rng), v(17) = 0.05 * force(rng);
  return v;
}

struct Fixture {
  biped::StanceModel model = biped::stance_model_of(biped::load_parameters(BIPED_ROBOT_FILE));
  biped::ProblemSpec problem;
  Fixture() {
    problem.step_length = 0.4;
    problem.sole_length = 0.2;
    problem.cop_margin = 0.02;
    problem.friction = 0.7;
  }
};

// Central differences of f over the node's variables, column by column.
template <class F>
auto differences(const F& f, const Variables& v) {
  using Value = decltype(f(v));
  Eigen::Matrix<double, Value::RowsAtCompileTime, kColumns> out;
  for (int j = 0; j < kColumns; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(v(j)));
    Variables up = v, down = v;
    up(j) += h, down(j) -= h;
    out.col(j) = (f(up) - f(down)) / (2 * h);
  }
  return out;
}

}  // namespace

TEST_CASE("double support's rows and their Jacobian: central differences of the values", "[optimize][double_support]") {
  const Fixture f;
  std::mt19937 rng(11);
  const double w = 70;  // 1 / s, the stabilisation of 40 nodes over a 0.57 s step
  for (int trial = 0; trial < 20; ++trial) {
    const Variables v = random_variables(rng, f.model.R);
    const biped::DoubleSupportConstraints c = biped::double_support_constraints(f.model, f.problem, state_of(v, w));
    const auto rows = [&](const Variables& x) { return biped::double_support_constraints(f.model, f.problem, state_of(x, w)).value; };
    const auto front = [&](const Variables& x) {
      return biped::double_support_constraints(f.model, f.problem, state_of(x, w)).front.value;
    };
    const auto cop = [&](const Variables& x) {
      return Eigen::Matrix<double, 1, 1>(biped::double_support_constraints(f.model, f.problem, state_of(x, w)).cop_square);
    };
    INFO("trial " << trial);
    const auto by_differences = differences(rows, v);
    for (int r = 0; r < biped::kDoubleSupportRows; ++r) {
      INFO(biped::kDoubleSupportRowNames[static_cast<size_t>(r)]);
      CHECK((c.jacobian.row(r) - by_differences.row(r)).norm() <= 1e-6 * (1 + c.jacobian.row(r).norm()));
    }
    CHECK((c.front.jacobian - differences(front, v)).norm() <= 1e-6 * (1 + c.front.jacobian.norm()));
    CHECK((c.cop_square_gradient - differences(cop, v)).norm() <= 1e-6 * (1 + c.cop_square_gradient.norm()));
  }
}

TEST_CASE("double support's torques balance the motion with the rear sole's force, which does no work on the closed chain",
          "[optimize][double_support]") {
  const Fixture f;
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    Variables v = random_variables(rng, f.model.R);
    biped::DoubleSupportState x = state_of(v, 0);
    const fs::PointJacobian<double> J = fs::soleR_jacobian(f.model.k, x.s.q);
    // rates along the closed chain: J q' = 0
    x.s.qd -= J.transpose() * (J * J.transpose()).ldlt().solve(J * x.s.qd);
    const biped::DoubleSupportConstraints c = biped::double_support_constraints(f.model, f.problem, x);
    // power: tau . q' = dE/dt = q'^T (H q'' + c + G), the generated H, c, G (not the inverse dynamics' own emitted form)
    fs::Matrix<double> H;
    fs::Vector<double> cv, G;
    fs::dynamics(f.model.k, x.s.q, x.s.qd, H, cv, G);
    const double power = x.s.qd.dot(H * x.s.qdd + cv + G);
    INFO("trial " << trial);
    CHECK(c.tau.dot(x.s.qd) == Approx(power).margin(1e-9 * (1 + std::abs(power))));
    // and the force is there: off the chain the torques differ from single support's by J^T (Fx, Fy)
    const biped::Q single = fs::inverse_dynamics(f.model.k, x.s.q, x.s.qd, x.s.qdd);
    CHECK((single - c.tau - J.transpose() * x.rear_force.head<2>()).norm() < 1e-9 * (1 + single.norm()));
    CHECK((J.transpose() * x.rear_force.head<2>()).norm() > 1);
  }
}

TEST_CASE("each objective's double-support gradient equals central differences of its cost", "[optimize][double_support][objective]") {
  Fixture f;
  std::mt19937 rng(19);
  for (const biped::Objective objective :
       {biped::Objective::torque_squared, biped::Objective::cost_of_transport, biped::Objective::zmp_margin}) {
    f.problem.objective = objective;
    const auto cost = [&](const Variables& x) {
      const biped::DoubleSupportConstraints c = biped::double_support_constraints(f.model, f.problem, state_of(x, 0));
      return Eigen::Matrix<double, 1, 1>(biped::node_cost(f.problem, f.model, x.segment<5>(5), c.tau, c.cop_square));
    };
    for (int trial = 0; trial < 10; ++trial) {
      const Variables v = random_variables(rng, f.model.R);
      const biped::DoubleSupportConstraints c = biped::double_support_constraints(f.model, f.problem, state_of(v, 0));
      const Variables g =
          biped::node_cost_gradient<kColumns>(f.problem, f.model, v.segment<5>(5), c.tau, c.tau_jacobian, c.cop_square_gradient);
      const Variables by_differences = differences(cost, v).transpose();
      INFO(biped::objective_name(objective) << ", trial " << trial);
      CHECK((g - by_differences).norm() <= 1e-6 * (1 + g.norm()));
    }
  }
}
