// The benchmark's hand-written peer (the paper's closed forms, with the
// misprints bipedgen verify found corrected) must compute what the generated
// code computes: this also confirms the corrections by an independent route.
#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <string>

#include "bipedgen/paper_biped/stance_torso.hpp"
#include "bipedgen/paper_biped/swing.hpp"
#include "paper_closed_form.hpp"

namespace {
std::map<std::string, double> random_robot(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.2, 2.0), a(-0.3, 0.3);
  std::map<std::string, double> v;
  for (const char* n : bipedgen::paper_biped::kParameterNames) v[n] = u(rng);
  v["beta"] = a(rng);
  v["g"] = 9.81;
  return v;
}
}  // namespace

TEST_CASE("the paper's corrected closed forms equal the generated stance_torso and swing", "[paper]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const auto values = random_robot(rng);
    const auto by_name = [&](const char* n) { return values.at(n); };
    {
      namespace st = bipedgen::paper_biped::stance_torso;
      const auto p = st::make_params<double>(by_name);
      const auto a = bipedgen::paper::stance_coefficients(p);
      const Eigen::Vector3d q(0.1 * u(rng), u(rng), u(rng)), qd(u(rng), u(rng), u(rng));
      Eigen::Matrix3d H, Hg;
      Eigen::Vector3d c, G, cg, Gg;
      bipedgen::paper::stance_dynamics(a, q, qd, H, c, G);
      st::dynamics(st::constants(p), st::Vector<double>(q), st::Vector<double>(qd), Hg, cg, Gg);
      CHECK((H - Hg).norm() < 1e-12 * Hg.norm());
      CHECK((c - cg).norm() < 1e-12 * (1 + cg.norm()));
      CHECK((G - Gg).norm() < 1e-12 * (1 + Gg.norm()));
    }
    {
      namespace sw = bipedgen::paper_biped::swing;
      const auto p = sw::make_params<double>(by_name);
      const auto b = bipedgen::paper::swing_coefficients(p);
      const Eigen::Vector2d q(0.1 * u(rng), u(rng)), qd(u(rng), u(rng));
      Eigen::Matrix2d H, Hg;
      Eigen::Vector2d c, G, cg, Gg;
      bipedgen::paper::swing_dynamics(b, q, qd, H, c, G);
      sw::dynamics(sw::constants(p), sw::Vector<double>(q), sw::Vector<double>(qd), Hg, cg, Gg);
      CHECK((H - Hg).norm() < 1e-12 * Hg.norm());
      CHECK((c - cg).norm() < 1e-12 * (1 + cg.norm()));
      CHECK((G - Gg).norm() < 1e-12 * (1 + Gg.norm()));
    }
  }
}
