#include "bipedgen/codegen/header_templates.hpp"

#include "bipedgen/common/input_error.hpp"

#ifndef BIPEDGEN_VERSION
#error "BIPEDGEN_VERSION must be defined by the build (CMake's project version)"
#endif

namespace bipedgen::codegen {

std::string fill_template(const std::string& text, const std::map<std::string, std::string>& values) {
  std::string out;
  size_t at = 0;
  while (true) {
    const size_t open = text.find('@', at);
    if (open == std::string::npos) break;
    const size_t close = text.find('@', open + 1);
    if (close == std::string::npos) throw InternalError("template: unterminated placeholder");
    const std::string name = text.substr(open + 1, close - open - 1);
    const auto value = values.find(name);
    if (value == values.end()) throw InternalError("template: no value for @" + name + "@");
    out += text.substr(at, open - at) + value->second;
    at = close + 1;
  }
  return out + text.substr(at);
}

const char* generator_version() { return BIPEDGEN_VERSION; }

}  // namespace bipedgen::codegen
