#include "biped/io/gait_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "biped/io/gait_columns.hpp"
#include "biped/io/gait_plots.hpp"
#include "bipedgen/common/atomic_file.hpp"
#include "bipedgen/common/number_format.hpp"

namespace biped {

namespace {
// The columns' joint names: the generated full_ss coordinates.
constexpr const auto& kJoints = bipedgen::paper_biped::full_ss::kCoordinateNames;

std::string number(double v) { return bipedgen::round_trip_or_nan(v); }

std::string gait_csv_header(const std::vector<GaitColumn>& columns) {
  std::ostringstream out;
  for (size_t c = 0; c < columns.size(); ++c) out << (c == 0 ? "" : ",") << columns[c].name;
  out << '\n';
  return out.str();
}
}  // namespace

nlohmann::ordered_json summary_json(const Walk& w) {
  const WalkSummary& s = w.summary;
  nlohmann::ordered_json j;
  j["zmp_margin_min"] = s.zmp_margin_min;
  j["torso_periodicity_residual"] = s.torso_periodicity_residual;
  j["swing_clearance_min"] = s.swing_clearance_min;
  j["knee_flexion_min"] = s.knee_flexion_min;
  j["continuity_jump_max"] = {{"q", s.q_jump_max}, {"qd", s.qd_jump_max}};
  nlohmann::ordered_json err;
  for (size_t i = 0; i < std::size(kJoints); ++i) err[kJoints[i]] = s.decoupling_torque_error[i];
  j["decoupling_torque_error"] = err;
  nlohmann::ordered_json blend;
  for (size_t i = 0; i < std::size(kJoints); ++i) blend[kJoints[i]] = s.blend_torque_error[i];
  j["kappa_blend_torque_error"] = blend;
  j["steps"] = s.steps;
  j["samples"] = s.samples;
  j["planning_ms_per_step"] = s.planning_ms_per_step;
  j["torso"] = {{"theta3_start", w.torso.theta.front()},
                {"theta3_min", *std::min_element(w.torso.theta.begin(), w.torso.theta.end())},
                {"theta3_max", *std::max_element(w.torso.theta.begin(), w.torso.theta.end())},
                {"newton_iterations", w.torso.iterations}};
  nlohmann::ordered_json marches = nlohmann::ordered_json::array();
  for (const TorsoMarch& m : w.marches) {
    nlohmann::ordered_json e{{"start_deg", m.start}, {"diverged", m.trajectory.diverged}};
    if (m.trajectory.diverged)
      e["diverged_at"] = m.trajectory.diverged_at;
    else
      e["periodicity_residual"] = m.trajectory.periodicity_residual;
    marches.push_back(e);
  }
  j["paper_marching"] = marches;
  return j;
}

std::string gait_csv(const Walk& w) { return columns_csv(gait_columns(w)); }

std::string columns_csv(const std::vector<GaitColumn>& columns) {
  std::ostringstream out;
  out << gait_csv_header(columns);
  const size_t rows = columns.empty() ? 0 : std::max(columns.front().numbers.size(), columns.front().labels.size());
  for (size_t row = 0; row < rows; ++row) {
    for (size_t c = 0; c < columns.size(); ++c) {
      const GaitColumn& column = columns[c];
      out << (c == 0 ? "" : ",") << (column.is_text() ? column.labels[row] : number(column.numbers[row]));
    }
    out << '\n';
  }
  return out.str();
}

std::vector<std::string> write_walk(const Walk& w, const std::string& directory) {
  std::filesystem::create_directories(directory);
  std::vector<bipedgen::FileContent> files = {{std::filesystem::path(directory) / "gait.csv", gait_csv(w)},
                                              {std::filesystem::path(directory) / "summary.json", summary_json(w).dump(2) + "\n"}};
  bipedgen::write_files_atomically(files);
  std::vector<std::string> written = {files[0].path.string(), files[1].path.string()};
  for (const std::string& p : render_plots(w, directory)) written.push_back(p);
  return written;
}

}  // namespace biped
