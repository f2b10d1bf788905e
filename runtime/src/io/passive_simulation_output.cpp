#include "biped/io/passive_simulation_output.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "bipedgen/common/atomic_file.hpp"
#include "bipedgen/common/number_format.hpp"

namespace biped::passive {
namespace {

nlohmann::ordered_json by_name(const State& x) {
  const std::vector<std::string> names = state_names();
  nlohmann::ordered_json j;
  for (int i = 0; i < kState; ++i) j[names[static_cast<size_t>(i)]] = x(i);
  return j;
}

}  // namespace

nlohmann::ordered_json passive_simulation_summary(const PassivePlan& plan, const ReplayOptions& o, const PassiveReplay& r) {
  nlohmann::ordered_json j;
  j["robot"] = stance_view::Traits::robot;
  j["model"] = impact_view::Traits::name;
  j["plan"] = plan.file;
  j["slope_deg"] = plan.slope_deg;
  j["slope"] = "the floor turned about MuJoCo's y axis, gravity along -z: angles from the vertical, as biped passive's";
  j["torque"] = 0;
  j["mujoco"] = {{"timestep", o.timestep},
                 {"contact_timeconst", std::max(o.contact_timeconst, 2 * o.timestep)},
                 {"contact_dampratio", o.contact_dampratio},
                 {"friction", o.friction},
                 {"foot_radius", o.foot_radius},
                 {"swing_contact", "off from lift-off behind the stance foot until in front of it along the slope"}};
  j["steps_asked"] = o.steps;
  j["steps_walked"] = r.steps.size();
  j["fell"] = r.fell;
  if (r.fell) {
    j["fell_at"] = r.fell_at;
    j["fell_why"] = r.fell_why;
  }
  j["fixed_point"] = by_name(plan.fixed_point);
  j["fixed_point_step_period"] = plan.step_period;
  j["fixed_point_step_length"] = plan.step_length;
  j["fixed_point_stable"] = plan.stable;
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  double period_sum = 0, length_sum = 0, period_max = 0, length_max = 0;
  State state_max = State::Zero();
  for (const ReplayStep& s : r.steps) {
    const double period_error = s.period / plan.step_period - 1, length_error = s.length / plan.step_length - 1;
    period_sum += std::abs(period_error);
    length_sum += std::abs(length_error);
    period_max = std::max(period_max, std::abs(period_error));
    length_max = std::max(length_max, std::abs(length_error));
    state_max = state_max.cwiseMax((s.after - plan.fixed_point).cwiseAbs());
    steps.push_back({{"t", s.t},
                     {"stance_foot", impact_view::kContactNames[static_cast<size_t>(s.stance_foot)]},
                     {"period", s.period},
                     {"length", s.length},
                     {"period_error", period_error},
                     {"length_error", length_error},
                     {"impact_duration", s.impact_duration},
                     {"after", by_name(s.after)}});
  }
  const double n = std::max<double>(1, static_cast<double>(r.steps.size()));
  j["period_error_mean"] = period_sum / n;
  j["period_error_max"] = period_max;
  j["length_error_mean"] = length_sum / n;
  j["length_error_max"] = length_max;
  j["after_error_max"] = by_name(state_max);
  j["errors"] =
      "relative: simulated / fixed point's - 1 (the mean and max of their moduli); after_error_max: largest |after - fixed_point|";
  j["stance_slip_max"] = r.stance_slip_max;
  j["stance_airborne_max"] = r.stance_airborne_max;
  j["scuff_depth_max"] = r.scuff_depth_max;
  j["armed_clearance_min"] = r.armed_clearance_min;
  j["steps"] = steps;
  return j;
}

std::string passive_simulation_csv(const PassiveReplay& r) {
  std::ostringstream out;
  out << "time";
  for (const std::string& n : state_names()) out << ',' << n;
  out << ",stance_foot,hip_height,swing_clearance,normal_force\n";
  for (const ReplaySample& s : r.samples) {
    out << bipedgen::round_trip(s.t);
    for (int i = 0; i < kState; ++i) out << ',' << bipedgen::round_trip(s.x(i));
    out << ',' << s.stance_foot << ',' << bipedgen::round_trip(s.hip_height) << ',' << bipedgen::round_trip(s.swing_clearance) << ','
        << bipedgen::round_trip(s.normal_force) << '\n';
  }
  return out.str();
}

std::vector<std::string> write_passive_simulation(const PassivePlan& plan, const ReplayOptions& o, const PassiveReplay& r,
                                                  const std::string& directory) {
  const std::filesystem::path out(directory);
  std::filesystem::create_directories(out);
  const std::vector<bipedgen::FileContent> files = {
      {out / "simulation.csv", passive_simulation_csv(r)},
      {out / "simulation_summary.json", passive_simulation_summary(plan, o, r).dump(2) + "\n"}};
  bipedgen::write_files_atomically(files);
  return {files[0].path.string(), files[1].path.string()};
}

}  // namespace biped::passive
