#pragma once
// The second opinion: evaluates an expression at random points with CLN's
// arbitrary precision (50 digits) and says whether it vanishes. Values are
// rationals drawn from a fixed seed per symbol name, so runs are repeatable.
#include <ginac/ginac.h>

#include <map>

namespace bipedgen {

class NumericProbe {
 public:
  explicit NumericProbe(int points = 3, int digits = 50) : points_(points), digits_(digits) {}
  // True when a - b vanishes at every probe point, relative to |a| + |b|.
  bool equal(const GiNaC::ex& a, const GiNaC::ex& b) const;
  // e with every symbol replaced by its value at probe point `index` (exact).
  static GiNaC::ex at_point(const GiNaC::ex& e, int index);
  // Only the symbols not in `keep` replaced (exactly, by rationals).
  static GiNaC::ex specialize(const GiNaC::ex& e, int index, const GiNaC::lst& keep);
  // The same, evaluated with the probe's precision.
  GiNaC::ex value_at(const GiNaC::ex& e, int index) const;
  // Two probe values agree to the probe's precision.
  bool close(const GiNaC::ex& a, const GiNaC::ex& b) const;

 private:
  GiNaC::ex cached_value(const GiNaC::ex& e, int index) const;

  mutable std::map<int, std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less>> cache_;
  int points_;
  int digits_;
};

}  // namespace bipedgen
