#pragma once
// The hand-written parts of the emitted headers (banners, the dynamics
// wrappers), kept as text in generator/templates/*.in and embedded at build
// time; placeholders are @name@.
#include <map>
#include <string>

namespace bipedgen::codegen {

namespace templates {
extern const char* const model_banner;
extern const char* const file_banner;
extern const char* const dynamics_wrappers;
extern const char* const trig_dynamics_wrappers;
extern const char* const impact_functions;
}  // namespace templates

// The template with every @name@ replaced by its value; an unknown or unfilled
// placeholder is an InternalError (a template and its caller out of step).
std::string fill_template(const std::string& text, const std::map<std::string, std::string>& values);

// The project's version (CMake's project version).
const char* generator_version();

}  // namespace bipedgen::codegen
