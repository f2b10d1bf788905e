#include "biped/io/gait_columns.hpp"

namespace biped {
namespace {
// The columns' joint names: the generated full_ss coordinates.
constexpr const auto& kJoints = bipedgen::paper_biped::full_ss::kCoordinateNames;

template <class Value>
GaitColumn numbers_of(const Walk& w, std::string name, Value value) {
  GaitColumn column{std::move(name), {}, {}};
  column.numbers.reserve(w.samples.size());
  for (const WalkSample& s : w.samples) column.numbers.push_back(value(s));
  return column;
}

// Five columns, prefix + joint name, from one joint vector of the sample.
void add_joints(std::vector<GaitColumn>& columns, const Walk& w, const std::string& prefix, Q WalkSample::*member) {
  for (int i = 0; i < 5; ++i) {
    columns.push_back(numbers_of(w, prefix + kJoints[i], [&](const WalkSample& s) { return (s.*member)(i); }));
  }
}
}  // namespace

std::vector<GaitColumn> gait_columns(const Walk& w) {
  std::vector<GaitColumn> columns;
  columns.push_back(numbers_of(w, "time", [](const WalkSample& s) { return s.t; }));
  columns.push_back(numbers_of(w, "step", [](const WalkSample& s) { return static_cast<double>(s.step); }));
  GaitColumn phase{"phase", {}, {}};
  for (const WalkSample& s : w.samples) phase.labels.emplace_back(s.phase == Phase::double_support ? "DS" : "SS");
  columns.push_back(std::move(phase));
  add_joints(columns, w, "q_", &WalkSample::q);
  add_joints(columns, w, "qd_", &WalkSample::qd);
  add_joints(columns, w, "qdd_", &WalkSample::qdd);
  columns.push_back(numbers_of(w, "x_zmp", [](const WalkSample& s) { return s.x_zmp; }));
  columns.push_back(numbers_of(w, "zmp_reference", [](const WalkSample& s) { return s.zmp_reference; }));
  columns.push_back(numbers_of(w, "kappa", [](const WalkSample& s) { return s.kappa; }));
  add_joints(columns, w, "tau_decoupled_", &WalkSample::tau_decoupled);
  add_joints(columns, w, "tau_coupled_", &WalkSample::tau_coupled);
  columns.push_back(numbers_of(w, "swing_x", [](const WalkSample& s) { return s.swing_x; }));
  columns.push_back(numbers_of(w, "swing_y", [](const WalkSample& s) { return s.swing_y; }));
  return columns;
}

}  // namespace biped
