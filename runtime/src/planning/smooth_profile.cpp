#include "biped/planning/smooth_profile.hpp"

namespace biped {

Profile min_jerk(double tau, double duration) {
  const double t2 = tau * tau, t3 = t2 * tau;
  return {t3 * (10 - 15 * tau + 6 * t2), 30 * t2 * (1 - tau) * (1 - tau) / duration,
          60 * tau * (1 - tau) * (1 - 2 * tau) / (duration * duration)};
}

Profile bump(double tau, double duration) {
  const double u = 1 - tau;
  // f = 64 t^3 u^3, f' = 192 t^2 u^2 (u - t), f'' = 192 t u (u^2 - 3 t u + t^2) * ... (expanded below)
  const double f = 64 * tau * tau * tau * u * u * u;
  const double df = 192 * tau * tau * u * u * (u - tau);
  const double ddf = 384 * tau * u * (u * u - 3 * tau * u + tau * tau);
  return {f, df / duration, ddf / (duration * duration)};
}

Quintic::Quintic(const Profile& s, const Profile& e, double T) {
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  c_[0] = s.value;
  c_[1] = s.rate;
  c_[2] = s.acceleration / 2;
  const double d0 = e.value - (c_[0] + c_[1] * T + c_[2] * T2);
  const double d1 = e.rate - (c_[1] + 2 * c_[2] * T);
  const double d2 = e.acceleration - 2 * c_[2];
  c_[3] = (10 * d0 - 4 * d1 * T + 0.5 * d2 * T2) / T3;
  c_[4] = (-15 * d0 + 7 * d1 * T - d2 * T2) / T4;
  c_[5] = (6 * d0 - 3 * d1 * T + 0.5 * d2 * T2) / T5;
}

Profile Quintic::at(double t) const {
  const double p = ((((c_[5] * t + c_[4]) * t + c_[3]) * t + c_[2]) * t + c_[1]) * t + c_[0];
  const double v = (((5 * c_[5] * t + 4 * c_[4]) * t + 3 * c_[3]) * t + 2 * c_[2]) * t + c_[1];
  const double a = ((20 * c_[5] * t + 12 * c_[4]) * t + 6 * c_[3]) * t + 2 * c_[2];
  return {p, v, a};
}

}  // namespace biped
