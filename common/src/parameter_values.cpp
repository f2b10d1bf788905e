#include "bipedgen/common/parameter_values.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace bipedgen {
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

}  // namespace

std::string parameter_range_problem(std::string_view kind, double v) {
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

std::map<std::string, double> read_parameter_values(const YamlReader& in, const YAML::Node& root,
                                                    const std::vector<DeclaredParameter>& declared, const std::string& unknown_hint) {
  if (!root.IsMap()) in.fail("", root, "expected a mapping of parameter: value");
  in.unique_keys(root);
  std::map<std::string, double> values;
  for (const auto& kv : root) {
    const auto key = kv.first.as<std::string>();
    const auto it = std::find_if(declared.begin(), declared.end(), [&](const DeclaredParameter& p) { return p.name == key; });
    if (it == declared.end()) in.fail(key, kv.first, "unknown parameter (" + unknown_hint + ")");
    const double v = in.number(kv.second, key);
    const std::string problem = parameter_range_problem(it->kind, v);
    if (!problem.empty()) in.fail(key, kv.second, problem);
    values[key] = v;
  }
  for (const DeclaredParameter& p : declared) {
    if (!values.contains(p.name)) in.fail(p.name, YAML::Node(), "missing parameter");
  }
  return values;
}

std::string parameter_constraint_problem(std::string_view text, std::string_view doc, double value) {
  return fmt::format("{} does not hold ({}; short by {:g})", text, doc, -value);
}

}  // namespace bipedgen
