// bipedgen.optimize: the periodic step of `biped optimize` (optimize_step, IPOPT), its nodes as NumPy
// columns and its summary.json as a dict; nothing is written. A solve takes seconds: the GIL is released.
#include <pybind11/stl.h>

#include <mutex>
#include <optional>

#include "bindings.hpp"
#include "biped/io/gait_columns.hpp"
#include "biped/io/optimised_gait_output.hpp"
#include "biped/optimize/optimize_step.hpp"
#include "biped/planning/generated_models.hpp"
#include "bipedgen/common/input_error.hpp"
#include "python_inputs.hpp"
#include "python_outputs.hpp"

namespace bipedgen_python {
namespace {

// IPOPT's linear solver (MUMPS, Debian's sequential build) keeps process-wide state: one solve at a
// time in a process, whatever Python threads ask; processes (dask's workers) solve in parallel.
std::mutex solver;

// gait.csv's columns of the step, and the rear sole's force (double_support.csv's columns; 0 where
// that sole is off the ground).
py::dict step_columns(const biped::OptimisedGait& gait) {
  std::vector<biped::GaitColumn> columns = biped::gait_columns(biped::optimised_walk(gait));
  const char* const names[] = {"rear_fx", "rear_fy", "rear_moment"};
  for (int i = 0; i < 3; ++i) {
    biped::GaitColumn force{names[i], std::vector<double>(gait.nodes.size(), 0.0), {}};
    for (size_t k = 0; k < gait.rear_force.size(); ++k) force.numbers[k] = gait.rear_force[k](i);
    columns.push_back(std::move(force));
  }
  return columns_dict(columns);
}

py::tuple optimize(const py::object& problem_source, const std::string& robot, const py::object& params, const py::object& gait,
                   bool from_scripted) {
  if (robot != biped::FullSingleSupport::robot)
    throw bipedgen::InputError("robot '" + robot + "': biped optimize solves the step of " + biped::FullSingleSupport::robot +
                               " (its generated full_ss model)");
  const biped::ParameterSet parameters = parameters_from(params);
  const biped::ProblemSpec problem = problem_from(problem_source);
  std::optional<biped::GaitSpec> scripted_gait;
  if (biped::needs_scripted_gait(problem, from_scripted)) scripted_gait = gait_from(gait);
  std::optional<biped::OptimizedStep> step;
  {
    const py::gil_scoped_release unlocked;
    const std::lock_guard<std::mutex> one_at_a_time(solver);
    step = biped::optimize_step(parameters, problem, scripted_gait, from_scripted, [] { return std::string(); });
  }
  return py::make_tuple(step_columns(step->gait), python_of(step->summary));
}

}  // namespace

void bind_optimize(py::module_& m) {
  m.def("optimize", &optimize, py::arg("problem") = py::none(), py::arg("robot") = "paper_biped", py::arg("params") = py::none(),
        py::arg("gait") = py::none(), py::arg("from_scripted") = false,
        "Solves the least-effort periodic step as `biped optimize` (one step, IPOPT on the generated model) and returns "
        "(step, summary): step, a dict of NumPy columns, one value per node: gait.csv's (time s, step, phase 'DS'/'SS', "
        "q_*, qd_*, qdd_* of the five joints [d1L th2L th3 d1R th2R], x_zmp and zmp_reference (the whole reaction's centre "
        "of pressure, m), kappa (the front sole's share of the load), tau_decoupled_* = tau_coupled_* (the joint forces and "
        "torques, N and N m), swing_x, swing_y) and rear_fx, rear_fy, rear_moment (N, N m: the ground's force on the rear "
        "sole in double support, 0 after lift-off); summary, summary.json of biped optimize as a dict. Nothing is written "
        "(no ipopt.log). problem: None (the bundled optimize.yaml), a path or a dict of its keys; robot: the generated "
        "robot (paper_biped); params: as load_parameters; gait and from_scripted: as --gait and --from-scripted (gait None: "
        "the bundled gait). An infeasible problem or bad input raises InputError with the CLI's message. The GIL is "
        "released while IPOPT solves; solves in one process run one at a time.");
}

}  // namespace bipedgen_python
