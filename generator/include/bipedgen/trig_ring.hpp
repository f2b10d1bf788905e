#pragma once
// Trigonometric canonical form.
//
// GiNaC does not apply sin^2 + cos^2 = 1 or the angle-sum identities by
// itself, so equality of two trigonometric expressions is not decidable by
// subtraction alone. TrigRing maps every sin/cos of an integer combination of
// the model's base angles to a polynomial in s_j = sin(x_j), c_j = cos(x_j),
// reduced modulo s_j^2 + c_j^2 - 1 (c_j appears at most to the first power).
// In that ring the representation is unique, so "a == b" is decided exactly
// by "reduce(a - b) == 0". All symbolic mechanics is done inside the ring.
#include <ginac/ginac.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "bipedgen/ex_hash.hpp"

namespace bipedgen {

struct BaseAngle {
  std::string name;
  GiNaC::symbol angle;       // the angle as a symbol (for display: th1L)
  GiNaC::symbol s;           // ring variable sin(angle)
  GiNaC::symbol c;           // ring variable cos(angle)
  GiNaC::ex in_coordinates;  // the angle as a function of coordinates/parameters
};

class TrigRing {
 public:
  // Registers a base angle. `in_coordinates` must be linear in at most one
  // coordinate (e.g. th1L = d1L/R) or a plain symbol (th2L, beta).
  void add_angle(const std::string& name, const GiNaC::symbol& angle, const GiNaC::ex& in_coordinates,
                 const GiNaC::symbol* coordinate = nullptr);
  // Registers an angle of another ring, keeping its symbols (s, c): a ring of
  // other base angles over the same variables (e.g. the emitter's).
  void add_angle(const BaseAngle& angle);

  // The integer combination k with argument = sum_j k_j x_j over the base
  // angles, in angle order. Throws std::invalid_argument for anything else.
  std::vector<int> combination(const GiNaC::ex& argument) const { return decompose(argument); }

  // sin/cos of arbitrary integer combinations -> reduced ring polynomial.
  // Throws std::invalid_argument for an argument that is not such a combination.
  GiNaC::ex from_expression(const GiNaC::ex& e) const;
  // Expands and reduces c_j^2 -> 1 - s_j^2 for every angle.
  GiNaC::ex reduce(const GiNaC::ex& e) const;
  // A derivative sum_v w_v d/dv along symbols v (coordinates, rates: d/dt is
  // sum q' d/dq + q'' d/dq'); the chain rule takes it through the angles.
  using Direction = std::vector<std::pair<GiNaC::symbol, GiNaC::ex>>;
  // Partial derivative with respect to a coordinate, inside the ring.
  GiNaC::ex diff(const GiNaC::ex& e, const GiNaC::symbol& q) const { return derivative(e, {{q, 1}}); }
  GiNaC::ex derivative(const GiNaC::ex& e, const Direction& along) const { return gradient(e, {along}).front(); }
  // The derivatives of e along each direction, reduced, in one pass over e: on an expanded ring
  // polynomial term by term, each term's derivatives one or two monomials written down directly
  // (no expansion of the whole); anything else is differentiated by GiNaC and reduced.
  std::vector<GiNaC::ex> gradient(const GiNaC::ex& e, const std::vector<Direction>& directions) const;
  // Exact zero test (also for rational functions of ring variables).
  bool is_zero(const GiNaC::ex& e) const;

  // Back to functions: s_j -> sin(x_j(q)) for numeric evaluation.
  GiNaC::ex to_trig(const GiNaC::ex& e) const;
  // Product-to-sum form, sum of a_k cos(k.x) + b_k sin(k.x) over base-angle
  // symbols; unique and close to how the paper prints its formulas.
  GiNaC::ex to_harmonic(const GiNaC::ex& e) const;

  // For display: derived-angle coordinates written through their angle
  // (d1L -> R*th1L), so printed and derived formulas read like the paper.
  GiNaC::ex in_angles(const GiNaC::ex& e) const { return e.subs(coordinate_to_angle_); }

  const std::vector<BaseAngle>& angles() const { return angles_; }
  // True when e contains a ring variable (a sin or cos).
  bool depends_on_angles(const GiNaC::ex& e) const;
  // Ring variables s_j, c_j, in angle order.
  GiNaC::lst ring_variables() const;

 private:
  std::pair<GiNaC::ex, GiNaC::ex> sin_cos(const GiNaC::ex& argument) const;
  std::vector<int> decompose(const GiNaC::ex& argument) const;  // remembered per argument
  std::vector<int> decompose_anew(const GiNaC::ex& argument) const;
  GiNaC::ex harmonic_term(const std::vector<int>& k) const;
  struct Harmonic {
    std::vector<int> k;  // frequency vector, first non-zero entry positive
    GiNaC::ex cos_coefficient, sin_coefficient;
  };
  std::vector<Harmonic> harmonics_of(const GiNaC::ex& monomial) const;
  // The base angles that move along `along`, with d x_j / d(along) (the chain rule through in_coordinates).
  std::vector<std::pair<size_t, GiNaC::ex>> turning(const Direction& along) const;

  std::vector<BaseAngle> angles_;
  GiNaC::exmap coordinate_to_angle_;  // d1L -> R*th1L, used on arguments only
  mutable std::map<std::vector<int>, std::pair<GiNaC::ex, GiNaC::ex>> cache_;
  mutable std::map<GiNaC::ex, std::vector<Harmonic>, GiNaC::ex_is_less> harmonic_cache_;
  mutable ExHashMap<std::vector<int>> combination_cache_;
};

}  // namespace bipedgen
