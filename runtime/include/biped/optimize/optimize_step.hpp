#pragma once
// What `biped optimize` (one step, no --sweep) does, as a library call shared by the CLI and the
// Python module: the scripted gait planned first when the problem needs it (--from-scripted's
// start, paper_lower_body's pins), the step solved, and its summary.json with the scripted
// gait's cost beside it. Nothing is written but IPOPT's log.
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "biped/optimize/gait_optimizer.hpp"
#include "biped/planning/gait_spec.hpp"

namespace biped {

struct OptimizedStep {
  OptimisedGait gait;
  nlohmann::ordered_json summary;  // summary.json of biped optimize
};

// Whether the step needs the scripted gait (and so a gait file): --from-scripted, or the problem's paper_lower_body.
bool needs_scripted_gait(const ProblemSpec& problem, bool from_scripted);

// scripted_gait: given exactly when needs_scripted_gait; log_file: called once the problem has passed
// its checks, just before IPOPT starts, for the file IPOPT writes to ("" for none); warm: a start (a
// neighbour's solution, warm_start()) instead of the cold guess, not with from_scripted.
OptimizedStep optimize_step(const ParameterSet& robot, ProblemSpec problem, const std::optional<GaitSpec>& scripted_gait,
                            bool from_scripted, const std::function<std::string()>& log_file, const NlpPoint& warm = {});

}  // namespace biped
