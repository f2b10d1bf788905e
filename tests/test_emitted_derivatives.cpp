// The derivatives the generator emits for the optimiser (inverse-dynamics
// Jacobians, the ground reaction's Jacobian, the sole's velocity Jacobian)
// against two independent routes: Eigen's forward-mode AutoDiffScalar over the
// templated functions, and central differences of the double functions.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <map>
#include <random>
#include <string>
#include <type_traits>
#include <unsupported/Eigen/AutoDiff>

#include "bipedgen/paper_biped/full_ss.hpp"
#include "bipedgen/paper_biped/stance_torso.hpp"
#include "bipedgen/paper_biped/swing.hpp"

using namespace bipedgen::paper_biped;

namespace {

// beta != 0 so that every term of the shank angle is exercised.
const std::map<std::string, double>& robot() {
  static const std::map<std::string, double> values{{"m0", 0.4},  {"m1", 1.2},  {"m2", 2.0},    {"m", 1.5},  {"m3", 12.0}, {"I1", 0.016},
                                                    {"I2", 0.03}, {"I3", 0.36}, {"b1", 0.22},   {"b2", 0.2}, {"b3", 0.3},  {"l1", 0.4},
                                                    {"l2", 0.42}, {"R", 0.1},   {"beta", 0.05}, {"g", 9.81}};
  return values;
}

double body_mass(const std::string& body) {
  static const std::map<std::string, std::string> mass{{"shankL", "m1"}, {"thighL", "m2"}, {"hipmass", "m"}, {"torso", "m3"},
                                                       {"thighR", "m2"}, {"shankR", "m1"}, {"footR", "m0"}};
  return robot().at(mass.at(body));
}

// A model is named by its Traits; its functions are found by argument-dependent lookup on its Constants.
template <class T, class S>
typename T::template Constants<S> constants_of() {
  return T::constants(make_params<S>([](const char* n) { return S(robot().at(n)); }));
}

// A random state z = (q, q', q'') of n coordinates each, angles within +-0.5 rad.
template <int N>
Eigen::Matrix<double, 3 * N, 1> random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Eigen::Matrix<double, 3 * N, 1> z;
  for (int i = 0; i < 3 * N; ++i) z(i) = (i < 2 * N ? 1.0 : 4.0) * u(rng);
  return z;
}

template <int N>
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 3 * N, 1>>;

// The state as AutoDiff variables seeded with the unit directions.
template <int N>
Eigen::Matrix<AD<N>, 3 * N, 1> seeded(const Eigen::Matrix<double, 3 * N, 1>& z) {
  Eigen::Matrix<AD<N>, 3 * N, 1> out;
  for (int i = 0; i < 3 * N; ++i) out(i) = AD<N>(z(i), 3 * N, i);
  return out;
}

// Rows: outputs of f; columns: d/dz by AutoDiff.
template <int N, int M, class F>
Eigen::Matrix<double, M, 3 * N> autodiff_jacobian(const F& f, const Eigen::Matrix<double, 3 * N, 1>& z) {
  const Eigen::Matrix<AD<N>, M, 1> y = f(seeded<N>(z));
  Eigen::Matrix<double, M, 3 * N> J;
  for (int r = 0; r < M; ++r) J.row(r) = y(r).derivatives().transpose();
  return J;
}

template <int N, int M, class F>
Eigen::Matrix<double, M, 3 * N> central_differences(const F& f, const Eigen::Matrix<double, 3 * N, 1>& z) {
  const double h = 1e-6;
  Eigen::Matrix<double, M, 3 * N> J;
  for (int j = 0; j < 3 * N; ++j) {
    Eigen::Matrix<double, 3 * N, 1> up = z, down = z;
    up(j) += h;
    down(j) -= h;
    J.col(j) = (f(up) - f(down)) / (2 * h);
  }
  return J;
}

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / (1 + b.norm()); }

// A model function of (constants, q, q', q'') as a function of the stacked state z, for any scalar.
template <class T, class Call>
auto of_state(Call call) {
  return [call](const auto& z) {
    using S = typename std::decay_t<decltype(z)>::Scalar;
    constexpr int n = T::dof;
    using V = typename T::template Vector<S>;
    return call(constants_of<T, S>(), V(z.template head<n>()), V(z.template segment<n>(n)), V(z.template tail<n>())).eval();
  };
}

// The emitted Jacobian against AutoDiff (to rounding) and central differences (to their truncation error).
template <int N, int M, class F>
void check_both_routes(const Eigen::Matrix<double, M, 3 * N>& emitted, const F& f, const Eigen::Matrix<double, 3 * N, 1>& z) {
  CHECK(relative(emitted, autodiff_jacobian<N, M>(f, z)) < 1e-13);
  CHECK(relative(emitted, central_differences<N, M>(f, z)) < 1e-7);
}

template <class T>
void check_inverse_dynamics_jacobians() {
  constexpr int n = T::dof;
  std::mt19937 rng(11);
  const auto k = constants_of<T, double>();
  const auto f =
      of_state<T>([](const auto& kk, const auto& q, const auto& qd, const auto& qdd) { return inverse_dynamics(kk, q, qd, qdd); });
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix<double, 3 * n, 1> z = random_state<n>(rng);
    const typename T::template Vector<double> q = z.template head<n>(), qd = z.template segment<n>(n), qdd = z.template tail<n>();
    typename T::template Vector<double> tau;
    typename T::template Matrix<double> tau_q, tau_qd;
    inverse_dynamics_jacobians(k, q, qd, qdd, tau, tau_q, tau_qd);
    Eigen::Matrix<double, n, 3 * n> emitted;
    emitted << tau_q, tau_qd, H(k, q);
    INFO("trial " << trial);
    CHECK(relative(tau, inverse_dynamics(k, q, qd, qdd)) < 1e-14);
    check_both_routes<n, n>(emitted, f, z);
  }
}

template <class T>
void check_ground_reaction_jacobian() {
  constexpr int n = T::dof;
  std::mt19937 rng(12);
  const auto k = constants_of<T, double>();
  const auto f =
      of_state<T>([](const auto& kk, const auto& q, const auto& qd, const auto& qdd) { return ground_reaction(kk, q, qd, qdd); });
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix<double, 3 * n, 1> z = random_state<n>(rng);
    const typename T::template Vector<double> q = z.template head<n>(), qd = z.template segment<n>(n), qdd = z.template tail<n>();
    const Eigen::Matrix<double, 3, 3 * n> emitted = ground_reaction_jacobian(k, q, qd, qdd);
    const Eigen::Matrix<double, 3, 1> reaction = ground_reaction(k, q, qd, qdd);
    INFO("trial " << trial);
    // the reaction itself, by independent routes: Newton on the COM accelerations, and the emitted ZMP
    const auto acc = com_accelerations(k, q, qd, qdd);
    double fx = 0;
    for (int b = 0; b < T::bodies; ++b) fx += body_mass(T::body_names[b]) * acc(0, b);
    CHECK(reaction(0) == Approx(fx).epsilon(1e-12).margin(1e-12));
    CHECK(reaction(1) == Approx(zmp_vertical_force(k, q, qd, qdd)).epsilon(1e-13));
    CHECK(reaction(2) / reaction(1) == Approx(x_zmp(k, q, qd, qdd)).epsilon(1e-11));
    check_both_routes<n, 3>(emitted, f, z);
  }
}

}  // namespace

TEST_CASE("emitted d tau/dq, d tau/dq' (and H) equal AutoDiff and central differences", "[derivatives]") {
  check_inverse_dynamics_jacobians<stance_torso::Traits>();
  check_inverse_dynamics_jacobians<swing::Traits>();
  check_inverse_dynamics_jacobians<full_ss::Traits>();
}

TEST_CASE("emitted ground reaction and its Jacobian equal Newton's, AutoDiff and central differences", "[derivatives]") {
  check_ground_reaction_jacobian<stance_torso::Traits>();
  check_ground_reaction_jacobian<full_ss::Traits>();
}

// The sole's velocity v = J(q) q': dv/dq emitted, dv/dq' = J.
template <class S>
full_ss::Point<S> sole_velocity(const Eigen::Matrix<S, 2 * full_ss::kDof, 1>& x) {
  const auto k = constants_of<full_ss::Traits, S>();
  const full_ss::Vector<S> q = x.template head<full_ss::kDof>(), qd = x.template tail<full_ss::kDof>();
  return full_ss::soleR_jacobian(k, q) * qd;
}

TEST_CASE("emitted velocity Jacobian of the swing sole equals AutoDiff and central differences", "[derivatives]") {
  constexpr int n = full_ss::kDof;
  using AD2 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 2 * n, 1>>;
  std::mt19937 rng(13);
  const auto k = constants_of<full_ss::Traits, double>();
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix<double, 2 * n, 1> x = random_state<n>(rng).head<2 * n>();
    const full_ss::Vector<double> q = x.head<n>(), qd = x.tail<n>();
    Eigen::Matrix<double, 2, 2 * n> emitted;
    emitted << full_ss::soleR_velocity_jacobian(k, q, qd), full_ss::soleR_jacobian(k, q);
    Eigen::Matrix<AD2, 2 * n, 1> xa;
    for (int i = 0; i < 2 * n; ++i) xa(i) = AD2(x(i), 2 * n, i);
    const full_ss::Point<AD2> v = sole_velocity<AD2>(xa);
    Eigen::Matrix<double, 2, 2 * n> by_autodiff, by_differences;
    for (int r = 0; r < 2; ++r) by_autodiff.row(r) = v(r).derivatives().transpose();
    const double h = 1e-6;
    for (int j = 0; j < 2 * n; ++j) {
      Eigen::Matrix<double, 2 * n, 1> up = x, down = x;
      up(j) += h;
      down(j) -= h;
      by_differences.col(j) = (sole_velocity<double>(up) - sole_velocity<double>(down)) / (2 * h);
    }
    INFO("trial " << trial);
    CHECK(relative(emitted, by_autodiff) < 1e-13);
    CHECK(relative(emitted, by_differences) < 1e-7);
    // and J' q' = d(J q')/dq q', the emitted acceleration term, by the same derivative
    CHECK(relative(full_ss::soleR_velocity_jacobian(k, q, qd) * qd, full_ss::soleR_jacobian_dot_qd(k, q, qd)) < 1e-13);
  }
}

// The sole's acceleration a = J(q) q'' + J'(q, q') q', held at zero in double support.
template <class S>
full_ss::Point<S> sole_acceleration(const Eigen::Matrix<S, 3 * full_ss::kDof, 1>& x) {
  constexpr int n = full_ss::kDof;
  const auto k = constants_of<full_ss::Traits, S>();
  const full_ss::Vector<S> q = x.template head<n>(), qd = x.template segment<n>(n), qdd = x.template tail<n>();
  return full_ss::soleR_jacobian(k, q) * qdd + full_ss::soleR_jacobian_dot_qd(k, q, qd);
}

TEST_CASE("emitted acceleration Jacobian of the swing sole equals AutoDiff and central differences", "[derivatives]") {
  constexpr int n = full_ss::kDof;
  using AD3 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 3 * n, 1>>;
  std::mt19937 rng(17);
  const auto k = constants_of<full_ss::Traits, double>();
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix<double, 3 * n, 1> x = random_state<n>(rng);
    const Eigen::Matrix<double, 2, 3 * n> emitted =
        full_ss::soleR_acceleration_jacobian<double>(k, x.head<n>(), x.segment<n>(n), x.tail<n>());
    Eigen::Matrix<AD3, 3 * n, 1> xa;
    for (int i = 0; i < 3 * n; ++i) xa(i) = AD3(x(i), 3 * n, i);
    const full_ss::Point<AD3> a = sole_acceleration<AD3>(xa);
    Eigen::Matrix<double, 2, 3 * n> by_autodiff, by_differences;
    for (int r = 0; r < 2; ++r) by_autodiff.row(r) = a(r).derivatives().transpose();
    const double h = 1e-6;
    for (int j = 0; j < 3 * n; ++j) {
      Eigen::Matrix<double, 3 * n, 1> up = x, down = x;
      up(j) += h;
      down(j) -= h;
      by_differences.col(j) = (sole_acceleration<double>(up) - sole_acceleration<double>(down)) / (2 * h);
    }
    INFO("trial " << trial);
    CHECK(relative(emitted, by_autodiff) < 1e-13);
    CHECK(relative(emitted, by_differences) < 1e-7);
  }
}
