#pragma once
// GiNaC expressions as text, in GiNaC's own input syntax (so the text parses back).
#include <ginac/ginac.h>

#include <sstream>
#include <string>

namespace bipedgen {

inline std::string to_text(const GiNaC::ex& e) {
  std::ostringstream out;
  out << e;
  return out.str();
}

}  // namespace bipedgen
