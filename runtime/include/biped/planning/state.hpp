#pragma once
// The state types every stage of the runtime shares (the planner, the
// outputs, the MuJoCo replay), on the generated full_ss model: coordinates
// [d1L, th2L, th3, d1R, th2R] with L the stance (front) leg and R the rear /
// swing leg of a step, in the stance-foot frame.
#include <stdexcept>

#include "biped/planning/robot_parameters.hpp"
#include "bipedgen/common/input_error.hpp"
#include "bipedgen/paper_biped/full_ss.hpp"

namespace biped {

using Q = bipedgen::paper_biped::full_ss::Vector<double>;
using FullConstants = bipedgen::paper_biped::full_ss::Constants<double>;
// d1L, th2L, th3, d1R, th2R: the generated indices into Q.
using enum bipedgen::paper_biped::full_ss::coordinate::Index;

enum class Phase { double_support, single_support };

// The same state with the legs' roles exchanged (stance <-> rear / swing): the
// next step in its own frame, or the physical legs on odd steps.
Q swap_legs(const Q& v);
// The stance leg first ([d1L th2L] its own): the physical order when the left leg stands, else swapped.
// Its own inverse.
inline Q stance_first(const Q& v, bool left_stance) { return left_stance ? v : swap_legs(v); }

// The lengths the leg's closed-form geometry needs.
struct RobotGeometry {
  double R, beta, l1, l2;
};
RobotGeometry geometry_of(const ParameterSet& robot);

// A gait the robot cannot walk (a step out of reach, no balancing torso motion): the
// gait file asks for too much, so it is bad input (exit 2).
class UnreachableError : public bipedgen::InputError {
 public:
  explicit UnreachableError(const std::string& message) : InputError(message) {}
};

}  // namespace biped
