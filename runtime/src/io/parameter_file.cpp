#include "biped/io/parameter_file.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <string_view>

#include "bipedgen/common/yaml_reader.hpp"

namespace biped {
namespace {

// The accepted range of each kind of parameter (SI units): wide enough for any walking robot,
// narrow enough that the generated functions stay finite at any sane state.
struct Range {
  std::string_view kind;
  double low, high;  // low < |v| <= high; an angle: |v| < high
  const char* unit;
};
constexpr std::array<Range, 5> kRanges = {{{"mass", 1e-6, 1e6, "kg"},
                                           {"inertia", 1e-12, 1e6, "kg m^2"},
                                           {"length", 1e-6, 1e3, "m"},
                                           {"acceleration", 1e-3, 1e3, "m/s^2"},
                                           {"angle", 0, 1.5707963267948966, "rad"}}};

std::string range_problem(std::string_view kind, double v) {
  for (const Range& r : kRanges) {
    if (r.kind != kind) continue;
    if (kind == "angle") {
      if (!(std::abs(v) < r.high)) return fmt::format("an angle must be within (-pi/2, pi/2) rad, got {:g}", v);
      return "";
    }
    if (!(v > 0)) return fmt::format("a {} must be positive, got {:g}", kind, v);
    if (!(v >= r.low && v <= r.high)) return fmt::format("a {} must be within [{:g}, {:g}] {}, got {:g}", kind, r.low, r.high, r.unit, v);
    return "";
  }
  return "";
}

int parameter_index(const std::string& name) {
  for (int i = 0; i < robot_model::kParameters; ++i) {
    if (name == robot_model::kParameterNames[i]) return i;
  }
  return -1;
}

class ParameterReader : bipedgen::YamlReader {
 public:
  using YamlReader::YamlReader;

  [[nodiscard]] ParameterSet read(const YAML::Node& root) const {
    if (!root.IsMap()) fail("", root, "expected a mapping of parameter: value");
    ParameterSet set{file(), {}};
    for (const auto& kv : root) {
      const auto key = kv.first.as<std::string>();
      const int index = parameter_index(key);
      if (index < 0) fail(key, kv.first, "unknown parameter (expected the paper's symbols)");
      const double v = number(kv.second, key);
      const std::string problem = range_problem(robot_model::kParameterKinds[index], v);
      if (!problem.empty()) fail(key, kv.second, problem);
      set.values[key] = v;
    }
    for (const char* name : robot_model::kParameterNames) {
      if (!set.values.contains(name)) fail(name, YAML::Node(), "missing parameter");
    }
    // the model file's parameter constraints (e.g. a link's centre of mass lies on the link)
    const auto values = robot_model::parameter_constraint_values(params_of(set));
    for (size_t i = 0; i < values.size(); ++i) {
      if (values[i] >= 0) continue;
      const std::string key = robot_model::kParameterConstraintNames[i];
      fail(key, root[key],
           fmt::format("{} does not hold ({}; short by {:g})", robot_model::kParameterConstraintTexts[i],
                       robot_model::kParameterConstraintDocs[i], -values[i]));
    }
    return set;
  }
};

}  // namespace

ParameterSet parse_parameters(const std::string& yaml_text, const std::string& name) {
  return bipedgen::read_yaml(yaml_text, name, [&](const YAML::Node& root) { return ParameterReader(name).read(root); });
}

ParameterSet load_parameters(const std::string& path) { return parse_parameters(bipedgen::read_text_file(path, "parameter file"), path); }

}  // namespace biped
