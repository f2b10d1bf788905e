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

#include "biped/planning/gait_spec.hpp"
#include "biped/planning/robot_parameters.hpp"

namespace bipedgen_python {

namespace py = pybind11;

biped::ParameterSet parameters_from(const py::handle& params);
biped::GaitSpec gait_from(const py::handle& gait);

// The bundled file runtime/config/<name>.
std::string bundled_file(const char* name);

// A JSON document of the runtime as Python dicts, lists and numbers (through the json module).
py::object python_of(const nlohmann::ordered_json& document);

}  // namespace bipedgen_python
