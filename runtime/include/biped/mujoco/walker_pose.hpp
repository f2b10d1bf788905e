#pragma once
// The paper's walk in the walker's coordinates: the base is the left sole
// (the floating view's base contact), the paper's coordinates of the physical
// legs follow it unchanged (the floating view's coordinates after the base
// are full_ss's, relative to the base's pitch), the tie (the right sole's pitch
// against the base's) is 0 along the plan. In right stance the base is the
// swing sole, placed by the floating view's own contact positions.
#include <string_view>

#include "biped/mujoco/floating_walker.hpp"
#include "biped/planning/state.hpp"

namespace biped {

inline constexpr int kBaseCoordinates = 3;  // base_x, base_y, base_pitch
inline constexpr int kTie = Floating::dof;  // the walker's coordinate of the right sole's tie
static_assert(Floating::dof == kBaseCoordinates + Q::RowsAtCompileTime, "the floating view is full_ss on a free base");
static_assert(std::string_view(bipedgen::paper_biped::floating::kContactNames[0]) == "soleL" &&
                  std::string_view(bipedgen::paper_biped::floating::kContactNames[1]) == "soleR",
              "contact 0 is the left sole (the base), contact 1 the right");

// The floating view's contact of a stance sole.
inline int stance_contact(bool left_stance) { return left_stance ? 0 : 1; }

// The paper's coordinates (physical legs) as the walker's after the base: relative to the base's pitch.
inline Q joints_of(const WalkerQ& v) { return v.segment<Q::RowsAtCompileTime>(kBaseCoordinates); }

// How the paper's coordinates move when the base turns by 1 with the legs' bodies still: the
// angles by -1, the racks by -R (a rolling shank's d1 = R (its angle - beta)).
Q base_turn(double R);

// The paper's coordinates from the vertical, as the paper has them with its soles flat: the
// walker's relative ones plus the base's pitch (of a state, or of rates or accelerations).
// Read so, a tipping stance sole does not move the coordinates the tracking law feeds back.
inline Q absolute_joints(const WalkerQ& v, double R) { return joints_of(v) - v(2) * base_turn(R); }

struct WalkerFrame {
  bool left_stance;  // the stance sole carries the chain (on the ground, flat)
  double sole_x;     // world x of the stance sole centre
};

// The state with the stance sole flat and still at (sole_x, 0), the legs at q, q', the tie at 0.
WalkerState walker_state(const FloatingConstants& k, const Q& q, const Q& qd, const WalkerFrame& frame);

// The walker's accelerations for the legs' absolute accelerations qdd (absolute_joints) and the
// tie's at state s that keep the stance sole's point still and its pitch unaccelerated.
WalkerQ walker_acceleration(const FloatingConstants& k, double R, const WalkerState& s, const Q& qdd, double tie_acceleration,
                            bool left_stance);

}  // namespace biped
