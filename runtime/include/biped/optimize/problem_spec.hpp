#pragma once
// What `biped optimize` is asked for (the problem file, runtime/config/optimize.yaml):
// one periodic step at a speed, with the limits the walk must keep. SI units, radians.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "biped/planning/gait_spec.hpp"

namespace biped {

// What the step minimises (optimize/step_objective.hpp has the formulas).
enum class Objective { torque_squared, cost_of_transport, zmp_margin };

// paper_constraints: true: the scripted gait's own constraints on top of the problem's (the
// stance knee straight all step, the rear knee's flexion alpha at lift-off, the whole reaction's
// centre of pressure on the paper's ZMP reference at every node, and the load free to jump onto
// the front sole at touch-down, as the paper's kappa-blend has it; docs/optimize.md).
// paper_lower_body: true: the scripted gait's lower body too (paper_lower_body.hpp).
struct PaperConstraints {
  bool on = false;
  bool lower_body = false;
  double alpha = 0;  // rad, the rear knee's flexion at lift-off
  ZmpShape zmp_shape = ZmpShape::smooth;
  double zmp_single_support_travel = 0;  // m, as the gait file's zmp_reference
};

// A decision variable held at a value (its bounds both the value).
struct VariablePin {
  int variable;
  double value;
};

struct ProblemSpec {
  std::string file;                      // where it was read (named in messages)
  double speed = 0;                      // m/s
  double step_length = 0;                // m, stance sole to swing sole at touch-down; the step period is step_length / speed
  double sole_length = 0;                // m, the stance sole, centred on the stance frame's origin
  double cop_margin = 0;                 // m, least distance of the centre of pressure to the sole's edge
  double swing_clearance = 0;            // m, swing sole height over the middle of the step
  double clearance_window = 0.5;         // fraction of the step, centred, in which the clearance is required
  double friction = 0;                   // Coulomb coefficient of the sole on the floor
  double normal_force_min = 0;           // N, least normal force on the stance sole
  std::array<double, 5> torque_limit{};  // N m (N for the racks d1), per full_ss coordinate
  std::array<double, 5> rate_limit{};    // rad/s (m/s for d1), per full_ss coordinate
  int nodes = 0;                         // collocation intervals over the step
  double double_support_fraction = 0;    // of the step, at its start (0: the load passes at touch-down); free: the middle of its bounds
  // double_support_fraction: {min: a, max: b}: the double-support time a decision variable within
  // [a, b] of the step period (the step's first double_support_intervals() intervals stretched or
  // shrunk together, single support's the other way); equal when the fraction is fixed
  double double_support_min = 0, double_support_max = 0;
  Objective objective = Objective::torque_squared;
  PaperConstraints paper;
  std::vector<VariablePin> pins;  // not in the file: paper_lower_body's, from the scripted gait (paper_lower_body.hpp)
  [[nodiscard]] double step_period() const { return step_length / speed; }
  [[nodiscard]] bool double_support_free() const { return double_support_max > double_support_min; }
  // Intervals of double support: the fraction of the nodes, rounded (the step's nodes are evenly spaced).
  [[nodiscard]] int double_support_intervals() const { return static_cast<int>(std::lround(double_support_fraction * nodes)); }
};

}  // namespace biped
