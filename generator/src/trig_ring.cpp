#include "bipedgen/trig_ring.hpp"

#include "bipedgen/expression_text.hpp"

#include <algorithm>
#include <stdexcept>

namespace bipedgen {
using namespace GiNaC;

void TrigRing::add_angle(const std::string& name, const symbol& angle,
                         const ex& in_coordinates, const symbol* coordinate) {
  angles_.push_back({name, angle, symbol("s_" + name), symbol("c_" + name),
                     in_coordinates});
  if (coordinate != nullptr) {
    // in_coordinates = k * coordinate  =>  coordinate = angle / k
    const ex k = in_coordinates.diff(*coordinate);
    coordinate_to_angle_[*coordinate] = angle / k;
  }
  cache_.clear();
}

std::vector<int> TrigRing::decompose(const ex& argument) const {
  ex rest = argument.subs(coordinate_to_angle_).expand();
  std::vector<int> k(angles_.size(), 0);
  for (size_t j = 0; j < angles_.size(); ++j) {
    const ex kj = rest.coeff(angles_[j].angle, 1);
    if (!is_a<numeric>(kj) || !ex_to<numeric>(kj).is_integer()) {
      throw std::invalid_argument("trigonometric argument '" + to_text(argument) +
                                  "' is not an integer combination of the base angles");
    }
    k[j] = ex_to<numeric>(kj).to_int();
    rest = (rest - kj * angles_[j].angle).expand();
  }
  if (!rest.is_zero()) {
    throw std::invalid_argument("trigonometric argument '" + to_text(argument) +
                                "' has a part that is not a base angle: " + to_text(rest));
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
  TrigToRing(const TrigRing& r, std::pair<ex, ex> (TrigRing::*f)(const ex&) const)
      : ring(r), sc(f) {}
  ex operator()(const ex& e) override {
    if (is_ex_the_function(e, sin)) return (ring.*sc)(e.op(0)).first;
    if (is_ex_the_function(e, cos)) return (ring.*sc)(e.op(0)).second;
    if (is_a<function>(e)) {
      throw std::invalid_argument("unsupported function '" + to_text(e) +
                                  "': only sin and cos of base angles are allowed");
    }
    return e.map(*this);
  }
};
}  // namespace

ex TrigRing::from_expression(const ex& e) const {
  TrigToRing convert(*this, &TrigRing::sin_cos);
  return reduce(convert(e));
}

ex TrigRing::reduce(const ex& e) const {
  ex r = expand(e);
  for (const BaseAngle& a : angles_) {
    if (r.ldegree(a.c) < 0) continue;  // a cosine in a denominator: leave it
    const int deg = r.degree(a.c);
    if (deg < 2) continue;
    ex out = 0;
    for (int k = 0; k <= deg; ++k) {
      const ex co = r.coeff(a.c, k);
      if (co.is_zero()) continue;
      out += co * pow(a.c, k % 2) * pow(1 - pow(a.s, 2), k / 2);
    }
    r = expand(out);
  }
  return r;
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

bool TrigRing::is_zero(const ex& e) const {
  const ex r = reduce(e);
  if (r.is_zero()) return true;
  const ex n = numer(normal(r));
  return reduce(n).is_zero() || normal(reduce(n)).is_zero();
}

ex TrigRing::to_trig(const ex& e) const {
  exmap m;
  for (const BaseAngle& a : angles_) {
    m[a.s] = sin(a.in_coordinates);
    m[a.c] = cos(a.in_coordinates);
  }
  return e.subs(m);
}

bool TrigRing::depends_on_angles(const ex& e) const {
  for (const BaseAngle& a : angles_) {
    if (e.has(a.s) || e.has(a.c)) return true;
  }
  return false;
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

ex TrigRing::to_harmonic(const ex& e) const {
  // s = (z - 1/z)/(2i), c = (z + 1/z)/2; group z^k with z^-k.
  std::vector<symbol> z;
  exmap m;
  for (const BaseAngle& a : angles_) {
    z.emplace_back("z_" + a.name);
    m[a.s] = (z.back() - pow(z.back(), -1)) / (2 * I);
    m[a.c] = (z.back() + pow(z.back(), -1)) / 2;
  }
  const ex laurent = expand(e.subs(m));
  std::map<std::vector<int>, ex> coefficient;  // by exponent vector
  const auto add_term = [&](const ex& term) {
    std::vector<int> k(z.size(), 0);
    ex rest = term;
    for (size_t j = 0; j < z.size(); ++j) {
      const int d = term.degree(z[j]);
      const int l = term.ldegree(z[j]);
      k[j] = d != 0 ? d : l;
      rest = rest.subs(z[j] == 1);
    }
    coefficient[k] += rest;
  };
  if (is_a<add>(laurent)) {
    for (const ex& t : laurent) add_term(t);
  } else if (!laurent.is_zero()) {
    add_term(laurent);
  }
  ex out = 0;
  for (const auto& [k, ck] : coefficient) {
    // canonical direction: first non-zero exponent positive
    auto first = std::find_if(k.begin(), k.end(), [](int v) { return v != 0; });
    if (first == k.end()) {
      out += normal(ck);
      continue;
    }
    std::vector<int> mirror(k.size());
    for (size_t j = 0; j < k.size(); ++j) mirror[j] = -k[j];
    const bool has_mirror = coefficient.count(mirror) > 0;
    if (*first < 0 && has_mirror) continue;  // handled with its mirror
    const ex cm = has_mirror ? coefficient.at(mirror) : ex(0);
    const ex arg = harmonic_term(k);
    out += normal(ck + cm) * cos(arg) + normal(I * (ck - cm)) * sin(arg);
  }
  return out;
}

}  // namespace bipedgen
