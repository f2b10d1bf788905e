// The gait.csv reader of `biped simulate --plan` with the bundled robot's limits, and the walk it makes of the step.
#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/io/plan_file.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz::accept_or_reject(data, size, [](const std::string& text) {
    static const biped::GaitSpec feet = biped::load_gait(BIPED_GAIT_FILE);
    static const biped::PlanLimits limits(biped::load_parameters(BIPEDGEN_ROBOT_FILE), feet.sole_length);
    (void)biped::walk_from_step(biped::parse_planned_step(text, "gait.csv", limits), feet, 2);
  });
}
