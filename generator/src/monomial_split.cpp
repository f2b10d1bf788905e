#include "bipedgen/monomial_split.hpp"

namespace bipedgen {
using namespace GiNaC;

MonomialMap split_monomials(const ex& e, const lst& variables) {
  MonomialMap parts;
  const auto is_variable = [&](const ex& f) {
    for (const ex& v : variables) if (f.has(v)) return true;
    return false;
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
