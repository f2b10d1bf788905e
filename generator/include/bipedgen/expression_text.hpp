#pragma once
// Deterministic text of GiNaC expressions. GiNaC orders the operands of sums
// and products by hash values that depend on type-info addresses, so its own
// printing can change from run to run; this printer sorts operands by their
// text, so the same expression always gives the same characters. The output
// is GiNaC input syntax (it parses back).
#include <ginac/ginac.h>

#include <string>

namespace bipedgen {

std::string to_text(const GiNaC::ex& e);

}  // namespace bipedgen
