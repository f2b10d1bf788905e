#include "biped/io/paper_gait_keys.hpp"

#include <numbers>

namespace biped {

double read_alpha(const bipedgen::YamlReader& reader, const YAML::Node& root) {
  const double alpha = (root["alpha_deg"] ? reader.number(root, "alpha_deg", "") : 14.0) * std::numbers::pi / 180;
  if (!(alpha > 0 && alpha < std::numbers::pi / 2)) reader.fail("alpha_deg", root["alpha_deg"], "must be between 0 and 90 degrees");
  return alpha;
}

ZmpReferenceKeys read_zmp_reference(const bipedgen::YamlReader& reader, const YAML::Node& n, double sole_length) {
  if (!n.IsMap()) reader.fail("zmp_reference", n, "expected {shape: smooth|linear, single_support_travel: m}");
  reader.only_keys(n, {"shape", "single_support_travel"}, "zmp_reference");
  ZmpReferenceKeys out;
  if (n["shape"]) {
    const std::string shape = reader.scalar(n, "shape", "zmp_reference");
    if (shape == "smooth")
      out.shape = ZmpShape::smooth;
    else if (shape == "linear")
      out.shape = ZmpShape::linear;
    else
      reader.fail("zmp_reference.shape", n["shape"], "expected smooth or linear, got '" + shape + "'");
  }
  if (n["single_support_travel"]) {
    out.single_support_travel = reader.number(n, "single_support_travel", "zmp_reference");
    if (out.single_support_travel < 0 || out.single_support_travel >= sole_length)
      reader.fail("zmp_reference.single_support_travel", n["single_support_travel"], "must be at least 0 and shorter than the sole");
  }
  return out;
}

}  // namespace biped
