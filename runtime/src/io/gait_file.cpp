#include "biped/io/gait_file.hpp"

#include <cmath>

#include "biped/io/paper_gait_keys.hpp"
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
    g.alpha = read_alpha(*this, root);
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
    if (root["zmp_reference"]) {
      const ZmpReferenceKeys zmp = read_zmp_reference(*this, root["zmp_reference"], g.sole_length);
      g.zmp_shape = zmp.shape;
      g.zmp_single_support_travel = zmp.single_support_travel;
    }
    return g;
  }
};

}  // namespace

GaitSpec parse_gait(const std::string& yaml_text, const std::string& name) {
  return bipedgen::read_yaml(yaml_text, name, [&](const YAML::Node& root) { return GaitReader(name).read(root); });
}

GaitSpec load_gait(const std::string& path) { return parse_gait(bipedgen::read_text_file(path, "gait file"), path); }

}  // namespace biped
