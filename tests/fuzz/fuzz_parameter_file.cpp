// The parameter file parser.
#include "biped/io/parameter_file.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz::accept_or_reject(data, size, [](const std::string& text) { (void)biped::parse_parameters(text, "robot.yaml"); });
}
