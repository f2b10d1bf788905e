#pragma once
// GiNaC expressions as keys of unordered containers: by GiNaC's own hash,
// equal by is_equal (the caches of the trig ring, the constant pool and the
// header writer).
#include <ginac/ginac.h>

#include <unordered_map>

namespace bipedgen {

struct ExHash {
  size_t operator()(const GiNaC::ex& e) const { return e.gethash(); }
};

template <class V>
using ExHashMap = std::unordered_map<GiNaC::ex, V, ExHash, GiNaC::ex_is_equal>;

}  // namespace bipedgen
