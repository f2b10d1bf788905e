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
// Quintic from (p0, v0, a0) at t = 0 to (p1, v1, a1) at t = duration.
class Quintic {
 public:
  Quintic(const Profile& start, const Profile& end, double duration);
  [[nodiscard]] Profile at(double t) const;

 private:
  std::array<double, 6> c_{};
};

}  // namespace biped
