// The gait.csv reader of `biped simulate --plan`, and the walk it makes of the step.
#include "biped/io/gait_file.hpp"
#include "biped/io/plan_file.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz::accept_or_reject(data, size, [](const std::string& text) {
    static const biped::GaitSpec feet = biped::load_gait(BIPED_GAIT_FILE);
    (void)biped::walk_from_step(biped::parse_planned_step(text, "gait.csv"), feet, 2);
  });
}
