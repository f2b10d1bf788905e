// The canonical form must decide trigonometric identities exactly.
#include <catch2/catch.hpp>

#include "bipedgen/trig_ring.hpp"

using namespace GiNaC;
using bipedgen::TrigRing;

namespace {
struct Ring {
  symbol a{"a"}, b{"b"}, d{"d"}, R{"R"}, th{"th"};
  TrigRing ring;
  Ring() {
    ring.add_angle("a", a, a);
    ring.add_angle("b", b, b);
    ring.add_angle("th", th, d / R, &d);  // th = d/R, as the rolling foot
  }
  bool same(const ex& x, const ex& y) const { return ring.is_zero(ring.from_expression(x - y)); }
};
}  // namespace

TEST_CASE("canonical form proves identities", "[trig]") {
  Ring r;
  CHECK(r.same(pow(sin(r.a), 2) + pow(cos(r.a), 2), 1));
  CHECK(r.same(sin(r.a + r.b), sin(r.a) * cos(r.b) + cos(r.a) * sin(r.b)));
  CHECK(r.same(cos(2 * r.a), 1 - 2 * pow(sin(r.a), 2)));
  CHECK(r.same(sin(3 * r.a), 3 * sin(r.a) - 4 * pow(sin(r.a), 3)));
  CHECK(r.same(cos(r.a - r.b), cos(r.a) * cos(r.b) + sin(r.a) * sin(r.b)));
  CHECK(r.same(pow(cos(r.a), 4) - pow(sin(r.a), 4), cos(2 * r.a)));
  // derived angle: arguments in the coordinate d are rewritten through th
  CHECK(r.same(sin(r.a + r.d / r.R), sin(r.a) * cos(r.d / r.R) + cos(r.a) * sin(r.d / r.R)));
  CHECK(r.same(cos(r.d / r.R - r.b) * 2 * r.R, 2 * r.R * cos(r.b - r.d / r.R)));
}

TEST_CASE("canonical form refutes non-identities", "[trig]") {
  Ring r;
  CHECK_FALSE(r.same(sin(r.a + r.b), sin(r.a) + sin(r.b)));
  CHECK_FALSE(r.same(pow(sin(r.a), 2) + pow(cos(r.a), 2), 1 + r.R));
  CHECK_FALSE(r.same(cos(2 * r.a), 1 - pow(sin(r.a), 2)));
  CHECK_FALSE(r.same(cos(r.a - r.b), cos(r.b + r.a)));
  CHECK_FALSE(r.same(sin(r.d / r.R), sin(2 * r.d / r.R)));
}

TEST_CASE("canonical form is unique: reduced polynomials have c^k with k <= 1", "[trig]") {
  Ring r;
  const ex e = r.ring.from_expression(pow(cos(r.a + r.b), 5) * pow(cos(r.th), 0) + pow(cos(r.a), 3));
  for (const auto& angle : r.ring.angles()) CHECK(e.degree(angle.c) <= 1);
}

TEST_CASE("harmonic form is the same function", "[trig]") {
  Ring r;
  const ex p = r.ring.from_expression(3 * pow(sin(r.a), 2) * cos(r.b) + r.R * sin(r.a - 2 * r.b) * cos(r.a));
  const ex h = r.ring.to_harmonic(p);
  CHECK(r.ring.is_zero(r.ring.from_expression(h.subs(r.th == r.d / r.R)) - p));
  // and it is a sum of single sines and cosines: no products of trig functions
  const ex x = expand(h);
  for (const ex& term : x) {
    int trig = 0;
    for (size_t i = 0; i < term.nops(); ++i) trig += is_a<function>(term.op(i)) ? 1 : 0;
    CHECK(trig <= 1);
  }
}

TEST_CASE("ring derivative matches the derivative of the function", "[trig]") {
  Ring r;
  const ex f = sin(r.a + r.d / r.R) * pow(cos(r.b), 2) + r.d * cos(r.d / r.R);
  const ex ring_f = r.ring.from_expression(f);
  CHECK(r.ring.is_zero(r.ring.diff(ring_f, r.d) - r.ring.from_expression(f.diff(r.d))));
  CHECK(r.ring.is_zero(r.ring.diff(ring_f, r.a) - r.ring.from_expression(f.diff(r.a))));
}

TEST_CASE("arguments that are not integer combinations of base angles are rejected", "[trig]") {
  Ring r;
  CHECK_THROWS_AS(r.ring.from_expression(sin(r.a / 2)), std::invalid_argument);
  CHECK_THROWS_AS(r.ring.from_expression(sin(r.R)), std::invalid_argument);
  CHECK_THROWS_AS(r.ring.from_expression(sin(r.d)), std::invalid_argument);  // d = R th: not an angle
  CHECK_THROWS_AS(r.ring.from_expression(tan(r.a)), std::invalid_argument);
}
