#include "biped/walker/walker_replay_output.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <numeric>

#include "bipedgen/common/atomic_file.hpp"

namespace biped {

namespace {
std::string number(double v) { return fmt::format("{}", v); }

double mean(const std::vector<double>& v) {
  return v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

std::string replay_csv(const WalkerReplay& r) {
  std::string out = "t,step";
  for (const std::string& c : r.coordinates) out += "," + c;
  out += ",phase,output_error";
  for (const std::string& m : r.motors) out += ",u_" + m;
  out += "\n";
  for (const WalkerReplaySample& s : r.samples) {
    out += number(s.t) + "," + std::to_string(s.step);
    for (Eigen::Index i = 0; i < s.q.size(); ++i) out += "," + number(s.q(i));
    out += "," + number(s.phase) + "," + number(s.output_error);
    for (Eigen::Index i = 0; i < s.u.size(); ++i) out += "," + number(s.u(i));
    out += "\n";
  }
  return out;
}
}  // namespace

nlohmann::ordered_json walker_replay_summary_json(const WalkerReplay& r, const WalkerReplayOptions& o) {
  nlohmann::ordered_json j;
  j["steps_asked"] = o.steps;
  j["steps_walked"] = r.steps_walked;
  j["fell"] = r.fell;
  if (r.fell) j["fell_at_s"] = r.fell_at;
  j["duration_s"] = r.duration;
  j["distance_m"] = r.distance;
  j["speed"] = r.duration > 0 ? r.distance / r.duration : 0;
  j["step_period_mean_s"] = mean(r.step_periods);
  j["step_length_mean_m"] = mean(r.step_lengths);
  j["step_periods_s"] = r.step_periods;
  j["step_lengths_m"] = r.step_lengths;
  j["torque_max"] = r.torque_max;
  j["output_error_rms_rad"] = r.output_error_rms;
  j["timestep"] = o.timestep;
  j["bandwidth"] = o.bandwidth;
  j["friction"] = o.friction;
  return j;
}

std::vector<std::string> write_walker_replay(const WalkerReplay& r, const WalkerReplayOptions& o, const std::string& directory) {
  const std::filesystem::path dir(directory);
  const std::vector<bipedgen::FileContent> files = {{dir / "simulation.csv", replay_csv(r)},
                                                    {dir / "simulation_summary.json", walker_replay_summary_json(r, o).dump(2) + "\n"}};
  bipedgen::write_files_atomically(files);
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(f.path.string());
  return names;
}

}  // namespace biped
