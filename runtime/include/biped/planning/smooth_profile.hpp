#pragma once
// Smooth scalar profiles over a phase and their first two time derivatives.
#include <array>

namespace biped {

struct Profile {
  double value, rate, acceleration;
};

// Minimum-jerk step 0 -> 1 over tau in [0, 1] (zero rate and acceleration at both ends).
Profile min_jerk(double tau, double duration);
// The bump 64 tau^3 (1 - tau)^3: 0 at both ends with zero rate and acceleration, 1 at tau = 1/2.
Profile bump(double tau, double duration);
// Quintic from s = (p0, v0, a0) at t = 0 to e = (p1, v1, a1) at t = T.
class Quintic {
 public:
  Quintic(const Profile& s, const Profile& e, double T);
  [[nodiscard]] Profile at(double t) const;

 private:
  std::array<double, 6> c_{};
};

}  // namespace biped
