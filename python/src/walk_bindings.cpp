// bipedgen.plan_gait and bipedgen.gait_summary: the runtime's walk planner (plan_walk), its columns as
// NumPy arrays and its summary as a dict. Planning takes tens of milliseconds: the GIL is released.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "biped/io/gait_columns.hpp"
#include "biped/io/gait_output.hpp"
#include "biped/planning/support_polygon.hpp"
#include "biped/planning/walk.hpp"
#include "python_inputs.hpp"
#include "python_outputs.hpp"

namespace bipedgen_python {
namespace {

biped::Walk plan(const py::object& params, const py::object& gait) {
  const biped::ParameterSet robot = parameters_from(params);
  const biped::GaitSpec spec = gait_from(gait);
  const py::gil_scoped_release unlocked;
  return biped::plan_walk(robot, spec);
}

py::dict columns_of(const biped::Walk& walk) {
  py::dict out = columns_dict(biped::gait_columns(walk));
  std::vector<double> back, front;
  for (const biped::WalkSample& s : walk.samples) {
    const biped::SupportPolygon polygon = biped::support_polygon(walk.gait, s.stance_x, s.phase == biped::Phase::double_support);
    back.push_back(polygon.back);
    front.push_back(polygon.front);
  }
  out["support_back"] = array_of(back);
  out["support_front"] = array_of(front);
  return out;
}

}  // namespace

void bind_walk(py::module_& m) {
  m.def(
      "plan_gait", [](const py::object& params, const py::object& gait) { return columns_of(plan(params, gait)); },
      py::arg("params") = py::none(), py::arg("gait") = py::none(),
      "Plans the walk (as `biped gait`) and returns its samples as a dict of NumPy columns, the columns of gait.csv: "
      "time (s), step, phase ('DS' double / 'SS' single support), q_*, qd_*, qdd_* (the five joints [d1L th2L th3 d1R th2R]: "
      "m, rad and their rates), x_zmp and zmp_reference (m, world x; the first stance sole's centre is 0), kappa (the stance "
      "leg's share, 0..1), tau_decoupled_* and tau_coupled_* (N, N m: the paper's decoupled models and the full model), "
      "swing_x, swing_y (m); and support_back, support_front (m): the support polygon's edges at each sample. "
      "params: None (the bundled robot), a path, a dict or Parameters; gait: None (the bundled gait), a path or a dict "
      "(the gait file's keys). Bad input raises ValueError with the runtime's message.");
  m.def(
      "gait_summary", [](const py::object& params, const py::object& gait) { return python_of(biped::summary_json(plan(params, gait))); },
      py::arg("params") = py::none(), py::arg("gait") = py::none(),
      "Plans the walk and returns summary.json of `biped gait` as a dict: zmp_margin_min (m, > 0: the ZMP inside the support "
      "polygon at every sample), torso_periodicity_residual (rad), swing_clearance_min (m), knee_flexion_min (rad), the "
      "decoupled and kappa-blended torque errors per joint, planning_ms_per_step, the torso's range and Newton iterations.");
}

}  // namespace bipedgen_python
