#pragma once
// Solves a cyclic tridiagonal system in O(n): row i is
//   lower(i) x(i-1) + diag(i) x(i) + upper(i) x(i+1) = rhs(i), indices mod n,
// by the Thomas algorithm on the tridiagonal part and a Sherman-Morrison
// correction for the two corner entries. The periodic torso problem is such a
// system; Eigen's general SparseLU solves it too (the tests compare the two),
// but allocates and orders for a general pattern at every factorization.
#include <Eigen/Core>

namespace biped {

// Returns false when a pivot vanishes (the system is singular or needs pivoting).
bool solve_cyclic_tridiagonal(const Eigen::VectorXd& lower, const Eigen::VectorXd& diag, const Eigen::VectorXd& upper,
                              const Eigen::VectorXd& rhs, Eigen::VectorXd& x);

// The same, keeping its scratch vectors between solves of one size (no allocation after the first).
class CyclicTridiagonalSolver {
 public:
  bool solve(const Eigen::VectorXd& lower, const Eigen::VectorXd& diag, const Eigen::VectorXd& upper, const Eigen::VectorXd& rhs,
             Eigen::VectorXd& x);

 private:
  Eigen::VectorXd d_, scratch_, y_, z_, u_;
};

}  // namespace biped
