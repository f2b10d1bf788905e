#pragma once
// The robot's limits a planned step read from a file (io/plan_file.hpp) must keep before
// it is replayed, taken from the generated full_ss model where it emits them:
//   - the rack travels d1L, d1R (the rolling contacts soleL, soleR: d = R theta) within
//     half the sole: the gear touches its rack d1 ahead of the sole's centre, and the
//     rack is the sole (the model file's contact length; the replay's sole is the gait
//     file's sole_length, the length passed here);
//   - the absolute angles th2L, th3, th2R within [-pi, pi] (beyond, a pose repeats);
//   - every limit of the model, limits(q) >= 0 (the knees bend one way only);
//   - kappa, the front sole's share of the load, within [0, 1];
//   - the swing sole where the chain puts it (soleR_position(q)): the step length is read from it;
//   - between two rows, the quintic through their q, q', q'' (what the replay follows)
//     keeps the rack travels and the angles in range: a rate or acceleration two rows
//     cannot hold is refused there.
#include <optional>
#include <string>

#include "biped/planning/walk.hpp"

namespace biped {

// One limit broken: the gait.csv column to blame, and which limit, by how much.
struct LimitBreak {
  std::string column, problem;
  bool at_next_row = false;  // between two rows: the column is the second row's
};

class PlanLimits {
 public:
  // sole_length: the soles the step is replayed on (m).
  PlanLimits(const ParameterSet& robot, double sole_length);

  // The first limit one row breaks. swing_in_frame: its swing sole is in the row's own frame
  // (step 0's rows; a later step's is shifted along the walk).
  [[nodiscard]] std::optional<LimitBreak> at_row(const WalkSample& s, bool swing_in_frame) const;
  // The first range the motion from row a to row b leaves (b.t > a.t).
  [[nodiscard]] std::optional<LimitBreak> between_rows(const WalkSample& a, const WalkSample& b) const;

 private:
  struct Excess {
    double value, by;  // the coordinate's value and how far it is out of range (> 0)
  };
  [[nodiscard]] std::optional<Excess> out_of_range(int coordinate, double value) const;
  [[nodiscard]] std::string range_text(int coordinate) const;

  FullConstants k_;
  double sole_length_;
};

}  // namespace biped
