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
  const auto add_term = [&](const ex& t) {
    ex mono = 1, coef = 1;
    if (is_a<mul>(t)) {
      for (const ex& f : t) (is_variable(f) ? mono : coef) *= f;
    } else {
      (is_variable(t) ? mono : coef) *= t;
    }
    parts[mono] += coef;
  };
  const ex x = expand(e);
  if (is_a<add>(x)) {
    for (const ex& t : x) add_term(t);
  } else if (!x.is_zero()) {
    add_term(x);
  }
  return parts;
}

}  // namespace bipedgen
