// The gait file parser, and the work its gait would ask for.
#include "biped/io/gait_file.hpp"
#include "biped/planning/work_limits.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz::accept_or_reject(data, size, [](const std::string& text) { biped::check_walk_size(biped::parse_gait(text, "gait.yaml")); });
}
