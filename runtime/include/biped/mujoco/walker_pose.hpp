#pragma once
// The paper's walk in the walker's floating coordinates: the base is the left
// sole (the floating view's base contact), the paper's coordinates of the
// physical legs follow it unchanged (the floating view's coordinates after
// the base are full_ss's, relative to the base's pitch). In right stance the
// base is the swing sole, placed by the floating view's own contact positions.
#include <string_view>

#include "biped/mujoco/floating_walker.hpp"
#include "biped/planning/state.hpp"

namespace biped {

inline constexpr int kBaseCoordinates = 3;  // base_x, base_y, base_pitch
static_assert(Floating::dof == kBaseCoordinates + Q::RowsAtCompileTime, "the floating view is full_ss on a free base");
static_assert(std::string_view(bipedgen::paper_biped::floating::kContactNames[0]) == "soleL" &&
                  std::string_view(bipedgen::paper_biped::floating::kContactNames[1]) == "soleR",
              "contact 0 is the left sole, contact 1 the right");

// The floating view's contact of a stance sole.
inline int stance_contact(bool left_stance) { return left_stance ? 0 : 1; }

// The paper's coordinates (physical legs) of a floating vector, and a floating vector of them on a still base.
inline Q joints_of(const FloatingQ& v) { return v.tail<Q::RowsAtCompileTime>(); }
inline FloatingQ on_still_base(const Q& joints) {
  FloatingQ v = FloatingQ::Zero();
  v.tail<Q::RowsAtCompileTime>() = joints;
  return v;
}

struct WalkerFrame {
  bool left_stance;  // the stance sole carries the chain (on the ground, flat)
  double sole_x;     // world x of the stance sole centre
};

// The state with the stance sole flat and still at (sole_x, 0), the legs at q, q'.
FloatingState walker_state(const FloatingConstants& k, const Q& q, const Q& qd, const WalkerFrame& frame);

// The floating accelerations for the legs' accelerations qdd at state s that keep the stance
// sole's point still (J q'' + J' q' = 0) and its pitch unaccelerated.
FloatingQ walker_acceleration(const FloatingConstants& k, const FloatingState& s, const Q& qdd, bool left_stance);

}  // namespace biped
