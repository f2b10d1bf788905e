#pragma once
// Turns a ring polynomial (in sines and cosines of the base angles and the
// state q, q', q'') into DAG nodes: coefficients are hoisted into the
// constant pool, the polynomial is evaluated by a greedy multivariate Horner
// scheme (factor out the variable that occurs in most terms, to its highest
// power common to them), and integer powers become products, never pow().
#include <ginac/ginac.h>

#include <vector>

#include "bipedgen/codegen/constant_pool.hpp"
#include "bipedgen/codegen/expression_dag.hpp"

namespace bipedgen::codegen {

struct StateVariable {
  GiNaC::symbol symbol;
  int node = -1;  // the DAG node that holds its value
};

class PolynomialEmitter {
 public:
  PolynomialEmitter(Dag& dag, ConstantPool& pool, std::vector<StateVariable> variables)
      : dag_(dag), pool_(pool), variables_(std::move(variables)) {}

  // A node with the value; a negative result takes its sign into a constant or a
  // subtraction where it can (-(a * k) as a * k' with k' = -k, -(a - b) as b - a).
  int emit(const GiNaC::ex& polynomial);
  Signed emit_signed(const GiNaC::ex& polynomial);

 private:
  using Exponents = std::vector<int>;
  struct Term {
    Exponents exponents;
    Signed coefficient;
  };
  Signed horner(const std::vector<Term>& terms);
  Signed sum(const std::vector<Signed>& parts);
  Signed monomial(const Term& t);
  Signed times(int node, const Signed& s);
  int negated(int node);                // -node, without a negation where the sign fits elsewhere
  int with_negated_constant(int node);  // a product with a constant factor k, written with -k; or -1
  int raised(size_t v, int k);          // variable v to the power k as a product (hash-consed)

  Dag& dag_;
  ConstantPool& pool_;
  std::vector<StateVariable> variables_;
};

// A node for a signed value (negating or writing 1 where needed).
int to_node(Dag& dag, const Signed& s);

}  // namespace bipedgen::codegen
