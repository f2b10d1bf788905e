#pragma once
// Writes an optimised step as `biped gait` writes a walk: gait.csv with the
// same columns, and summary.json (speed, step_length, step_period, cost,
// cost_of_transport, torque_peak, cop_margin_min, max_constraint_violation,
// solve_time_s, iterations), both to temporary files renamed into DIR together.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "biped/optimize/gait_optimizer.hpp"
#include "biped/planning/walk.hpp"

namespace biped {

nlohmann::ordered_json optimised_summary_json(const OptimisedGait& gait);
// One row per node, phase DS over the double-support nodes but the lift-off, SS after; x_zmp
// and zmp_reference are both the whole reaction's centre of pressure (the optimiser has no
// reference), kappa the front sole's share of the normal force (1 in single support),
// tau_decoupled and tau_coupled both the closed chain's torques (nothing is decoupled).
std::string optimised_gait_csv(const OptimisedGait& gait);
// Those rows as the samples of a walk (gait_columns() gives gait.csv's columns of it).
Walk optimised_walk(const OptimisedGait& gait);
// gait.csv and `summary` (optimised_summary_json, with what the caller adds) as summary.json.
std::vector<std::string> write_optimised_gait(const OptimisedGait& gait, const nlohmann::ordered_json& summary,
                                              const std::string& directory);

}  // namespace biped
