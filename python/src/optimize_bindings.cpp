// bipedgen.optimize: the periodic step of `biped optimize` (optimize_step, IPOPT), its nodes as NumPy
// columns and its summary.json as a dict; nothing is written. A solve takes seconds: the GIL is released.
#include <pybind11/stl.h>

#include <array>
#include <mutex>
#include <optional>

#include "bindings.hpp"
#include "biped/io/gait_columns.hpp"
#include "biped/io/optimised_gait_output.hpp"
#include "biped/optimize/optimize_step.hpp"
#include "biped/planning/generated_models.hpp"
#include "biped/walker/bundled_walkers.hpp"
#include "biped/walker/walk_output.hpp"
#include "bipedgen/common/input_error.hpp"
#include "bipedgen/common/yaml_reader.hpp"
#include "python_inputs.hpp"
#include "python_outputs.hpp"

namespace bipedgen_python {
namespace {

// IPOPT's linear solver (MUMPS, Debian's sequential build) keeps process-wide state: one solve at a
// time in a process, whatever Python threads ask; processes (dask's workers) solve in parallel.
std::mutex& solver() {
  static std::mutex one;
  return one;
}

// gait.csv's columns of the step, and the rear sole's force (double_support.csv's columns; 0 where
// that sole is off the ground).
py::dict step_columns(const biped::OptimisedGait& gait) {
  std::vector<biped::GaitColumn> columns = biped::gait_columns(biped::optimised_walk(gait));
  const std::array<const char*, 3> names = {"rear_fx", "rear_fy", "rear_moment"};
  for (int i = 0; i < 3; ++i) {
    biped::GaitColumn force{names[static_cast<size_t>(i)], std::vector<double>(gait.nodes.size(), 0.0), {}};
    for (size_t k = 0; k < gait.rear_force.size(); ++k) force.numbers[k] = gait.rear_force[k](i);
    columns.push_back(std::move(force));
  }
  py::dict out = columns_dict(columns);
  out["solution"] = gait;  // a bipedgen.StepSolution: the next solve's warm start
  return out;
}

// The warm start of `problem` from `start` (a step of optimize, or its "solution"): its path in the new
// time, its multipliers (warm_start()); only from a step of the same nodes, step length and double support.
biped::NlpPoint start_from(const py::handle& start, const biped::ProblemSpec& problem) {
  const py::handle solution = py::isinstance<py::dict>(start) && start.contains("solution") ? start["solution"] : start;
  if (!py::isinstance<biped::OptimisedGait>(solution))
    throw py::type_error("start: expected a step of bipedgen.optimize (or its 'solution'), got " +
                         std::string(py::str(py::type::of(solution).attr("__name__"))));
  const auto& neighbour = solution.cast<const biped::OptimisedGait&>();
  const biped::ProblemSpec& before = neighbour.problem;
  if (before.nodes != problem.nodes || before.step_length != problem.step_length ||
      before.double_support_intervals() != problem.double_support_intervals())
    throw bipedgen::InputError("start: a step of " + std::to_string(before.nodes) + " nodes, step length " +
                               std::to_string(before.step_length) + " m and " + std::to_string(before.double_support_intervals()) +
                               " double-support intervals cannot warm-start one of " + std::to_string(problem.nodes) + ", " +
                               std::to_string(problem.step_length) + " m and " + std::to_string(problem.double_support_intervals()));
  return biped::warm_start(neighbour, problem);
}

// One input of a robot of the generic core: None (its bundled file), a path, or a dict of its keys.
biped::InputText input_text(const py::handle& value, const char* what, const std::string& bundled) {
  if (value.is_none() || is_path(value)) {
    const std::string path = value.is_none() ? bundled_file(bundled.c_str()) : path_of(value);
    return {bipedgen::read_text_file(path, what), path};
  }
  if (py::isinstance<py::dict>(value)) return {yaml_text_of(value), std::string(what) + " dict"};
  unsupported(what, value);
}

// The step of a robot of the generic core (`biped optimize --robot NAME`): gait.csv's columns, summary.json.
py::tuple optimize_walker(const biped::BundledWalker& walker, const py::object& problem, const py::object& params, const py::object& gait,
                          bool from_scripted, const py::object& start) {
  if (!gait.is_none() || from_scripted || !start.is_none())
    throw bipedgen::InputError("robot '" + walker.name + "': gait, from_scripted and start are the paper robot's (paper_biped)");
  const biped::InputText parameters = input_text(params, "parameter file", walker.parameter_file),
                         problem_text = input_text(problem, "problem file", walker.problem_file);
  std::optional<biped::WalkSolution> step;
  {
    const py::gil_scoped_release unlocked;
    const std::lock_guard<std::mutex> one_at_a_time(solver());
    step = walker.optimize(parameters, problem_text, [] { return std::string(); });
  }
  py::dict columns;
  for (const biped::WalkColumn& c : biped::walk_columns(*step)) columns[py::str(c.name)] = array_of(c.values);
  return py::make_tuple(columns, python_of(biped::walk_summary_json(*step)));
}

py::tuple optimize(const py::object& problem_source, const std::string& robot, const py::object& params, const py::object& gait,
                   bool from_scripted, const py::object& start) {
  if (const biped::BundledWalker* walker = biped::find_bundled_walker(robot))
    return optimize_walker(*walker, problem_source, params, gait, from_scripted, start);
  if (robot != biped::FullSingleSupport::robot)
    throw bipedgen::InputError("robot '" + robot + "': biped optimize solves the step of " + biped::FullSingleSupport::robot +
                               " (its generated full_ss model) or of a robot of the generic core (rabbit)");
  const biped::ParameterSet parameters = parameters_from(params);
  const biped::ProblemSpec problem = problem_from(problem_source);
  std::optional<biped::GaitSpec> scripted_gait;
  if (biped::needs_scripted_gait(problem, from_scripted)) scripted_gait = gait_from(gait);
  biped::NlpPoint warm;
  if (!start.is_none()) {
    if (from_scripted) throw bipedgen::InputError("start: one start, a warm start or from_scripted, not both");
    warm = start_from(start, problem);
  }
  std::optional<biped::OptimizedStep> step;
  {
    const py::gil_scoped_release unlocked;
    const std::lock_guard<std::mutex> one_at_a_time(solver());
    step = biped::optimize_step(
        parameters, problem, scripted_gait, from_scripted, [] { return std::string(); }, warm);
  }
  return py::make_tuple(step_columns(step->gait), python_of(step->summary));
}

}  // namespace

void bind_optimize(py::module_& m) {
  (void)py::class_<biped::OptimisedGait>(m, "StepSolution",
                                         "The optimizer's variables and multipliers at a solved step, with its problem: what "
                                         "optimize(start=...) warm-starts from (a step's 'solution').");
  m.def("optimize", &optimize, py::arg("problem") = py::none(), py::arg("robot") = "paper_biped", py::arg("params") = py::none(),
        py::arg("gait") = py::none(), py::arg("from_scripted") = false, py::arg("start") = py::none(),
        "Solves the least-effort periodic step as `biped optimize` (one step, IPOPT on the generated model) and returns "
        "(step, summary): step, a dict of NumPy columns, one value per node: gait.csv's (time s, step, phase 'DS'/'SS', "
        "q_*, qd_*, qdd_* of the five joints [d1L th2L th3 d1R th2R], x_zmp and zmp_reference (the whole reaction's centre "
        "of pressure, m), kappa (the front sole's share of the load), tau_decoupled_* = tau_coupled_* (the joint forces and "
        "torques, N and N m), swing_x, swing_y) and rear_fx, rear_fy, rear_moment (N, N m: the ground's force on the rear "
        "sole in double support, 0 after lift-off), and 'solution' (a StepSolution); summary, summary.json of biped optimize as a "
        "dict. start: a step solved before (or its 'solution') of the same nodes, step length and double support, at another "
        "speed: IPOPT's warm start from it, as biped optimize --sweep does (its path in the new time, its multipliers). Nothing is written "
        "(no ipopt.log). problem: None (the bundled optimize.yaml), a path or a dict of its keys; robot: the generated "
        "robot (paper_biped; or rabbit, a robot of the generic core: step is then gait.csv's columns of biped optimize --robot "
        "rabbit, its problem and params the bundled rabbit_walk.yaml and rabbit.yaml unless given, no gait, from_scripted or start); "
        "params: as load_parameters; gait and from_scripted: as --gait and --from-scripted (gait None: "
        "the bundled gait). An infeasible problem or bad input raises InputError with the CLI's message. The GIL is "
        "released while IPOPT solves; solves in one process run one at a time.");
}

}  // namespace bipedgen_python
