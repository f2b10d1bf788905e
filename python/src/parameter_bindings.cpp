// bipedgen.Parameters: a parameter set read once (by the runtime's reader) and passed to many calls.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "bipedgen/paper_biped/parameters.hpp"
#include "python_inputs.hpp"

namespace bipedgen_python {

void bind_parameters(py::module_& m) {
  py::class_<biped::ParameterSet>(m, "Parameters",
                                  "The robot's parameters by the paper's symbols (SI units: kg, kg m^2, m, m/s^2; beta in rad), "
                                  "checked by the runtime's parameter reader (ranges per kind, a link's centre of mass on the link).")
      .def_readonly("file", &biped::ParameterSet::file, "Where they were read ('parameters dict' for a dict).")
      .def_readonly("values", &biped::ParameterSet::values, "{symbol: value} in SI units.")
      .def("__getitem__", [](const biped::ParameterSet& p, const std::string& name) { return p.values.at(name); })
      .def("__repr__", [](const biped::ParameterSet& p) { return "<bipedgen.Parameters from " + p.file + ">"; });
  m.def(
      "load_parameters", [](const py::object& source) { return parameters_from(source); }, py::arg("source") = py::none(),
      "Reads and checks a parameter set: None (the bundled robot, runtime/config/robot.yaml), a path to a parameter file, or a "
      "dict {symbol: value}. Raises ValueError naming the file (or 'parameters dict'), the key and the problem.");
  std::vector<std::string> names(bipedgen::paper_biped::kParameterNames,
                                 bipedgen::paper_biped::kParameterNames + bipedgen::paper_biped::kParameters);
  std::vector<std::string> kinds(bipedgen::paper_biped::kParameterKinds,
                                 bipedgen::paper_biped::kParameterKinds + bipedgen::paper_biped::kParameters);
  m.attr("parameter_names") = names;
  m.attr("parameter_kinds") = kinds;
  m.attr("bundled_robot") = bundled_file("robot.yaml");
  m.attr("bundled_gait") = bundled_file("gait.yaml");
  m.attr("bundled_problem") = bundled_file("optimize.yaml");
}

}  // namespace bipedgen_python
