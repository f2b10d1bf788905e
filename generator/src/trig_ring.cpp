#include "bipedgen/trig_ring.hpp"

#include "bipedgen/expression_text.hpp"
#include "bipedgen/monomial_split.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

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
  combination_cache_.clear();
}

void TrigRing::add_angle(const BaseAngle& angle) {
  angles_.push_back(angle);
  cache_.clear();
  harmonic_cache_.clear();
  combination_cache_.clear();
}

std::vector<int> TrigRing::decompose(const ex& argument) const {
  if (auto hit = combination_cache_.find(argument); hit != combination_cache_.end()) return hit->second;
  std::vector<int> k = decompose_anew(argument);
  combination_cache_.emplace(argument, k);
  return k;
}

std::vector<int> TrigRing::decompose_anew(const ex& argument) const {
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
// A sum of expanded terms, marked as expanded: GiNaC's expand() of it is then the sum itself,
// not another pass over its terms.
ex expanded(const ex& sum) {
  if (is_a<add>(sum)) ex_to<basic>(sum).setflag(status_flags::expanded);
  return sum;
}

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
  bool changed = false;
  for (const ex& t : x) {
    terms.push_back(reduce_term(t));
    changed = changed || !are_ex_trivially_equal(terms.back(), t);
  }
  if (!changed) return x;  // already reduced: the expansion itself, not a copy of it
  return expanded(add(terms));
}

std::vector<std::pair<size_t, ex>> TrigRing::turning(const Direction& along) const {
  std::vector<std::pair<size_t, ex>> out;
  for (size_t j = 0; j < angles_.size(); ++j) {
    ex rate = 0;
    for (const auto& [v, w] : along) rate += angles_[j].in_coordinates.diff(v) * w;
    if (!rate.is_zero()) out.emplace_back(j, rate);
  }
  return out;
}

namespace {
// What a gradient looks for in each term: the symbols of its directions and the sines and
// cosines of the angles they turn, each a slot; a term's exponents are read into the slots.
struct Slots {
  struct Use {
    size_t direction;
    ex weight;  // w of w d/dv, or the angle's rate
  };
  std::vector<ex> symbol;                 // by slot
  std::vector<std::vector<Use>> plain;    // by slot: the directions along this symbol
  std::vector<std::vector<Use>> turning;  // by slot of a sine: the directions that turn its angle
  std::vector<int> cosine_of;             // by slot of a sine: its cosine's slot, else -1
  std::vector<int> angle_of;              // by slot of a turning angle's sine or cosine: the sine's slot, else -1
  std::unordered_multimap<unsigned, size_t> by_hash;

  size_t slot(const ex& v) {
    if (const int known = find(v); known >= 0) return static_cast<size_t>(known);
    symbol.push_back(v);
    plain.emplace_back();
    turning.emplace_back();
    cosine_of.push_back(-1);
    angle_of.push_back(-1);
    by_hash.emplace(v.gethash(), symbol.size() - 1);
    return symbol.size() - 1;
  }
  [[nodiscard]] int find(const ex& v) const {
    for (auto [it, end] = by_hash.equal_range(v.gethash()); it != end; ++it) {
      if (symbol[it->second].is_equal(v)) return static_cast<int>(it->second);
    }
    return -1;
  }
};
}  // namespace

std::vector<ex> TrigRing::gradient(const ex& e, const std::vector<Direction>& directions) const {
  Slots slots;
  for (size_t d = 0; d < directions.size(); ++d) {
    for (const auto& [v, w] : directions[d]) slots.plain[slots.slot(v)].push_back({d, w});
    for (const auto& [j, rate] : turning(directions[d])) {
      const size_t s = slots.slot(angles_[j].s), c = slots.slot(angles_[j].c);
      slots.turning[s].push_back({d, rate});
      slots.cosine_of[s] = static_cast<int>(c);
      slots.angle_of[s] = slots.angle_of[c] = static_cast<int>(s);
    }
  }
  // each term t: w p t / v for v^p; for an angle, t = K s^p c^r (r <= 1 in the ring) gives
  // K p s^(p-1) c (r = 0) or, with c^2 = 1 - s^2, K (p s^(p-1) - (p + 1) s^(p+1)) (r = 1)
  std::vector<exvector> out(directions.size());
  std::vector<int> exponent(slots.symbol.size(), 0);
  std::vector<size_t> touched;
  std::vector<size_t> seen(slots.symbol.size(), 0);  // the term (stamp) an angle was last taken for
  size_t stamp = 0;
  const auto put = [&](size_t d, const ex& term) { out[d].push_back(is_a<add>(term) ? expand(term) : term); };
  // false where t is not a monomial or not reduced in an angle it turns
  const auto term_derivative = [&](const ex& t) {
    touched.clear();
    ++stamp;
    bool monomial = true;
    const auto read = [&](const ex& f) {
      if (is_a<numeric>(f)) return;
      const bool is_power = is_a<power>(f);
      const ex& base = is_power ? f.op(0) : f;
      if (!is_a<symbol>(base) || (is_power && !(is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_integer()))) {
        monomial = false;
        return;
      }
      if (const int slot = slots.find(base); slot >= 0) {
        exponent[static_cast<size_t>(slot)] = is_power ? ex_to<numeric>(f.op(1)).to_int() : 1;
        touched.push_back(static_cast<size_t>(slot));
      }
    };
    if (is_a<mul>(t)) {
      for (const ex& f : t) read(f);
    } else {
      read(t);
    }
    bool fine = monomial;
    for (const size_t slot : touched) {
      const int p = exponent[slot];
      const ex& v = slots.symbol[slot];
      for (const Slots::Use& u : slots.plain[slot]) put(u.direction, t * pow(v, -1) * u.weight * p);
    }
    // the angles that turn, each once, touched by its sine or its cosine
    for (const size_t slot : touched) {
      const int angle = slots.angle_of[slot];
      if (!fine || angle < 0 || seen[static_cast<size_t>(angle)] == stamp) continue;
      const auto s = static_cast<size_t>(angle), c = static_cast<size_t>(slots.cosine_of[s]);
      seen[s] = stamp;
      const int p = exponent[s], r = exponent[c];
      const ex& sine = slots.symbol[s];
      const ex& cosine = slots.symbol[c];
      for (const Slots::Use& u : slots.turning[s]) {
        if (r == 0) {
          put(u.direction, t * cosine * pow(sine, -1) * u.weight * p);
        } else if (r == 1) {
          const ex rest = t * pow(cosine, -1) * u.weight;
          if (p != 0) put(u.direction, rest * pow(sine, -1) * p);
          put(u.direction, rest * sine * (-(p + 1)));
        } else {
          fine = false;  // c^2 or a power of 1/c: not a reduced ring polynomial
        }
      }
    }
    for (const size_t slot : touched) exponent[slot] = 0;
    return fine;
  };
  bool termwise = true;
  if (is_a<add>(e)) {
    for (auto t = e.begin(); t != e.end() && termwise; ++t) termwise = term_derivative(*t);
  } else {
    termwise = term_derivative(e);
  }
  std::vector<ex> result;
  result.reserve(directions.size());
  for (size_t d = 0; d < directions.size(); ++d) {
    if (termwise) {
      result.push_back(expanded(add(out[d])));  // monomials, and expanded sums of them
      continue;
    }
    ex by_ginac = 0;
    for (const auto& [v, w] : directions[d]) by_ginac += w * e.diff(v);
    for (const auto& [j, rate] : turning(directions[d])) {
      by_ginac += rate * (angles_[j].c * e.diff(angles_[j].s) - angles_[j].s * e.diff(angles_[j].c));
    }
    result.push_back(reduce(by_ginac));
  }
  return result;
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
  // s = (z - 1/z)/(2i), c = (z + 1/z)/2; group z^k with z^-k. Only the angles the monomial
  // has get a z (the others' frequencies are 0): a term's exponents are read for those alone.
  std::vector<symbol> z;
  std::vector<size_t> angle_of_z;
  exmap m;
  for (size_t j = 0; j < angles_.size(); ++j) {
    const BaseAngle& a = angles_[j];
    if (!monomial.has(a.s) && !monomial.has(a.c)) continue;
    z.emplace_back("z_" + a.name);
    angle_of_z.push_back(j);
    m[a.s] = (z.back() - pow(z.back(), -1)) / (2 * I);
    m[a.c] = (z.back() + pow(z.back(), -1)) / 2;
  }
  const ex laurent = expand(monomial.subs(m, subs_options::no_pattern));
  std::map<std::vector<int>, ex> coefficient;
  const auto add_term = [&](const ex& term) {
    std::vector<int> k(angles_.size(), 0);
    ex rest = term;
    for (size_t j = 0; j < z.size(); ++j) {
      const int d = term.degree(z[j]);
      k[angle_of_z[j]] = d != 0 ? d : term.ldegree(z[j]);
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
  exvector out;
  for (const auto& [k, ab] : by_frequency) {
    const ex arg = harmonic_term(k);
    out.push_back(expand(add(ab.first)) * cos(arg));
    out.push_back(expand(add(ab.second)) * sin(arg));
  }
  return add(out);
}

}  // namespace bipedgen
