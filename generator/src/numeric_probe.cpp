#include "bipedgen/numeric_probe.hpp"

#include <cstdint>
#include <set>
#include <string>

namespace bipedgen {
using namespace GiNaC;

namespace {
// FNV-1a: a stable value per symbol name, independent of traversal order.
std::uint64_t name_hash(const std::string& name, int index) {
  std::uint64_t h = 1469598103934665603ULL ^ static_cast<std::uint64_t>(index + 1) * 0x9E3779B97F4A7C15ULL;
  for (unsigned char ch : name) h = (h ^ ch) * 1099511628211ULL;
  return h;
}

void collect_symbols(const ex& e, exset& symbols) {
  if (is_a<symbol>(e)) {
    symbols.insert(e);
    return;
  }
  for (size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), symbols);
}
}  // namespace

ex NumericProbe::at_point(const ex& e, int index) { return specialize(e, index, lst{}); }

ex NumericProbe::specialize(const ex& e, int index, const lst& keep) {
  exset symbols;
  collect_symbols(e, symbols);
  std::set<std::string> kept;
  for (const ex& k : keep) kept.insert(ex_to<symbol>(k).get_name());
  exmap values;
  for (const ex& s : symbols) {
    const std::string& name = ex_to<symbol>(s).get_name();
    if (kept.contains(name)) continue;
    // a rational in [0.5, 1.5]: positive, so masses and lengths stay physical
    const std::uint64_t h = name_hash(name, index);
    values[s] = numeric(500 + static_cast<long>(h % 1000), 1000);
  }
  return e.subs(values, subs_options::no_pattern);
}

ex NumericProbe::value_at(const ex& e, int index) const {
  const long saved = Digits;
  Digits = digits_;
  ex v = evalf(at_point(e, index));
  Digits = saved;
  return v;
}

bool NumericProbe::close(const ex& a, const ex& b) const {
  const long saved = Digits;
  Digits = digits_;
  const ex d = evalf(abs(a - b)), scale = evalf(abs(a) + abs(b) + 1);
  Digits = saved;
  if (!is_a<numeric>(d) || !is_a<numeric>(scale)) return false;
  return ex_to<numeric>(d) <= ex_to<numeric>(scale) * numeric(1, 10).power(digits_ - 10);
}

bool NumericProbe::equal(const ex& a, const ex& b) const {
  for (int p = 0; p < points_; ++p) {
    if (!close(cached_value(a, p), cached_value(b, p))) return false;
  }
  return true;
}

ex NumericProbe::cached_value(const ex& e, int index) const {
  auto& slot = cache_[index];
  if (auto hit = slot.find(e); hit != slot.end()) return hit->second;
  ex v = value_at(e, index);
  slot.emplace(e, v);
  return v;
}

}  // namespace bipedgen
