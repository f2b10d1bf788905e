#pragma once
// What a model header holds: the list of functions of one model and the
// expressions behind each of their outputs, decided from the derivation
// alone. How they are printed is model_header.hpp's business.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bipedgen/lagrange.hpp"
#include "bipedgen/zmp_symbolic.hpp"

namespace bipedgen::codegen {

// One emitted function: its signature and its outputs as ring polynomials.
struct FunctionSpec {
  std::string doc;
  std::string return_type;  // "" for void (outputs through reference arguments)
  std::string name;
  std::vector<std::string> arguments;                                              // after the constants / params argument
  std::string local;                                                               // declaration of the result, e.g. "Matrix<S> out;"
  std::vector<std::pair<std::string, GiNaC::ex>> outputs;                          // target -> ring polynomial
  std::vector<std::pair<std::string, std::pair<GiNaC::ex, GiNaC::ex>>> fractions;  // target -> numerator/denominator
};

struct ModelFunctions {
  std::vector<FunctionSpec> functions;
  std::optional<ZmpSplit> zmp_split;  // models with a balance coordinate
  bool has_zmp = false;               // x_zmp, zmp_moment, zmp_vertical_force (origin fixed to the ground)
};

ModelFunctions model_functions(const Mechanics& m);

}  // namespace bipedgen::codegen
