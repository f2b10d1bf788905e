#pragma once
// biped passive: the compass gait's passive walk down a slope (docs/passive.md).
//
// The stance phase is the generated single_support view with no torque, H q'' + c + G = 0,
// integrated by SUNDIALS CVODE in the model's own frame: angles from the vertical (gravity), the
// stance foot at the origin. The slope is the ground turned, not gravity: a line through the
// stance foot descending towards +x at the slope angle. CVODE's root finding locates heel strike,
// the swing foot reaching that line while in front of the stance foot; there the floating view's
// generated impact_and_swap gives the next step's start.
//
// The section is just after heel strike, where both feet are on the slope. Its state is
// x = (q, q') of single_support; the constraint (the swing foot on the slope) fixes the last
// coordinate (th_sw) from the others, so the stride map is taken on the reduced state
// z = (q without its last coordinate, q'): 3-D for the compass gait. The period-one gait is
// Newton's solution of P(z) - z = 0 with dP/dz by central differences of P (Richardson-extrapolated).
#include <Eigen/Core>
#include <array>
#include <complex>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bipedgen/compass_gait/floating.hpp"
#include "bipedgen/compass_gait/single_support.hpp"

namespace biped::passive {

namespace stance_view = bipedgen::compass_gait::single_support;
namespace impact_view = bipedgen::compass_gait::floating;
using Params = bipedgen::compass_gait::Params<double>;

inline constexpr int kDof = stance_view::Traits::dof;
inline constexpr int kState = 2 * kDof;
inline constexpr int kSection = kState - 1;  // the section's state less the constrained coordinate
using State = Eigen::Matrix<double, kState, 1>;
using Section = Eigen::Matrix<double, kSection, 1>;

struct Options {
  double rtol = 1e-12;              // CVODE's relative tolerance
  double atol = 1e-12;              // and absolute (rad, rad/s)
  double newton_tolerance = 1e-10;  // max |P(z) - z| at the solution
  int newton_iterations = 30;
  double difference_step = 1e-4;  // the central differences of P (at h and h/2, Richardson-extrapolated)
};

// One step from a section state: the state before the impact, after it (the next section state),
// the step's time and the vector from the old stance foot to the new one (model frame).
struct Step {
  State before, after;
  double period = 0;
  Eigen::Vector2d foot_step = Eigen::Vector2d::Zero();
  Eigen::Vector2d impulse = Eigen::Vector2d::Zero();  // on the robot at the struck foot, N s, model frame
  double impulse_normal = 0;                          // its component along the slope's normal (> 0: the slope pushes)
  double liftoff_speed = 0;  // the new swing foot's speed away from the slope just after (< 0: a double impact, not modelled)
};

// A sample of one step (gait.csv): time and state.
struct Sample {
  double t = 0;
  State x;
};

struct Gait {
  double slope = 0;                                    // rad
  double slope_deg = 0;                                // as asked for (biped passive sets it: no round trip through radians)
  State fixed_point;                                   // just after heel strike
  double step_period = 0, step_length = 0, speed = 0;  // s, m along the slope, m/s
  std::vector<std::complex<double>> eigenvalues;       // of dP/dz, by modulus (largest first), then re, im
  bool stable = false;
  int iterations = 0;
  double residual = 0;  // max |P(z) - z|
  std::vector<Sample> samples;
  Step step;
};

class Walker {
 public:
  Walker(const Params& p, double slope_rad, Options options = {});

  // The full section state from the reduced one: the last coordinate from the swing foot on the slope.
  [[nodiscard]] State section_state(const Section& z) const;
  [[nodiscard]] static Section reduce(const State& x);

  // One step; nullopt (with why) when there is no heel strike (a fall, or none in the time limit).
  // With samples: the state every sample_period from the start, and at the heel strike.
  [[nodiscard]] std::optional<Step> step(const State& x, std::string* why = nullptr, std::vector<Sample>* samples = nullptr,
                                         double sample_period = 0) const;

  // Newton from the guess; nullopt (with why) when it does not converge.
  [[nodiscard]] std::optional<Gait> solve(const Section& guess, std::string* why = nullptr) const;

  [[nodiscard]] double slope() const { return slope_; }
  // The default start: a few guesses tried in turn (docs/passive.md).
  [[nodiscard]] std::vector<Section> default_guesses() const;

 private:
  [[nodiscard]] std::optional<Section> stride(const Section& z, std::string* why) const;
  [[nodiscard]] std::optional<Eigen::Matrix<double, kSection, kSection>> stride_jacobian(const Section& z, std::string* why) const;

  Params p_;
  stance_view::Constants<double> ks_;
  impact_view::Constants<double> kf_;
  double slope_;
  Options options_;
  double length_scale_;  // the robot's size: the farthest named point from the stance foot at q = 0
  double time_scale_;    // sqrt(length / g)
};

// The coordinate names (Traits), and the rates' ("th_st_dot").
std::vector<std::string> state_names();

// "FROM:TO:STEP" in degrees; an InputError naming the option otherwise.
std::vector<double> sweep_slopes(const std::string& range, const char* option);

}  // namespace biped::passive
