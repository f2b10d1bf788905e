#pragma once
// A parameter file read strictly against a robot's declared parameters, for the runtime (the
// generated parameters.hpp's names and kinds) and for the generator (`bipedgen mjcf`, the model
// file's): every key declared, a finite number within its kind's range, none missing; and the
// message of a parameter constraint that does not hold.
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "bipedgen/common/yaml_reader.hpp"

namespace bipedgen {

struct DeclaredParameter {
  std::string name;
  std::string kind;  // mass, inertia, length, angle or acceleration
};

// "" when v is within the range of its kind (SI units), else what is wrong with it.
std::string parameter_range_problem(std::string_view kind, double v);

// The mapping at root; an InputError (through in) naming the key otherwise. unknown_hint closes
// the message of an undeclared key, e.g. "expected the paper's symbols".
std::map<std::string, double> read_parameter_values(const YamlReader& in, const YAML::Node& root,
                                                    const std::vector<DeclaredParameter>& declared, const std::string& unknown_hint);

// "b1 <= l1 does not hold (the shank's centre of mass lies on the shank; short by 0.05)".
std::string parameter_constraint_problem(std::string_view text, std::string_view doc, double value);

}  // namespace bipedgen
