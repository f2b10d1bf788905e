// bipedgen.passive: the compass gait's passive walk of `biped passive --slope` (passive_gait: CVODE and
// Newton on the stride map), its summary.json as a dict and the step's samples as NumPy columns; nothing
// is written. Newton's strides take a second or more: the GIL is released.
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "biped/io/passive_output.hpp"
#include "biped/passive/gait_search.hpp"
#include "python_inputs.hpp"
#include "python_outputs.hpp"

namespace bipedgen_python {
namespace {

namespace pw = biped::passive;

// gait.csv of biped passive as columns: t, then the state by name (th_st, th_sw, th_st_dot, th_sw_dot).
py::dict trajectory_of(const pw::Gait& gait) {
  std::vector<biped::GaitColumn> columns{{"t", {}, {}}};
  for (const std::string& name : pw::state_names()) columns.push_back({name, {}, {}});
  for (const pw::Sample& s : gait.samples) {
    columns[0].numbers.push_back(s.t);
    for (int i = 0; i < pw::kState; ++i) columns[static_cast<size_t>(i) + 1].numbers.push_back(s.x(i));
  }
  return columns_dict(columns);
}

py::tuple passive(double slope, const py::object& params, const py::object& guess) {
  const pw::Params p =
      input_from(params, "params", "compass_gait.yaml", "parameters dict", pw::load_compass_parameters, pw::parse_compass_parameters);
  std::optional<pw::Section> start;
  std::string guess_name;
  if (!guess.is_none()) {
    if (is_path(guess)) guess_name = path_of(guess);
    start = input_from(guess, "guess", "", "guess dict", pw::load_guess, pw::parse_guess);
    if (guess_name.empty()) guess_name = "guess dict";
  }
  std::optional<pw::Gait> gait;
  {
    const py::gil_scoped_release unlocked;
    gait = pw::passive_gait(p, slope, start, guess_name);
  }
  return py::make_tuple(trajectory_of(*gait), python_of(pw::summary_json(*gait)));
}

}  // namespace

void bind_passive(py::module_& m) {
  m.def("passive", &passive, py::arg("slope"), py::arg("params") = py::none(), py::arg("guess") = py::none(),
        "The compass gait's period-one passive walk down a slope of `slope` degrees, as `biped passive --slope` "
        "(docs/passive.md): returns (trajectory, summary). trajectory: the step's samples as a dict of NumPy columns, "
        "biped passive's gait.csv (t in s, then th_st, th_sw in rad from the vertical and their rates th_st_dot, th_sw_dot "
        "in rad/s); summary: its summary.json as a dict (fixed_point just after heel strike, step_period, step_length, "
        "speed, eigenvalues and their moduli, stable, Newton's iterations and residual, the impulse). params: None (the "
        "bundled compass_gait.yaml), a path or a dict (m, mh, a, b, g); guess: Newton's start, a path (YAML or JSON, e.g. "
        "a summary.json) or a dict of the state by coordinate name (None: the default guesses in turn). No gait found, "
        "or bad input, raises InputError with the CLI's message. Nothing is written; the GIL is released while solving.");
}

}  // namespace bipedgen_python
