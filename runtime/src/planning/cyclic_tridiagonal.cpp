#include "biped/planning/cyclic_tridiagonal.hpp"

#include <cmath>

namespace biped {
namespace {

// Thomas algorithm for the plain tridiagonal system with diagonal d.
bool thomas(const Eigen::VectorXd& a, const Eigen::VectorXd& d, const Eigen::VectorXd& c, const Eigen::VectorXd& r, Eigen::VectorXd& x,
            Eigen::VectorXd& scratch) {
  const Eigen::Index n = d.size();
  scratch.resize(n);
  x.resize(n);
  double pivot = d(0);
  if (std::abs(pivot) < 1e-300) return false;
  x(0) = r(0) / pivot;
  for (Eigen::Index i = 1; i < n; ++i) {
    scratch(i) = c(i - 1) / pivot;
    pivot = d(i) - a(i) * scratch(i);
    if (std::abs(pivot) < 1e-300) return false;
    x(i) = (r(i) - a(i) * x(i - 1)) / pivot;
  }
  for (Eigen::Index i = n - 2; i >= 0; --i) x(i) -= scratch(i + 1) * x(i + 1);
  return true;
}

}  // namespace

bool solve_cyclic_tridiagonal(const Eigen::VectorXd& lower, const Eigen::VectorXd& diag, const Eigen::VectorXd& upper,
                              const Eigen::VectorXd& rhs, Eigen::VectorXd& x) {
  CyclicTridiagonalSolver solver;
  return solver.solve(lower, diag, upper, rhs, x);
}

bool CyclicTridiagonalSolver::solve(const Eigen::VectorXd& lower, const Eigen::VectorXd& diag, const Eigen::VectorXd& upper,
                                    const Eigen::VectorXd& rhs, Eigen::VectorXd& x) {
  const Eigen::Index n = diag.size();
  // corners: A(0, n-1) = lower(0), A(n-1, 0) = upper(n-1); A = T + u v^T with
  // u = (gamma, 0, .., 0, upper(n-1)), v = (1, 0, .., 0, lower(0) / gamma)
  const double alpha = upper(n - 1), beta = lower(0);
  const double gamma = -diag(0);
  d_ = diag;
  d_(0) -= gamma;
  d_(n - 1) -= alpha * beta / gamma;
  u_.setZero(n);
  u_(0) = gamma;
  u_(n - 1) = alpha;
  if (!thomas(lower, d_, upper, rhs, y_, scratch_) || !thomas(lower, d_, upper, u_, z_, scratch_)) return false;
  const double vy = y_(0) + beta / gamma * y_(n - 1), vz = z_(0) + beta / gamma * z_(n - 1);
  if (std::abs(1 + vz) < 1e-300) return false;
  x = y_ - (vy / (1 + vz)) * z_;
  return true;
}

}  // namespace biped
