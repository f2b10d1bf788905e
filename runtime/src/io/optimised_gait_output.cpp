#include "biped/io/optimised_gait_output.hpp"

#include "biped/io/double_support_file.hpp"
#include "biped/io/gait_output.hpp"
#include "biped/optimize/step_objective.hpp"
#include "bipedgen/common/atomic_file.hpp"

namespace biped {

namespace {
constexpr const auto& kJoints = bipedgen::paper_biped::full_ss::kCoordinateNames;

// One node as a sample of a walk, so gait.csv has one writer: the whole reaction's centre
// of pressure as the ZMP, and as its reference too unless the paper's was imposed, the closed chain's torque in both torque
// columns (one model: no decoupling, no blend), kappa the front sole's share of the load
// (as the scripted gait's kappa splits it).
WalkSample walk_sample(const OptimisedGait& g, size_t k) {
  const NodeState& s = g.nodes[k];
  return WalkSample{.t = g.time[k],
                    .step = 0,
                    .phase = static_cast<int>(k) < g.lift_off ? Phase::double_support : Phase::single_support,
                    .q = s.q,
                    .qd = s.qd,
                    .qdd = s.qdd,
                    .x_zmp = g.cop[k],
                    .zmp_reference = g.zmp_reference[k],
                    .kappa = g.front_share[k],
                    .tau_decoupled = g.tau[k],
                    .tau_coupled = g.tau[k],
                    .swing_x = g.swing_sole[k](0),
                    .swing_y = g.swing_sole[k](1),
                    .stance_x = 0.0};
}
}  // namespace

nlohmann::ordered_json optimised_summary_json(const OptimisedGait& g) {
  nlohmann::ordered_json j;
  j["speed"] = g.problem.speed;
  j["step_length"] = g.problem.step_length;
  j["step_period"] = g.problem.step_period();
  j["objective"] = objective_name(g.problem.objective);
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
  j["double_support_fraction"] = g.double_support_time / g.problem.step_period();
  j["paper_constraints"] = g.problem.paper.on;
  return j;
}

Walk optimised_walk(const OptimisedGait& g) {
  Walk walk;
  walk.samples.reserve(g.nodes.size());
  for (size_t k = 0; k < g.nodes.size(); ++k) walk.samples.push_back(walk_sample(g, k));
  return walk;
}

std::string optimised_gait_csv(const OptimisedGait& g) { return gait_csv(optimised_walk(g)); }

std::vector<std::string> write_optimised_gait(const OptimisedGait& g, const nlohmann::ordered_json& summary, const std::string& directory) {
  const std::filesystem::path dir(directory);
  std::vector<bipedgen::FileContent> files = {{dir / "gait.csv", optimised_gait_csv(g)}, {dir / "summary.json", summary.dump(2) + "\n"}};
  if (!g.rear_force.empty()) {  // what gait.csv's kappa does not say of double support
    std::vector<RearSoleForce> rows;
    for (size_t k = 0; k < g.rear_force.size(); ++k) rows.push_back({g.time[k], g.rear_force[k]});
    files.push_back({dir / "double_support.csv", double_support_csv(rows)});
  }
  bipedgen::write_files_atomically(files);
  std::vector<std::string> names;
  names.reserve(files.size());
  for (const auto& f : files) names.push_back(f.path.string());
  return names;
}

}  // namespace biped
