// RABBIT's generated dynamics against MuJoCo's on the MJCF its header writes (both views: the
// stance foot pinned, and the free base at the stance foot): Lagrange in GiNaC against MuJoCo's
// recursive algorithms, at random states, for the bundled robot and for random ones.
#include <catch2/catch.hpp>

#include <random>

#include "biped/model/robot.hpp"
#include "biped/mujoco/mujoco_dynamics.hpp"
#include "bipedgen/rabbit/models.hpp"

namespace {

double scaled_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

template <class Traits>
double worst_error(const typename Traits::template Parameters<double>& p, std::mt19937& rng, int states) {
  Eigen::Matrix<double, Traits::qpos, Traits::dof> A;
  Eigen::Matrix<double, Traits::qpos, 1> b;
  Traits::qpos_map(p, A, b);
  biped::MujocoDynamics mj(biped::MujocoModel{Traits::name, Traits::mjcf(p), A, b});
  const auto k = Traits::constants(p);
  std::uniform_real_distribution<double> angle(-0.8, 0.8), rate(-3, 3);
  double worst = 0;
  for (int t = 0; t < states; ++t) {
    typename Traits::template Vector<double> q, qd;
    for (int i = 0; i < Traits::dof; ++i) q(i) = angle(rng), qd(i) = rate(rng);
    typename Traits::template Matrix<double> H;
    typename Traits::template Vector<double> c, G;
    dynamics(k, q, qd, H, c, G);
    const biped::MujocoDynamics::Result r = mj.evaluate(q, qd);
    worst = std::max({worst, scaled_error(r.H, H), scaled_error(r.c, c), scaled_error(r.G, G)});
  }
  return worst;
}

}  // namespace

TEST_CASE("RABBIT: MuJoCo's H, c, G on the generated MJCF equal the generated ones to 1e-12", "[mjcf][rabbit]") {
  namespace rabbit = bipedgen::rabbit;
  using Pinned = rabbit::single_support::Traits;
  using Floating = rabbit::floating::Traits;
  auto p = biped::load_robot<Pinned>(std::string(BIPED_CONFIG_DIR) + "/rabbit.yaml").p;
  std::mt19937 rng(11);
  double pinned = worst_error<Pinned>(p, rng, 200), floating = worst_error<Floating>(p, rng, 200);
  std::uniform_real_distribution<double> scale(0.5, 2.0);
  for (int robot = 0; robot < 5; ++robot) {  // other robots of the same shape
    rabbit::Params<double> q = p;
    for (double* v : {&q.m_torso, &q.I_torso, &q.c_torso, &q.m_femur, &q.I_femur, &q.l_femur, &q.m_tibia, &q.I_tibia, &q.l_tibia})
      *v *= scale(rng);
    q.c_femur = 0.3 * q.l_femur, q.c_tibia = 0.6 * q.l_tibia;
    pinned = std::max(pinned, worst_error<Pinned>(q, rng, 40));
    floating = std::max(floating, worst_error<Floating>(q, rng, 40));
  }
  WARN("RABBIT against MuJoCo, worst scaled error: single_support " << pinned << ", floating " << floating);
  CHECK(pinned < 1e-12);
  CHECK(floating < 1e-12);
}
