// Periodicity by a second route. The planner finds the torso's periodic motion by Newton on
// cyclic finite differences of the ZMP equation written with the generated zmp_split. Here the
// same physics is integrated forward in time instead: the torso's acceleration at each instant
// from the generated ZMP moment and vertical force (zmp_moment, zmp_vertical_force: not
// zmp_split), classical Runge-Kutta from the planned start state over the step, the lower body
// as planned. A periodic plan must come back to where it started, and follow the plan on the way.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/planning/generated_models.hpp"
#include "biped/planning/joint_torques.hpp"
#include "biped/planning/walk.hpp"
#include "biped/planning/zmp_reference.hpp"

using namespace biped;
namespace fs = bipedgen::paper_biped::full_ss;

namespace {

struct TorsoState {
  double theta, rate;
};

// The ZMP equation M - x_ref (F + m0 g) = 0 is affine in the torso's acceleration: two
// evaluations give it exactly.
class TorsoDynamics {
 public:
  TorsoDynamics(const Walk& walk, double foot_weight) : walk_(walk), foot_weight_(foot_weight) {}

  // sample i of the step (i = n is the next step's sample 0: the legs swapped, the same lower body)
  [[nodiscard]] double acceleration(size_t i, const TorsoState& x) const {
    const size_t n = walk_.step_lower_body.size();
    const LowerBodySample& l = walk_.step_lower_body[i % n];
    const double x_ref = zmp_reference(walk_.gait, l.t);
    const auto residual = [&](double th3_acc) {
      Q q = l.q, qd = l.qd, qdd = l.qdd;
      q(th3) = x.theta, qd(th3) = x.rate, qdd(th3) = th3_acc;
      return fs::zmp_moment(walk_.full, q, qd, qdd) - x_ref * (fs::zmp_vertical_force(walk_.full, q, qd, qdd) + foot_weight_);
    };
    const double r0 = residual(0), r1 = residual(1);
    return -r0 / (r1 - r0);
  }

 private:
  const Walk& walk_;
  double foot_weight_;
};

// Runge-Kutta 4 with a step of two samples, so that the midpoint is a planned sample.
std::vector<TorsoState> integrate(const TorsoDynamics& f, TorsoState x, size_t samples, double dt) {
  std::vector<TorsoState> path{x};
  const double h = 2 * dt;
  for (size_t i = 0; i + 2 <= samples; i += 2) {
    const auto derivative = [&](size_t at, const TorsoState& s) { return TorsoState{s.rate, f.acceleration(at, s)}; };
    const auto along = [](const TorsoState& s, const TorsoState& d, double step) {
      return TorsoState{s.theta + step * d.theta, s.rate + step * d.rate};
    };
    const TorsoState k1 = derivative(i, x);
    const TorsoState k2 = derivative(i + 1, along(x, k1, h / 2));
    const TorsoState k3 = derivative(i + 1, along(x, k2, h / 2));
    const TorsoState k4 = derivative(i + 2, along(x, k3, h));
    x.theta += h / 6 * (k1.theta + 2 * k2.theta + 2 * k3.theta + k4.theta);
    x.rate += h / 6 * (k1.rate + 2 * k2.rate + 2 * k3.rate + k4.rate);
    path.push_back(x);
  }
  return path;
}

struct Fixture {
  explicit Fixture(double sample_period = 0) {
    GaitSpec gait = load_gait(BIPED_GAIT_FILE);
    if (sample_period > 0) gait.sample_period = sample_period;
    walk = plan_walk(robot, gait);
  }
  ParameterSet robot = load_parameters(BIPED_ROBOT_FILE);
  Walk walk;
  TorsoDynamics dynamics{walk, torque_models(robot).foot_weight};
  [[nodiscard]] size_t samples() const { return walk.step_lower_body.size(); }
};

// How far the forward integration from the plan's start departs from the plan, and where it ends.
struct Departure {
  double off_plan = 0, theta_at_T = 0, rate_at_T = 0;
};

Departure departure(const Fixture& f) {
  const size_t n = f.samples();
  REQUIRE(n % 2 == 0);
  const TorsoTrajectory& plan = f.walk.torso;
  REQUIRE(plan.theta.size() == n + 1);
  const TorsoState start{plan.theta[0], plan.rate[0]};
  const std::vector<TorsoState> path = integrate(f.dynamics, start, n, f.walk.gait.sample_period);
  Departure d;
  for (size_t j = 0; j < path.size(); ++j) d.off_plan = std::max(d.off_plan, std::abs(path[j].theta - plan.theta[2 * j]));
  d.theta_at_T = std::abs(path.back().theta - start.theta);
  d.rate_at_T = std::abs(path.back().rate - start.rate);
  return d;
}

}  // namespace

TEST_CASE("integrated forward, the planned torso follows its plan and comes back to its start after one step", "[gait]") {
  // The plan's differences are second order in the sample period: so is its distance from the
  // continuous periodic motion. Halving the period must divide it by about four.
  const Departure coarse = departure(Fixture{}), fine = departure(Fixture{0.0005});
  WARN("torso integrated forward (1 ms / 0.5 ms samples): off the plan by "
       << coarse.off_plan << " / " << fine.off_plan << " rad; at T: theta " << coarse.theta_at_T << " / " << fine.theta_at_T
       << " rad, rate " << coarse.rate_at_T << " / " << fine.rate_at_T << " rad/s");
  CHECK(coarse.off_plan < 6e-4);  // docs/walk.md: 0.3 mrad at 1 ms
  CHECK(coarse.theta_at_T < 6e-4);
  CHECK(coarse.rate_at_T < 2e-3);
  CHECK(coarse.off_plan / fine.off_plan > 3);
  CHECK(coarse.theta_at_T / fine.theta_at_T > 3);
}

TEST_CASE("integrated forward from a start off the plan, the torso does not come back: the check has teeth", "[gait]") {
  const Fixture f;
  const TorsoTrajectory& plan = f.walk.torso;
  const TorsoState start{plan.theta[0] + 0.01, plan.rate[0]};
  const TorsoState end = integrate(f.dynamics, start, f.samples(), f.walk.gait.sample_period).back();
  CHECK(std::abs(end.theta - start.theta) + f.walk.gait.step_period * std::abs(end.rate - start.rate) > 1e-2);
}
