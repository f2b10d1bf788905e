#include "bipedgen/expression_text.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

namespace bipedgen {
using namespace GiNaC;

namespace {

std::string numeric_text(const numeric& n) {
  std::ostringstream out;
  out << n;
  return out.str();
}

std::string text(const ex& e);

// A sum whose first term in text order is negative: printed as -(...) so
// that (b - a) and -(a - b) give the same text.
// Text of a term split into its sign and its magnitude.
std::pair<std::string, bool> signed_text(const ex& term) {
  std::string s = text(term);
  if (!s.empty() && s[0] == '-') return {s.substr(1), true};
  return {s, false};
}

bool leading_term_negative(const ex& sum) {
  std::pair<std::string, bool> first;
  bool seen = false;
  for (const ex& t : sum) {
    auto st = signed_text(t);
    if (!seen || st < first) first = st;
    seen = true;
  }
  return first.second;
}

std::string factor_text(const ex& e) {
  std::string t = text(e);
  if (is_a<add>(e) || (is_a<numeric>(e) && (!ex_to<numeric>(e).is_integer() || ex_to<numeric>(e).is_negative()))) {
    return "(" + t + ")";
  }
  return t;
}

// (a - b)^n with a sum base whose first term is negative: print (b - a)^n,
// with the sign (-1)^n returned through `flip`.
std::string power_text(const ex& base_in, const ex& exponent, bool* flip = nullptr) {
  ex base = base_in;
  if (is_a<add>(base) && is_a<numeric>(exponent) && ex_to<numeric>(exponent).is_integer() && leading_term_negative(base)) {
    const bool odd = ex_to<numeric>(exponent).is_odd();
    if (!odd || flip != nullptr) {
      base = expand(-base);
      if (flip != nullptr) *flip = odd;
    }
  }
  std::string b = text(base);
  if (is_a<add>(base) || is_a<mul>(base) || is_a<power>(base) || is_a<numeric>(base)) b = "(" + b + ")";
  std::string x = text(exponent);
  if (!(is_a<numeric>(exponent) && ex_to<numeric>(exponent).is_pos_integer()) && !is_a<symbol>(exponent)) x = "(" + x + ")";
  return b + "^" + x;
}

std::string mul_text(const ex& e) {
  numeric coefficient = 1;
  std::vector<std::string> top, bottom;
  for (const ex& f : e) {
    if (is_a<numeric>(f)) {
      coefficient *= ex_to<numeric>(f);
    } else if (is_a<add>(f) && leading_term_negative(f)) {
      coefficient *= -1;
      top.push_back("(" + text(expand(-f)) + ")");
    } else if (is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_negative()) {
      const ex inverse = pow(f.op(0), -f.op(1));
      bool flip = false;
      bottom.push_back(is_a<power>(inverse) ? power_text(inverse.op(0), inverse.op(1), &flip) : factor_text(inverse));
      if (flip) coefficient *= -1;
    } else if (is_a<power>(f)) {
      bool flip = false;
      top.push_back(power_text(f.op(0), f.op(1), &flip));
      if (flip) coefficient *= -1;
    } else {
      top.push_back(factor_text(f));
    }
  }
  std::sort(top.begin(), top.end());
  std::sort(bottom.begin(), bottom.end());
  std::string out;
  const numeric num = coefficient.numer(), den = coefficient.denom();
  if (num == -1)
    out = "-";
  else if (num != 1)
    out = numeric_text(num) + (top.empty() ? "" : "*");
  if (top.empty() && (num == 1 || num == -1)) out += "1";
  for (size_t i = 0; i < top.size(); ++i) out += (i > 0 ? "*" : "") + top[i];
  if (den != 1) bottom.insert(bottom.begin(), numeric_text(den));
  if (bottom.size() == 1)
    out += "/" + bottom[0];
  else if (bottom.size() > 1) {
    out += "/(";
    for (size_t i = 0; i < bottom.size(); ++i) out += (i > 0 ? "*" : "") + bottom[i];
    out += ")";
  }
  return out;
}

std::string add_text(const ex& e) {
  std::vector<std::pair<std::string, bool>> terms;  // magnitude text, negative
  for (const ex& t : e) terms.push_back(signed_text(t));
  std::sort(terms.begin(), terms.end());
  std::string out;
  for (size_t i = 0; i < terms.size(); ++i) {
    if (i == 0)
      out += terms[i].second ? "-" : "";
    else
      out += terms[i].second ? " - " : " + ";
    out += terms[i].first;
  }
  return out;
}

std::string text(const ex& e) {
  if (is_a<symbol>(e)) return ex_to<symbol>(e).get_name();
  if (is_a<numeric>(e)) return numeric_text(ex_to<numeric>(e));
  if (is_a<add>(e)) return add_text(e);
  if (is_a<mul>(e)) return mul_text(e);
  if (is_a<power>(e)) {
    if (is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_negative()) {
      const ex inverse = pow(e.op(0), -e.op(1));
      return "1/" + (is_a<power>(inverse) ? power_text(inverse.op(0), inverse.op(1)) : factor_text(inverse));
    }
    return power_text(e.op(0), e.op(1));
  }
  if (is_a<function>(e)) {
    std::string out = ex_to<function>(e).get_name() + "(";
    for (size_t i = 0; i < e.nops(); ++i) out += (i > 0 ? ", " : "") + text(e.op(i));
    return out + ")";
  }
  std::ostringstream out;  // constants (Pi, I) and anything else
  out << e;
  return out.str();
}

}  // namespace

std::string to_text(const ex& e) { return text(e); }

}  // namespace bipedgen
