#pragma once
// The keys the gait file and the problem file share for the paper's gait: the rear knee's
// flexion at lift-off (alpha_deg) and the ZMP reference (zmp_reference), read and checked once.
#include "biped/planning/gait_spec.hpp"
#include "bipedgen/common/yaml_reader.hpp"

namespace biped {

// root.alpha_deg in radians (14 degrees, the paper's, when absent); between 0 and 90 degrees.
double read_alpha(const bipedgen::YamlReader& reader, const YAML::Node& root);

// {shape: smooth|linear, single_support_travel: m}; the travel at least 0 and shorter than the sole.
struct ZmpReferenceKeys {
  ZmpShape shape = ZmpShape::smooth;
  double single_support_travel = 0;
};
ZmpReferenceKeys read_zmp_reference(const bipedgen::YamlReader& reader, const YAML::Node& node, double sole_length);

}  // namespace biped
