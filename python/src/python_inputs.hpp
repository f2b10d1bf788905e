#pragma once
// Python values into the runtime's inputs, through the runtime's own readers
// (load_parameters / parse_parameters, load_gait / parse_gait): the same checks
// and the same messages as the CLI, raised as ValueError.
//   None                  the bundled robot / gait (runtime/config/)
//   str or os.PathLike    a parameter / gait file
//   dict                  the file's contents as a mapping (written as YAML, read by the same reader)
//   bipedgen.Parameters   parameters read before (only for params)
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

#include "biped/optimize/problem_spec.hpp"
#include "biped/planning/gait_spec.hpp"
#include "biped/planning/robot_parameters.hpp"

namespace bipedgen_python {

namespace py = pybind11;

biped::ParameterSet parameters_from(const py::handle& params);
biped::GaitSpec gait_from(const py::handle& gait);
biped::ProblemSpec problem_from(const py::handle& problem);  // an optimisation problem (optimize.yaml's keys)

// The bundled file runtime/config/<name>.
std::string bundled_file(const char* name);

bool is_path(const py::handle& value);         // str or os.PathLike
std::string path_of(const py::handle& value);  // os.fspath
std::string yaml_text_of(const py::handle& mapping);
[[noreturn]] void unsupported(const char* what, const py::handle& value);  // TypeError: not None, a path or a dict

// One input file from Python: None (the bundled runtime/config/<bundled>), a path (load(path)) or a
// dict (parse(its YAML text, dict_name)).
template <class Load, class Parse>
auto input_from(const py::handle& value, const char* what, const char* bundled, const char* dict_name, Load load, Parse parse) {
  if (value.is_none()) return load(bundled_file(bundled));
  if (is_path(value)) return load(path_of(value));
  if (py::isinstance<py::dict>(value)) return parse(yaml_text_of(value), dict_name);
  unsupported(what, value);
}

// A JSON document of the runtime as Python dicts, lists and numbers (through the json module).
py::object python_of(const nlohmann::ordered_json& document);

}  // namespace bipedgen_python
