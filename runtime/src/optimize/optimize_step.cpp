#include "biped/optimize/optimize_step.hpp"

#include "biped/io/optimised_gait_output.hpp"
#include "biped/optimize/paper_lower_body.hpp"
#include "biped/optimize/scripted_start.hpp"
#include "biped/optimize/speed_sweep.hpp"
#include "biped/planning/walk.hpp"

namespace biped {

bool needs_scripted_gait(const ProblemSpec& problem, bool from_scripted) { return from_scripted || problem.paper.lower_body; }

OptimizedStep optimize_step(const ParameterSet& robot, ProblemSpec problem, const std::optional<GaitSpec>& scripted_gait,
                            bool from_scripted, const std::function<std::string()>& log_file, const NlpPoint& warm) {
  if (scripted_gait.has_value() != needs_scripted_gait(problem, from_scripted))
    throw bipedgen::InternalError("optimize_step: a scripted gait is given exactly when the step needs one");
  if (from_scripted && !warm.x.empty()) throw bipedgen::InternalError("optimize_step: one start, the scripted gait or a warm start");
  const StanceModel model = stance_model_of(robot);
  std::optional<Walk> scripted;
  NlpPoint start = warm;
  if (scripted_gait) {  // checked before anything is solved
    scripted = plan_walk(robot, *scripted_gait);
    const NlpPoint on_scripted = scripted_start(*scripted, problem, model);
    if (problem.paper.lower_body) problem.pins = paper_lower_body_pins(on_scripted, Transcription(problem));
    if (from_scripted) start = on_scripted;
  }
  OptimizedStep step{optimise_gait(robot, problem, log_file(), start), {}};
  step.summary = optimised_summary_json(step.gait);
  if (scripted) {  // where the scripted gait stands under the same objective
    const double scripted_cost = scripted_step_cost(*scripted, problem, model);
    if (from_scripted) step.summary["start"] = "scripted gait";
    step.summary["scripted_cost"] = scripted_cost;
    step.summary["cost_ratio_to_scripted"] = step.gait.cost / scripted_cost;
  }
  return step;
}

}  // namespace biped
