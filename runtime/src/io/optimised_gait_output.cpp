#include "biped/io/optimised_gait_output.hpp"

#include <sstream>

#include "biped/io/gait_output.hpp"
#include "bipedgen/common/atomic_file.hpp"
#include "bipedgen/common/number_format.hpp"

namespace biped {

namespace {
constexpr const auto& kJoints = bipedgen::paper_biped::full_ss::kCoordinateNames;
std::string number(double v) { return bipedgen::round_trip_or_nan(v); }
}  // namespace

nlohmann::ordered_json optimised_summary_json(const OptimisedGait& g) {
  nlohmann::ordered_json j;
  j["speed"] = g.problem.speed;
  j["step_length"] = g.problem.step_length;
  j["step_period"] = g.problem.step_period();
  j["cost"] = g.cost;
  j["cost_of_transport"] = g.cost_of_transport;
  nlohmann::ordered_json peak;
  for (size_t i = 0; i < std::size(kJoints); ++i) peak[kJoints[i]] = g.torque_peak[i];
  j["torque_peak"] = peak;
  j["cop_margin_min"] = g.cop_margin_min;
  j["max_constraint_violation"] = g.max_constraint_violation;
  j["solve_time_s"] = g.solve_time_s;
  j["iterations"] = g.iterations;
  j["nodes"] = g.problem.nodes;
  j["double_support_fraction"] = 0.0;
  return j;
}

std::string optimised_gait_csv(const OptimisedGait& g) {
  std::ostringstream out;
  out << gait_csv_header();
  for (size_t k = 0; k < g.nodes.size(); ++k) {
    const NodeState& s = g.nodes[k];
    out << number(g.time[k]) << ",0,SS";
    for (const Q* v : {&s.q, &s.qd, &s.qdd})
      for (int i = 0; i < 5; ++i) out << ',' << number((*v)(i));
    out << ',' << number(g.cop[k]) << ',' << number(g.cop[k]) << ",1";
    for (int copy = 0; copy < 2; ++copy)
      for (int i = 0; i < 5; ++i) out << ',' << number(g.tau[k](i));
    out << ',' << number(g.swing_sole[k](0)) << ',' << number(g.swing_sole[k](1)) << '\n';
  }
  return out.str();
}

std::vector<std::string> write_optimised_gait(const OptimisedGait& g, const std::string& directory) {
  const std::filesystem::path dir(directory);
  const std::vector<bipedgen::FileContent> files = {{dir / "gait.csv", optimised_gait_csv(g)},
                                                    {dir / "summary.json", optimised_summary_json(g).dump(2) + "\n"}};
  bipedgen::write_files_atomically(files);
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(f.path.string());
  return names;
}

}  // namespace biped
