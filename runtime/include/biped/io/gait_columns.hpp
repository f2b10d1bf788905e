#pragma once
// The planned walk as named columns, one value per sample: the columns of
// gait.csv (time, step, phase, q_*, qd_*, qdd_*, x_zmp, zmp_reference, kappa,
// tau_decoupled_*, tau_coupled_*, swing_x, swing_y), for the CSV writer and
// for anything that wants the walk as arrays (the Python module).
#include <string>
#include <vector>

#include "biped/planning/walk.hpp"

namespace biped {

struct GaitColumn {
  std::string name;
  std::vector<double> numbers;      // one per sample, unless the column is text
  std::vector<std::string> labels;  // text columns (phase: "DS" or "SS"), else empty
  [[nodiscard]] bool is_text() const { return !labels.empty(); }
};

std::vector<GaitColumn> gait_columns(const Walk& walk);

}  // namespace biped
