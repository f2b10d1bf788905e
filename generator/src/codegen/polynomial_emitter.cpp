#include "bipedgen/codegen/polynomial_emitter.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "bipedgen/expression_text.hpp"

namespace bipedgen::codegen {
using namespace GiNaC;

int to_node(Dag& dag, const Signed& s) {
  const int magnitude = s.node < 0 ? dag.leaf("S(1)") : s.node;
  return s.sign < 0 ? dag.neg(magnitude) : magnitude;
}

Signed PolynomialEmitter::times(int node, const Signed& s) { return {s.sign, s.node < 0 ? node : dag_.mul(node, s.node)}; }

Signed PolynomialEmitter::sum(const std::vector<Signed>& parts) {
  if (parts.empty()) return {1, dag_.leaf("S(0)")};
  // start from a positive part where there is one: a - b rather than -b + a
  size_t first = 0;
  while (first < parts.size() && parts[first].sign < 0) ++first;
  const bool all_negative = first == parts.size();
  if (all_negative) first = 0;
  const auto magnitude = [&](const Signed& s) { return s.node < 0 ? dag_.leaf("S(1)") : s.node; };
  int acc = magnitude(parts[first]);
  for (size_t i = 0; i < parts.size(); ++i) {
    if (i == first) continue;
    const bool subtract = all_negative ? parts[i].sign > 0 : parts[i].sign < 0;
    acc = subtract ? dag_.sub(acc, magnitude(parts[i])) : dag_.add(acc, magnitude(parts[i]));
  }
  return {all_negative ? -1 : 1, acc};
}

int PolynomialEmitter::raised(size_t v, int k) {
  int product = variables_[v].node;
  for (int i = 1; i < k; ++i) product = dag_.mul(product, variables_[v].node);
  return product;
}

Signed PolynomialEmitter::monomial(const Term& t) {
  // the coefficient times the variables to the first power (k * sin(x), shared where it recurs),
  // then the powers (qd0 * qd0 is one node, shared by every monomial that has it)
  int product = -1;
  for (size_t v = 0; v < t.exponents.size(); ++v) {
    if (t.exponents[v] != 1) continue;
    product = product < 0 ? variables_[v].node : dag_.mul(product, variables_[v].node);
  }
  Signed out = product < 0 ? t.coefficient : times(product, t.coefficient);
  for (size_t v = 0; v < t.exponents.size(); ++v) {
    if (t.exponents[v] < 2) continue;
    out = times(raised(v, t.exponents[v]), out);
  }
  return out;
}

Signed PolynomialEmitter::horner(const std::vector<Term>& terms) {
  if (terms.size() == 1) return monomial(terms[0]);
  // the variable in most terms
  size_t best = 0;
  int best_count = 0;
  for (size_t v = 0; v < variables_.size(); ++v) {
    int count = 0;
    for (const Term& t : terms) count += t.exponents[v] > 0 ? 1 : 0;
    if (count > best_count) {
      best = v;
      best_count = count;
    }
  }
  if (best_count <= 1) {
    std::vector<Signed> parts;
    parts.reserve(terms.size());
    for (const Term& t : terms) parts.push_back(monomial(t));
    return sum(parts);
  }
  // factor out the variable's highest power common to those terms (qd0 * qd0: one node)
  int common = 0;
  for (const Term& t : terms) {
    if (t.exponents[best] > 0) common = common == 0 ? t.exponents[best] : std::min(common, t.exponents[best]);
  }
  std::vector<Term> with, without;
  for (const Term& t : terms) {
    if (t.exponents[best] > 0) {
      Term reduced = t;
      reduced.exponents[best] -= common;
      with.push_back(reduced);
    } else {
      without.push_back(t);
    }
  }
  const Signed factored = times(raised(best, common), horner(with));
  if (without.empty()) return factored;
  return sum({factored, horner(without)});
}

Signed PolynomialEmitter::emit_signed(const ex& polynomial) {
  // the state variables by hash (a symbol's hash is its serial number's): one look-up per factor
  std::unordered_multimap<unsigned, size_t> index;
  for (size_t v = 0; v < variables_.size(); ++v) index.emplace(variables_[v].symbol.gethash(), v);
  const auto variable = [&](const ex& f) -> int {
    for (auto [it, end] = index.equal_range(f.gethash()); it != end; ++it) {
      if (f.is_equal(variables_[it->second].symbol)) return static_cast<int>(it->second);
    }
    return -1;
  };
  // each term's exponents in the state and its coefficient (the other factors), read in one pass;
  // the coefficients of each monomial added once
  std::map<Exponents, exvector> grouped;  // ordered by exponents: deterministic
  exvector coefficient;
  const auto add_term = [&](const ex& t) {
    Exponents e(variables_.size(), 0);
    coefficient.clear();
    const auto take = [&](const ex& f) {
      const bool is_power = is_a<power>(f);
      const ex& base = is_power ? f.op(0) : f;
      const int v = is_a<symbol>(base) ? variable(base) : -1;
      if (v < 0) {
        // a state variable in a denominator or inside a function is no monomial
        // (a number, a parameter or its power holds none)
        if (!is_a<numeric>(f) && !is_a<symbol>(base) &&
            std::any_of(variables_.begin(), variables_.end(), [&](const StateVariable& s) { return f.has(s.symbol); }))
          throw std::invalid_argument("not a polynomial in the state: " + to_text(f));
        coefficient.push_back(f);
        return;
      }
      if (is_power && !(is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_pos_integer()))
        throw std::invalid_argument("not a polynomial in the state: " + to_text(f));
      e[static_cast<size_t>(v)] += is_power ? ex_to<numeric>(f.op(1)).to_int() : 1;
    };
    if (is_a<mul>(t)) {
      for (const ex& f : t) take(f);
    } else {
      take(t);
    }
    grouped[e].push_back(mul(coefficient));
  };
  const ex x = expand(polynomial);
  if (is_a<add>(x)) {
    for (const ex& t : x) add_term(t);
  } else if (!x.is_zero()) {
    add_term(x);
  }
  std::vector<Term> terms;
  for (const auto& [exponents, parts] : grouped) {
    const ex coefficient_sum = add(parts);  // of the terms of an expanded polynomial: zero only if it is 0
    if (coefficient_sum.is_zero()) continue;
    terms.push_back({exponents, pool_.intern(coefficient_sum, dag_)});
  }
  if (terms.empty()) return {1, dag_.leaf("S(0)")};
  return horner(terms);
}

int PolynomialEmitter::with_negated_constant(int node) {
  const Node n = dag_.node(node);
  if (n.op != Op::mul) return -1;
  for (const auto& [factor, other] : {std::pair{n.b, n.a}, std::pair{n.a, n.b}}) {
    const Node f = dag_.node(factor);
    // a constant factor, or one inside a factor that is itself a product
    const int negated_factor = f.op == Op::leaf ? pool_.negated(f.text, dag_) : with_negated_constant(factor);
    if (negated_factor >= 0) return dag_.mul(other, negated_factor);
  }
  return -1;
}

int PolynomialEmitter::negated(int node) {
  const Node n = dag_.node(node);
  if (n.op == Op::neg) return n.a;
  if (n.op == Op::sub) return dag_.sub(n.b, n.a);  // -(a - b) = b - a
  if (const int m = with_negated_constant(node); m >= 0) return m;
  if (n.op == Op::add) {  // -(a + b) = (-a) - b where -a takes the sign into a constant
    if (const int a = with_negated_constant(n.a); a >= 0) return dag_.sub(a, n.b);
    if (const int b = with_negated_constant(n.b); b >= 0) return dag_.sub(b, n.a);
  }
  return dag_.neg(node);
}

int PolynomialEmitter::emit(const ex& polynomial) {
  const Signed s = emit_signed(polynomial);
  if (s.sign > 0 || s.node < 0) return to_node(dag_, s);
  return negated(s.node);
}

}  // namespace bipedgen::codegen
