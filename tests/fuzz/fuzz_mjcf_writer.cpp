// The MJCF writers' inputs: a parameter file and a gait file (the input is the
// two texts separated by a line "---"), through their parsers into the
// generated models' MJCF text, the walker's floating view included (no MuJoCo
// call: the writers alone).
#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/mujoco/mujoco_model.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz::accept_or_reject(data, size, [](const std::string& text) {
    const size_t split = text.find("\n---\n");
    if (split == std::string::npos) throw bipedgen::InputError("fuzz input: no line '---' between the parameter and the gait file");
    const biped::ParameterSet robot = biped::parse_parameters(text.substr(0, split), "robot.yaml");
    (void)biped::parse_gait(text.substr(split + 5), "gait.yaml");
    for (const char* model : {"stance_torso", "swing", "full_ss", "floating"}) (void)biped::mujoco_model(robot, model);
  });
}
