#pragma once
// Parameter-only subexpressions, hoisted out of the per-state functions into
// a Constants struct computed once per geometry. Each distinct coefficient
// (up to its sign) becomes one constant; the paper's A_k and B_k are such
// constants, but these come out of the derivation.
#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "bipedgen/codegen/expression_dag.hpp"
#include "bipedgen/ex_hash.hpp"

namespace bipedgen::codegen {

struct Signed {
  int sign = 1;
  int node = -1;  // -1: the value is sign * 1
};

struct NamedConstant {
  std::string name;  // member of Constants, e.g. "k3"
  GiNaC::ex value;   // in the parameters
};

class ConstantPool {
 public:
  // The coefficient as a DAG leaf referring to a constant (or a literal).
  Signed intern(const GiNaC::ex& parameter_expression, Dag& dag);
  // The leaf of the constant with the opposite value of the constant leaf `leaf` ("k.k3"), as a
  // constant of its own (its value keeps the sign), or -1 when `leaf` names no constant.
  int negated(const std::string& leaf, Dag& dag);
  [[nodiscard]] const std::vector<NamedConstant>& constants() const { return constants_; }

 private:
  struct Interned {
    int sign;
    std::string leaf;  // "" for sign * 1
  };
  Interned interned(const GiNaC::ex& parameter_expression);
  std::map<std::string, size_t> by_text_;
  std::vector<NamedConstant> constants_;
  // what intern() gave for an expression before (the same coefficient recurs across outputs):
  // its expansion and its text are made once
  ExHashMap<Interned> interned_;
};

// A numeric literal as C++ text of scalar type S, e.g. "S(3)" or "(S(1) / S(2))".
std::string numeric_literal(const GiNaC::numeric& n);

}  // namespace bipedgen::codegen
