// The batch evaluation (batch/batch_dynamics.hpp) against the scalar emitted dynamics() state by
// state, for every model and a count of states that leaves a remainder for the scalar tail; the
// pack's vectorised sin and cos against std::sin and std::cos.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "biped/batch/batch_dynamics.hpp"
#include "biped/io/parameter_file.hpp"

namespace {

// Largest |a - b| over one state's entries, relative to the largest |b| among them.
template <class M>
double relative_difference(const M& a, const M& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

template <class Traits, class Lane>
void check_against_scalar() {
  constexpr int N = Traits::dof;
  const biped::ParameterSet robot = biped::load_parameters(BIPED_ROBOT_FILE);
  const std::size_t n = 16 * biped::kLanes<Lane> + 3;  // packs, then a scalar tail of 3
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-1.0, 1.0), rate(-4.0, 4.0);
  const std::size_t per_coordinate = static_cast<std::size_t>(N) * n;
  std::vector<double> q(per_coordinate), qd(per_coordinate), H(N * per_coordinate), c(per_coordinate), G(per_coordinate);
  for (double& x : q) x = angle(rng);
  for (double& x : qd) x = rate(rng);
  const biped::BatchDynamics<Traits, Lane> batch(robot);
  batch(q, qd, H, c, G);
  const auto k = biped::constants_of<Traits>(robot);
  double worst = 0;
  for (std::size_t s = 0; s < n; ++s) {
    typename Traits::template Vector<double> qs, qds, cs, Gs, cb, Gb;
    typename Traits::template Matrix<double> Hs, Hb;
    for (int i = 0; i < N; ++i) {
      qs(i) = q[i * n + s], qds(i) = qd[i * n + s];
      cb(i) = c[i * n + s], Gb(i) = G[i * n + s];
      for (int j = 0; j < N; ++j) Hb(i, j) = H[(i * N + j) * n + s];
    }
    dynamics(k, qs, qds, Hs, cs, Gs);
    worst = std::max({worst, relative_difference(Hb, Hs), relative_difference(cb, cs), relative_difference(Gb, Gs)});
  }
  INFO(Traits::name << ", " << biped::kLanes<Lane> << " lanes: largest relative difference " << worst);
  CHECK(worst <= 1e-13);
}

}  // namespace

TEST_CASE("batch dynamics on the target's packs equals the scalar dynamics at every state, pack and tail", "[batch]") {
  // the packs whatever the default (BatchLane may be the scalar double on a 2-lane target)
  check_against_scalar<biped::StanceTorso, biped::Pack>();
  check_against_scalar<biped::Swing, biped::Pack>();
  check_against_scalar<biped::FullSingleSupport, biped::Pack>();
  check_against_scalar<biped::FullSingleSupport, biped::BatchLane>();  // and the default, whatever it is
}

TEST_CASE("batch dynamics refuses arrays whose sizes do not agree", "[batch]") {
  const biped::BatchDynamics<biped::Swing> batch(biped::load_parameters(BIPED_ROBOT_FILE));
  std::vector<double> q(10), qd(10), H(20), c(10), G(8);  // 5 states of 2 coordinates, but G for 4
  CHECK_THROWS_WITH(batch(q, qd, H, c, G), Catch::Contains("G 8") && Catch::Contains("for 5 states"));
}

TEST_CASE("the pack's sin and cos are within 2 ulp of std::sin and std::cos on the models' angles", "[batch]") {
  // the emitted code's angles: coordinates plus parameter offsets, well inside +-8 pi
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-8 * std::numbers::pi, 8 * std::numbers::pi);
  double worst_sin = 0, worst_cos = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    alignas(64) std::array<double, biped::kPackLanes> x{}, s{}, c{};
    for (double& v : x) v = angle(rng);
    biped::Pack p(x.data(), std::experimental::element_aligned);
    sin(p).copy_to(s.data(), std::experimental::element_aligned);
    cos(p).copy_to(c.data(), std::experimental::element_aligned);
    for (std::size_t l = 0; l < biped::kPackLanes; ++l) {
      // error in units of the last place of a value of magnitude 1 (sin and cos are at most 1)
      worst_sin = std::max(worst_sin, std::abs(s[l] - std::sin(x[l])) / std::numeric_limits<double>::epsilon());
      worst_cos = std::max(worst_cos, std::abs(c[l] - std::cos(x[l])) / std::numeric_limits<double>::epsilon());
    }
  }
  INFO("sin " << worst_sin << " ulp, cos " << worst_cos << " ulp");
  CHECK(worst_sin <= 2);
  CHECK(worst_cos <= 2);
}
