// The optimiser's step re-checked by an independent engine: the torques
// `biped optimize` writes into gait.csv (the generated inverse dynamics) are
// what MuJoCo's own dynamics of the same robot need for that motion, node by
// node, and they keep the problem's torque limits.
#include <catch2/catch.hpp>

#include <filesystem>

#include "biped/io/parameter_file.hpp"
#include "biped/mujoco/mujoco_dynamics.hpp"
#include "optimized_step.hpp"

using namespace biped;

TEST_CASE("biped optimize's torques are MuJoCo's inverse dynamics of its motion, within the torque limits", "[mujoco][optimize]") {
  const auto dir = test::fresh_dir("biped_opt_mujoco_");
  const auto [problem, step] = test::optimize_bundled("optimize.yaml", dir);
  REQUIRE(step.nodes.size() == static_cast<size_t>(problem.nodes + 1));

  MujocoDynamics mujoco(mujoco_model(load_parameters(BIPED_ROBOT_FILE), "full_ss"));
  double worst = 0, scale = 0, limit_excess = -1e300;
  for (const WalkSample& s : step.nodes) {  // step 0: the left leg stands, the full_ss coordinates as they are
    const MujocoDynamics::Result m = mujoco.evaluate(s.q, s.qd);
    const Eigen::VectorXd tau = m.H * s.qdd + m.c + m.G;
    worst = std::max(worst, (tau - s.tau_coupled).cwiseAbs().maxCoeff());
    scale = std::max(scale, tau.cwiseAbs().maxCoeff());
    for (int i = 0; i < 5; ++i) limit_excess = std::max(limit_excess, std::abs(tau(i)) - problem.torque_limit[static_cast<size_t>(i)]);
  }
  CHECK(scale > 10);  // a real load: tens of N m
  CHECK(worst < 1e-9 * scale);
  CHECK(limit_excess < 1e-6);
  std::filesystem::remove_all(dir);
}
