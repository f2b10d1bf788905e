#include "bipedgen/trig_ring.hpp"

#include "bipedgen/expression_text.hpp"
#include "bipedgen/monomial_split.hpp"

#include <algorithm>
#include <stdexcept>

namespace bipedgen {
using namespace GiNaC;

void TrigRing::add_angle(const std::string& name, const symbol& angle, const ex& in_coordinates, const symbol* coordinate) {
  angles_.push_back({name, angle, symbol("s_" + name), symbol("c_" + name), in_coordinates});
  if (coordinate != nullptr) {
    // in_coordinates = k * coordinate  =>  coordinate = angle / k
    const ex k = in_coordinates.diff(*coordinate);
    coordinate_to_angle_[*coordinate] = angle / k;
  }
  cache_.clear();
  harmonic_cache_.clear();
}

void TrigRing::add_angle(const BaseAngle& angle) {
  angles_.push_back(angle);
  cache_.clear();
  harmonic_cache_.clear();
}

std::vector<int> TrigRing::decompose(const ex& argument) const {
  ex rest = argument.subs(coordinate_to_angle_, subs_options::no_pattern).expand();
  std::vector<int> k(angles_.size(), 0);
  for (size_t j = 0; j < angles_.size(); ++j) {
    const ex kj = rest.coeff(angles_[j].angle, 1);
    if (!is_a<numeric>(kj) || !ex_to<numeric>(kj).is_integer()) {
      throw std::invalid_argument("trigonometric argument '" + to_text(argument) + "' is not an integer combination of the base angles");
    }
    k[j] = ex_to<numeric>(kj).to_int();
    rest = (rest - kj * angles_[j].angle).expand();
  }
  if (!rest.is_zero()) {
    throw std::invalid_argument("trigonometric argument '" + to_text(argument) + "' has a part that is not a base angle: " + to_text(rest));
  }
  return k;
}

std::pair<ex, ex> TrigRing::sin_cos(const ex& argument) const {
  const std::vector<int> k = decompose(argument);
  if (auto hit = cache_.find(k); hit != cache_.end()) return hit->second;
  ex s = 0, c = 1;
  for (size_t j = 0; j < angles_.size(); ++j) {
    const int steps = k[j] < 0 ? -k[j] : k[j];
    const ex sj = k[j] < 0 ? ex(-angles_[j].s) : ex(angles_[j].s);
    const ex cj = angles_[j].c;
    for (int n = 0; n < steps; ++n) {
      const ex s_next = expand(s * cj + c * sj);
      const ex c_next = expand(c * cj - s * sj);
      s = s_next;
      c = c_next;
    }
  }
  auto result = std::make_pair(reduce(s), reduce(c));
  cache_.emplace(k, result);
  return result;
}

namespace {
struct TrigToRing : map_function {
  const TrigRing& ring;
  std::pair<ex, ex> (TrigRing::*sc)(const ex&) const;
  TrigToRing(const TrigRing& r, std::pair<ex, ex> (TrigRing::*f)(const ex&) const) : ring(r), sc(f) {}
  ex operator()(const ex& e) override {
    if (is_ex_the_function(e, sin)) return (ring.*sc)(e.op(0)).first;
    if (is_ex_the_function(e, cos)) return (ring.*sc)(e.op(0)).second;
    if (is_a<function>(e)) {
      throw std::invalid_argument("unsupported function '" + to_text(e) + "': only sin and cos of base angles are allowed");
    }
    return e.map(*this);
  }
};
}  // namespace

ex TrigRing::from_expression(const ex& e) const {
  TrigToRing convert(*this, &TrigRing::sin_cos);
  return reduce(convert(e));
}

namespace {
// c^k -> c^(k mod 2) (1 - s^2)^(k div 2) for every angle, in one term.
ex reduce_factor(const ex& f, const std::map<ex, ex, ex_is_less>& sine_of) {
  if (!is_a<power>(f)) return f;
  const auto hit = sine_of.find(f.op(0));
  if (hit == sine_of.end() || !is_a<numeric>(f.op(1))) return f;
  const numeric k = ex_to<numeric>(f.op(1));
  if (!k.is_pos_integer() || k < 2) return f;
  const int n = k.to_int();
  return pow(f.op(0), n % 2) * pow(1 - pow(hit->second, 2), n / 2);
}
}  // namespace

ex TrigRing::reduce(const ex& e) const {
  std::map<ex, ex, ex_is_less> sine_of;
  for (const BaseAngle& a : angles_) sine_of[a.c] = a.s;
  const auto reduce_term = [&](const ex& t) -> ex {
    if (is_a<mul>(t)) {
      exvector factors;
      bool changed = false;
      for (const ex& f : t) {
        factors.push_back(reduce_factor(f, sine_of));
        changed = changed || !are_ex_trivially_equal(factors.back(), f);
      }
      return changed ? expand(mul(factors)) : t;
    }
    const ex r = reduce_factor(t, sine_of);
    return are_ex_trivially_equal(r, t) ? t : expand(r);
  };
  const ex x = expand(e);
  if (!is_a<add>(x)) return reduce_term(x);
  exvector terms;
  terms.reserve(x.nops());
  for (const ex& t : x) terms.push_back(reduce_term(t));
  return add(terms);
}

ex TrigRing::diff(const ex& e, const symbol& q) const {
  ex d = e.diff(q);
  for (const BaseAngle& a : angles_) {
    const ex dx = a.in_coordinates.diff(q);
    if (dx.is_zero()) continue;
    d += dx * (a.c * e.diff(a.s) - a.s * e.diff(a.c));
  }
  return reduce(d);
}

namespace {
// A reduced, expanded expression whose denominators are all monomials is
// zero only if it is literally 0; a sum in a denominator needs normal().
bool has_sum_in_denominator(const ex& e) {
  if (is_a<power>(e) && is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_negative() && is_a<add>(e.op(0))) {
    return true;
  }
  for (size_t i = 0; i < e.nops(); ++i) {
    if (has_sum_in_denominator(e.op(i))) return true;
  }
  return false;
}
}  // namespace

bool TrigRing::is_zero(const ex& e) const {
  const ex r = reduce(e);
  if (r.is_zero()) return true;
  if (!has_sum_in_denominator(r)) return false;
  const ex n = numer(normal(r));
  return reduce(n).is_zero() || normal(reduce(n)).is_zero();
}

ex TrigRing::to_trig(const ex& e) const {
  exmap m;
  for (const BaseAngle& a : angles_) {
    m[a.s] = sin(a.in_coordinates);
    m[a.c] = cos(a.in_coordinates);
  }
  return e.subs(m, subs_options::no_pattern);
}

bool TrigRing::depends_on_angles(const ex& e) const {
  return std::ranges::any_of(angles_, [&](const BaseAngle& a) { return e.has(a.s) || e.has(a.c); });
}

lst TrigRing::ring_variables() const {
  lst v;
  for (const BaseAngle& a : angles_) {
    v.append(a.s);
    v.append(a.c);
  }
  return v;
}

ex TrigRing::harmonic_term(const std::vector<int>& k) const {
  ex arg = 0;
  for (size_t j = 0; j < angles_.size(); ++j) arg += k[j] * angles_[j].angle;
  return arg;
}

std::vector<TrigRing::Harmonic> TrigRing::harmonics_of(const ex& monomial) const {
  if (auto hit = harmonic_cache_.find(monomial); hit != harmonic_cache_.end()) return hit->second;
  // s = (z - 1/z)/(2i), c = (z + 1/z)/2; group z^k with z^-k
  std::vector<symbol> z;
  exmap m;
  for (const BaseAngle& a : angles_) {
    z.emplace_back("z_" + a.name);
    m[a.s] = (z.back() - pow(z.back(), -1)) / (2 * I);
    m[a.c] = (z.back() + pow(z.back(), -1)) / 2;
  }
  const ex laurent = expand(monomial.subs(m, subs_options::no_pattern));
  std::map<std::vector<int>, ex> coefficient;
  const auto add_term = [&](const ex& term) {
    std::vector<int> k(z.size(), 0);
    ex rest = term;
    for (size_t j = 0; j < z.size(); ++j) {
      const int d = term.degree(z[j]);
      k[j] = d != 0 ? d : term.ldegree(z[j]);
      rest = rest.subs(z[j] == 1);
    }
    coefficient[k] += rest;
  };
  if (is_a<add>(laurent)) {
    for (const ex& t : laurent) add_term(t);
  } else {
    add_term(laurent);
  }
  std::vector<Harmonic> out;
  for (const auto& [k, ck] : coefficient) {
    auto first = std::find_if(k.begin(), k.end(), [](int v) { return v != 0; });
    std::vector<int> mirror(k.size());
    for (size_t j = 0; j < k.size(); ++j) mirror[j] = -k[j];
    if (first != k.end() && *first < 0) continue;  // taken with its mirror
    const ex cm = first == k.end() ? ex(0) : (coefficient.contains(mirror) ? coefficient.at(mirror) : ex(0));
    if (first == k.end()) {
      out.push_back({k, ck, 0});
    } else {
      out.push_back({k, expand(ck + cm), expand(I * (ck - cm))});
    }
  }
  harmonic_cache_.emplace(monomial, out);
  return out;
}

ex TrigRing::to_harmonic(const ex& e) const {
  // Convert each distinct ring monomial once, then collect by frequency (the terms of each
  // sum gathered first and added once: adding them one by one is quadratic in their number).
  std::map<std::vector<int>, std::pair<exvector, exvector>> by_frequency;
  for (const auto& [monomial, coefficient] : split_monomials(reduce(e), ring_variables())) {
    for (const Harmonic& h : harmonics_of(monomial)) {
      auto& [a, b] = by_frequency[h.k];
      a.push_back(coefficient * h.cos_coefficient);
      b.push_back(coefficient * h.sin_coefficient);
    }
  }
  ex out = 0;
  for (const auto& [k, ab] : by_frequency) {
    const ex arg = harmonic_term(k);
    out += expand(add(ab.first)) * cos(arg) + expand(add(ab.second)) * sin(arg);
  }
  return out;
}

}  // namespace bipedgen
