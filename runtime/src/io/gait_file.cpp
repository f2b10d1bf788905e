#include "biped/io/gait_file.hpp"

#include <cmath>
#include <numbers>

#include "biped/planning/work_limits.hpp"
#include "bipedgen/common/yaml_reader.hpp"

namespace biped {
namespace {

class GaitReader : bipedgen::YamlReader {
 public:
  using YamlReader::YamlReader;

  [[nodiscard]] GaitSpec read(const YAML::Node& root) const {
    if (!root.IsMap()) fail("", root, "expected a mapping of gait keys");
    only_keys(root, {"step_length", "step_period", "double_support_fraction", "alpha_deg", "swing_clearance", "sole_length",
                     "sample_period", "steps", "zmp_reference"});
    GaitSpec g;
    g.file = file();
    g.step_length = positive(root, "step_length");
    g.step_period = positive(root, "step_period");
    g.double_support_fraction = number(root, "double_support_fraction", "");
    if (!(g.double_support_fraction > 0 && g.double_support_fraction < 1)) {
      fail("double_support_fraction", root["double_support_fraction"], "must be between 0 and 1");
    }
    g.alpha = (root["alpha_deg"] ? number(root, "alpha_deg", "") : 14.0) * std::numbers::pi / 180;
    if (!(g.alpha > 0 && g.alpha < std::numbers::pi / 2)) fail("alpha_deg", root["alpha_deg"], "must be between 0 and 90 degrees");
    g.swing_clearance = positive(root, "swing_clearance");
    g.sole_length = positive(root, "sole_length");
    if (root["sample_period"]) g.sample_period = positive(root, "sample_period");
    if (g.sample_period * 20 > g.double_support_time()) {
      fail("sample_period", root["sample_period"], "too coarse: double support needs at least 20 samples");
    }
    const double steps = number(root, "steps", "");
    if (steps < 1 || steps != std::floor(steps) || steps > 10000) fail("steps", root["steps"], "must be a whole number from 1 to 10000");
    g.steps = static_cast<int>(steps);
    if (const auto too_much = walk_size_problem(g)) fail(too_much->key, root[too_much->key], too_much->problem);
    if (root["zmp_reference"]) read_zmp(root["zmp_reference"], g);
    return g;
  }

 private:
  void read_zmp(const YAML::Node& n, GaitSpec& g) const {
    if (!n.IsMap()) fail("zmp_reference", n, "expected {shape: smooth|linear, single_support_travel: m}");
    only_keys(n, {"shape", "single_support_travel"}, "zmp_reference");
    if (n["shape"]) {
      const auto shape = n["shape"].as<std::string>();
      if (shape == "smooth")
        g.zmp_shape = ZmpShape::smooth;
      else if (shape == "linear")
        g.zmp_shape = ZmpShape::linear;
      else
        fail("zmp_reference.shape", n["shape"], "expected smooth or linear, got '" + shape + "'");
    }
    if (n["single_support_travel"]) {
      g.zmp_single_support_travel = number(n, "single_support_travel", "zmp_reference");
      if (g.zmp_single_support_travel < 0 || g.zmp_single_support_travel >= g.sole_length) {
        fail("zmp_reference.single_support_travel", n["single_support_travel"], "must be at least 0 and shorter than the sole");
      }
    }
  }
};

}  // namespace

GaitSpec parse_gait(const std::string& yaml_text, const std::string& name) {
  return bipedgen::read_yaml(yaml_text, name, [&](const YAML::Node& root) { return GaitReader(name).read(root); });
}

GaitSpec load_gait(const std::string& path) { return parse_gait(bipedgen::read_text_file(path, "gait file"), path); }

}  // namespace biped
