#include "python_inputs.hpp"

#include <yaml-cpp/yaml.h>

#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/io/problem_file.hpp"
#include "bipedgen/common/number_format.hpp"

namespace bipedgen_python {
namespace {

// One value of the mapping as YAML; numbers keep every digit (round_trip), so the reader sees the same double.
void emit(YAML::Emitter& out, const py::handle& value, const std::string& key) {
  if (py::isinstance<py::dict>(value)) {
    out << YAML::BeginMap;
    for (const auto& [k, v] : py::reinterpret_borrow<py::dict>(value)) {
      if (!py::isinstance<py::str>(k)) throw py::type_error("a key of the mapping is not a string: " + std::string(py::repr(k)));
      const auto name = k.cast<std::string>();
      out << YAML::Key << name << YAML::Value;
      emit(out, v, name);
    }
    out << YAML::EndMap;
  } else if (py::isinstance<py::bool_>(value)) {
    out << (value.cast<bool>() ? "true" : "false");
  } else if (py::isinstance<py::str>(value)) {
    out << value.cast<std::string>();
  } else if (py::hasattr(value, "__index__")) {  // int and NumPy's integers
    out << std::string(py::str(py::int_(py::reinterpret_borrow<py::object>(value))));
  } else if (py::hasattr(value, "__float__")) {  // float and NumPy's floats
    out << bipedgen::round_trip(py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>());
  } else {
    throw py::type_error("key '" + key + "': expected a number, a string or a mapping, got " + std::string(py::repr(value)));
  }
}

}  // namespace

bool is_path(const py::handle& value) { return py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__"); }

std::string path_of(const py::handle& value) { return py::str(py::module_::import("os").attr("fspath")(value)); }

std::string yaml_text_of(const py::handle& mapping) {
  YAML::Emitter out;
  emit(out, mapping, "");
  return std::string(out.c_str()) + "\n";
}

void unsupported(const char* what, const py::handle& value) {
  throw py::type_error(std::string(what) + ": expected None (the bundled file), a path or a dict, got " +
                       std::string(py::str(py::type::of(value).attr("__name__"))));
}

std::string bundled_file(const char* name) { return std::string(BIPEDGEN_CONFIG_DIR) + "/" + name; }

biped::ParameterSet parameters_from(const py::handle& params) {
  if (py::isinstance<biped::ParameterSet>(params)) return params.cast<biped::ParameterSet>();
  return input_from(params, "params", "robot.yaml", "parameters dict", biped::load_parameters, biped::parse_parameters);
}

biped::GaitSpec gait_from(const py::handle& gait) {
  return input_from(gait, "gait", "gait.yaml", "gait dict", biped::load_gait, biped::parse_gait);
}

biped::ProblemSpec problem_from(const py::handle& problem) {
  return input_from(problem, "problem", "optimize.yaml", "problem dict", biped::load_problem, biped::parse_problem);
}

py::object python_of(const nlohmann::ordered_json& document) { return py::module_::import("json").attr("loads")(document.dump()); }

}  // namespace bipedgen_python
