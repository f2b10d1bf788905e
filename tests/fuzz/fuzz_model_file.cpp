// The model file parser; a model that loads and is small is also derived (its
// kinematics and Lagrangian mechanics), so that the limits and the derivation
// see fuzzed structures too.
#include "bipedgen/lagrange.hpp"
#include "bipedgen/model_file.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz::accept_or_reject(data, size, [](const std::string& text) {
    const bipedgen::RobotDescription robot = bipedgen::parse_robot(text, "model.yaml");
    const bipedgen::TrigRing ring = robot.ring();
    for (const bipedgen::ModelView& view : robot.models) {
      if (view.coordinates.size() > 2 || view.bodies.size() > 3) continue;  // the derivation's size bound for fuzzing speed
      (void)bipedgen::derive_mechanics(bipedgen::build_kinematics(robot, view.name, ring));
    }
  });
}
