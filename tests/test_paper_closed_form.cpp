// The benchmark's hand-written peers (the paper's closed forms, with the
// misprints bipedgen verify found corrected: as printed, one sin/cos per
// distinct angle, and at their best, one sincos per absolute angle) must
// compute what the generated code computes, to 1e-12 relative: this also
// confirms the corrections by an independent route.
#include <catch2/catch.hpp>

#include <functional>
#include <map>
#include <random>
#include <string>

#include "bipedgen/paper_biped/stance_torso.hpp"
#include "bipedgen/paper_biped/swing.hpp"
#include "hand_written_peer.hpp"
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

// |x - reference| <= 1e-12 |reference| (Frobenius norms of the whole matrix or vector)
template <class A, class B>
bool relatively_equal(const A& x, const B& reference) {
  return (x - reference).norm() <= 1e-12 * reference.norm();
}

// Both peers' H, c, G against the generated model's, at 50 random robots and states
template <int N, class Generated, class AsPrinted, class AtBest>
void check_peers(const Generated& generated, const AsPrinted& as_printed, const AtBest& at_best) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const auto values = random_robot(rng);
    Eigen::Matrix<double, N, 1> q, qd;
    for (int i = 0; i < N; ++i) {
      q(i) = (i == 0 ? 0.1 : 1.0) * u(rng);  // d1 is a rack travel: tenths of the radius R
      qd(i) = u(rng);
    }
    Eigen::Matrix<double, N, N> Hg, H;
    Eigen::Matrix<double, N, 1> cg, Gg, c, G;
    generated(values, q, qd, Hg, cg, Gg);
    for (const auto& peer : {std::function(as_printed), std::function(at_best)}) {
      peer(values, q, qd, H, c, G);
      CHECK(relatively_equal(H, Hg));
      CHECK(relatively_equal(c, cg));
      CHECK(relatively_equal(G, Gg));
    }
  }
}

namespace st = bipedgen::paper_biped::stance_torso;
namespace sw = bipedgen::paper_biped::swing;
using Values = std::map<std::string, double>;

st::Params<double> stance_params(const Values& v) {
  return st::make_params<double>([&](const char* n) { return v.at(n); });
}
sw::Params<double> swing_params(const Values& v) {
  return sw::make_params<double>([&](const char* n) { return v.at(n); });
}
}  // namespace

TEST_CASE("the paper's corrected closed forms, as printed and at their best, equal the generated stance_torso", "[paper]") {
  check_peers<3>(
      [](const Values& v, const Eigen::Vector3d& q, const Eigen::Vector3d& qd, Eigen::Matrix3d& H, Eigen::Vector3d& c, Eigen::Vector3d& G) {
        st::dynamics(st::constants(stance_params(v)), st::Vector<double>(q), st::Vector<double>(qd), H, c, G);
      },
      [](const Values& v, const Eigen::Vector3d& q, const Eigen::Vector3d& qd, Eigen::Matrix3d& H, Eigen::Vector3d& c, Eigen::Vector3d& G) {
        bipedgen::paper::stance_dynamics(bipedgen::paper::stance_coefficients(stance_params(v)), q, qd, H, c, G);
      },
      [](const Values& v, const Eigen::Vector3d& q, const Eigen::Vector3d& qd, Eigen::Matrix3d& H, Eigen::Vector3d& c, Eigen::Vector3d& G) {
        bipedgen::hand::stance_dynamics(bipedgen::paper::stance_coefficients(stance_params(v)), q, qd, H, c, G);
      });
}

TEST_CASE("the paper's corrected closed forms, as printed and at their best, equal the generated swing", "[paper]") {
  check_peers<2>(
      [](const Values& v, const Eigen::Vector2d& q, const Eigen::Vector2d& qd, Eigen::Matrix2d& H, Eigen::Vector2d& c, Eigen::Vector2d& G) {
        sw::dynamics(sw::constants(swing_params(v)), sw::Vector<double>(q), sw::Vector<double>(qd), H, c, G);
      },
      [](const Values& v, const Eigen::Vector2d& q, const Eigen::Vector2d& qd, Eigen::Matrix2d& H, Eigen::Vector2d& c, Eigen::Vector2d& G) {
        bipedgen::paper::swing_dynamics(bipedgen::paper::swing_coefficients(swing_params(v)), q, qd, H, c, G);
      },
      [](const Values& v, const Eigen::Vector2d& q, const Eigen::Vector2d& qd, Eigen::Matrix2d& H, Eigen::Vector2d& c, Eigen::Vector2d& G) {
        bipedgen::hand::swing_dynamics(bipedgen::paper::swing_coefficients(swing_params(v)), q, qd, H, c, G);
      });
}
