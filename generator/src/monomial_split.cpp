#include "bipedgen/monomial_split.hpp"

#include <algorithm>
#include <set>

namespace bipedgen {
using namespace GiNaC;

MonomialMap split_monomials(const ex& e, const lst& variables) {
  MonomialMap parts;
  std::set<ex, ex_is_less> lookup(variables.begin(), variables.end());
  const auto is_variable = [&](const ex& f) {
    // expanded terms are products of symbols and their powers: look them up
    if (is_a<symbol>(f)) return lookup.contains(f);
    if (is_a<power>(f) && is_a<symbol>(f.op(0))) return lookup.contains(f.op(0));
    if (is_a<numeric>(f)) return false;
    return std::any_of(variables.begin(), variables.end(), [&](const ex& v) { return f.has(v); });
  };
  // each product and each sum built once from its parts (term by term, a coefficient of m terms
  // took m additions, each copying the sum so far)
  std::map<ex, exvector, ex_is_less> coefficients;
  exvector mono, coef;
  const auto add_term = [&](const ex& t) {
    mono.clear();
    coef.clear();
    if (is_a<mul>(t)) {
      for (const ex& f : t) (is_variable(f) ? mono : coef).push_back(f);
    } else {
      (is_variable(t) ? mono : coef).push_back(t);
    }
    coefficients[mul(mono)].push_back(mul(coef));
  };
  const ex x = expand(e);
  if (is_a<add>(x)) {
    for (const ex& t : x) add_term(t);
  } else if (!x.is_zero()) {
    add_term(x);
  }
  for (auto& [m, terms] : coefficients) parts.emplace_hint(parts.end(), m, add(terms));
  return parts;
}

}  // namespace bipedgen
