// The optimiser's objectives (optimize/step_objective.hpp): each node cost's gradient, which
// the solver's gradient and Hessian are built from, against central differences of the cost
// evaluated on the generated inverse dynamics alone (the gradient goes through its emitted
// Jacobians, the centre of pressure through the ground reaction's); and the smooth positive
// part against max(0, p).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "biped/io/parameter_file.hpp"
#include "biped/optimize/step_objective.hpp"

namespace fs = bipedgen::paper_biped::full_ss;

namespace {

using Node = Eigen::Matrix<double, biped::Transcription::kNodeVariables, 1>;

biped::NodeState state_of(const Node& z) { return {z.head<5>(), z.segment<5>(5), z.tail<5>()}; }

double cost_at(const biped::ProblemSpec& p, const biped::StanceModel& m, const Node& z) {
  const biped::NodeState s = state_of(z);
  // the centre of pressure from the generated ground reaction itself (the gradient uses its emitted Jacobian)
  const Eigen::Vector3d r = fs::ground_reaction(m.k, s.q, s.qd, s.qdd);
  const double x = r(2) / (r(1) + m.foot_weight);
  return biped::node_cost(p, m, s.qd, fs::inverse_dynamics(m.k, s.q, s.qd, s.qdd), x * x);
}

biped::NodeGradient gradient_at(const biped::ProblemSpec& p, const biped::StanceModel& m, const Node& z) {
  const biped::NodeState s = state_of(z);
  const biped::NodeTorque torque = biped::node_torque(m.k, s);
  return biped::node_cost_gradient(p, m, s.qd, torque.tau, torque.jacobian, biped::stance_cop_offset(m, s));
}

}  // namespace

TEST_CASE("each objective's node gradient equals central differences of its cost", "[optimize][objective]") {
  const biped::StanceModel model = biped::stance_model_of(biped::load_parameters(BIPED_ROBOT_FILE));
  biped::ProblemSpec problem;
  problem.step_length = 0.4;
  problem.sole_length = 0.2;  // zmp_margin measures the centre of pressure in half soles
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-0.5, 0.5), rate(-3, 3), acceleration(-20, 20);
  for (const biped::Objective objective :
       {biped::Objective::torque_squared, biped::Objective::cost_of_transport, biped::Objective::zmp_margin}) {
    problem.objective = objective;
    for (int trial = 0; trial < 20; ++trial) {
      Node z;
      for (int i = 0; i < 5; ++i) z(i) = angle(rng), z(5 + i) = rate(rng), z(10 + i) = acceleration(rng);
      z(0) *= model.R, z(3) *= model.R;  // the racks d1 travel R theta
      const biped::NodeGradient g = gradient_at(problem, model, z);
      biped::NodeGradient differences;
      for (int j = 0; j < z.size(); ++j) {
        const double h = 1e-6 * std::max(1.0, std::abs(z(j)));
        Node up = z, down = z;
        up(j) += h, down(j) -= h;
        differences(j) = (cost_at(problem, model, up) - cost_at(problem, model, down)) / (2 * h);
      }
      INFO(biped::objective_name(objective) << ", trial " << trial << "\n" << g.transpose() << "\n" << differences.transpose());
      CHECK((g - differences).norm() <= 1e-6 * (1 + g.norm()));
      CHECK(cost_at(problem, model, z) >= 0);
    }
  }
}

TEST_CASE("the smooth positive part is above max(0, p) by at most half the smoothing, and tends to it", "[optimize][objective]") {
  for (const double p : {-1e3, -10.0, -1.0, -0.1, 0.0, 0.05, 1.0, 10.0, 1e3}) {
    INFO("p = " << p);
    const double excess = biped::smooth_positive(p) - std::max(0.0, p);
    CHECK(excess >= 0);
    CHECK(excess <= biped::kPowerSmoothing / 2 + 1e-15);
  }
  const double far = 1e3 * biped::kPowerSmoothing, tail = biped::kPowerSmoothing / 4e3;  // e^2 / (4 |p|), to first order
  CHECK(biped::smooth_positive(far) - far == Approx(tail).epsilon(1e-5));
  CHECK(biped::smooth_positive(-far) == Approx(tail).epsilon(1e-5));
}

TEST_CASE("the cost of transport's scale is the whole robot's weight", "[optimize][objective]") {
  const biped::ParameterSet robot = biped::load_parameters(BIPED_ROBOT_FILE);
  const biped::StanceModel model = biped::stance_model_of(robot);
  // two legs of foot, shank and thigh, the hip mass and the torso
  const double mass =
      2 * (robot.values.at("m0") + robot.values.at("m1") + robot.values.at("m2")) + robot.values.at("m") + robot.values.at("m3");
  CHECK(model.weight == Approx(mass * robot.values.at("g")).epsilon(1e-14));
}
