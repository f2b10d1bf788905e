// The O(n) cyclic tridiagonal solver against Eigen's general SparseLU.
#include <catch2/catch.hpp>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <random>

#include "biped/planning/cyclic_tridiagonal.hpp"

TEST_CASE("the cyclic tridiagonal solver agrees with Eigen's SparseLU", "[solver]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n : {3, 4, 10, 1400}) {
    Eigen::VectorXd lower(n), diag(n), upper(n), rhs(n), x;
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < n; ++i) {
      lower(i) = u(rng);
      upper(i) = u(rng);
      diag(i) = 3 + u(rng);  // diagonally dominant, like the torso's Newton system (the q'' term)
      rhs(i) = u(rng);
      t.emplace_back(i, (i + n - 1) % n, lower(i));
      t.emplace_back(i, i, diag(i));
      t.emplace_back(i, (i + 1) % n, upper(i));
    }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
    const Eigen::VectorXd reference = lu.solve(rhs);
    REQUIRE(biped::solve_cyclic_tridiagonal(lower, diag, upper, rhs, x));
    INFO("n = " << n);
    CHECK((x - reference).norm() < 1e-12 * (1 + reference.norm()));
    CHECK((A * x - rhs).norm() < 1e-12);
  }
}
