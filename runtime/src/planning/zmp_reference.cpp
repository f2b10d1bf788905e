#include "biped/planning/zmp_reference.hpp"

#include <algorithm>
#include <cmath>

#include "biped/planning/smooth_profile.hpp"

namespace biped {

double zmp_reference(const GaitSpec& g, double t) {
  const double half = g.zmp_single_support_travel / 2, Tds = g.double_support_time();
  // double support: from the rear sole (where single support of the last step ended) to the front sole
  const double start = -g.step_length + half, end = -half;
  if (t < Tds) {
    const double tau = t / Tds;
    const double s = g.zmp_shape == ZmpShape::smooth ? min_jerk(tau, Tds).value : tau;
    return start + (end - start) * s;
  }
  const double tau = (t - Tds) / (g.step_period - Tds);
  const double s = g.zmp_shape == ZmpShape::smooth ? min_jerk(tau, g.step_period - Tds).value : tau;
  return -half + 2 * half * s;
}

double kappa(double x, double rear_x, bool double_support) {
  if (!double_support || x >= 0) return 1.0;  // at or beyond the front sole centre: it carries alone
  if (x <= rear_x) return 0.0;                // at or beyond the rear one
  const double x_left = std::abs(x), x_right = std::abs(x - rear_x);
  return x_right / (x_right + x_left);
}

}  // namespace biped
