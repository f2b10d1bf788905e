#pragma once
// The robot's parameters from a YAML file whose keys are exactly the paper's
// symbols (m0 m1 m2 m m3 I1 I2 I3 b1 b2 b3 l1 l2 R beta g; SI units, radians).
// A missing or unknown key, a non-number, or a non-positive mass, inertia,
// length or gravity is a ParameterError naming the file, the key and the line.
#include <map>
#include <stdexcept>
#include <string>

namespace biped {

class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ParameterSet {
  std::string file;
  std::map<std::string, double> values;
  double operator()(const char* name) const { return values.at(name); }
};

ParameterSet load_parameters(const std::string& path);
ParameterSet parse_parameters(const std::string& yaml_text, const std::string& name);

}  // namespace biped
