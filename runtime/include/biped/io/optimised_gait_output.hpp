#pragma once
// Writes an optimised step as `biped gait` writes a walk: gait.csv with the
// same columns, and summary.json (speed, step_length, step_period, cost,
// cost_of_transport, torque_peak, cop_margin_min, max_constraint_violation,
// solve_time_s, iterations), both to temporary files renamed into DIR together.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "biped/optimize/gait_optimizer.hpp"

namespace biped {

nlohmann::ordered_json optimised_summary_json(const OptimisedGait& gait);
// One row per node. Single support throughout (phase SS); x_zmp and zmp_reference are both the
// centre of pressure (the optimiser has no reference), kappa 1, tau_decoupled and tau_coupled
// both the full_ss inverse dynamics (nothing is decoupled).
std::string optimised_gait_csv(const OptimisedGait& gait);
std::vector<std::string> write_optimised_gait(const OptimisedGait& gait, const std::string& directory);

}  // namespace biped
