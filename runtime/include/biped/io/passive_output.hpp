#pragma once
// biped passive's files (docs/passive.md): the guess file in, summary.json, gait.csv, sweep.csv and
// the figures out. Everything is computed before anything is written; each file goes to a
// temporary and is renamed into place.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "biped/passive/passive_walk.hpp"

namespace biped::passive {

// The guess file (YAML or JSON, e.g. an earlier summary.json): the section state just after heel
// strike by coordinate name, under `fixed_point` or at the top. The constrained coordinate (th_sw)
// may be given and is then recomputed from the feet on the slope. InputError naming file and key.
Section load_guess(const std::string& path);
// The same from the file's text (`file` names it in messages).
Section parse_guess(const std::string& text, const std::string& file);

// A robot's parameter file read against the compass gait's declared parameters (parameters.hpp).
Params load_compass_parameters(const std::string& path);
Params parse_compass_parameters(const std::string& text, const std::string& file);

nlohmann::ordered_json summary_json(const Gait& g);
std::string gait_csv(const Gait& g);
// Writes summary.json, gait.csv and the figure limit_cycle (SVG, PNG); the files written.
std::vector<std::string> write_gait(const Gait& g, const std::string& dir);

struct SweepPoint {
  double slope_deg = 0;
  Gait gait;
};
std::string sweep_csv(const std::vector<SweepPoint>& points);
nlohmann::ordered_json sweep_summary_json(const std::vector<SweepPoint>& points, const std::string& stopped);
// Writes sweep.csv, sweep_summary.json and the figure sweep_eigenvalues; the files written.
std::vector<std::string> write_sweep(const std::vector<SweepPoint>& points, const std::string& stopped, const std::string& dir);

}  // namespace biped::passive
