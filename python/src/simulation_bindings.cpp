// bipedgen.simulate: the MuJoCo replay of `biped simulate` (replay_walk), its summary as a dict. A replay
// takes seconds: the GIL is released.
#include <mujoco/mujoco.h>
#include <pybind11/stl.h>

#include <iostream>
#include <map>
#include <optional>

#include "bindings.hpp"
#include "biped/io/simulation_output.hpp"
#include "biped/mujoco/walk_replay.hpp"
#ifdef BIPEDGEN_HAVE_VIDEO
#include "biped/mujoco/walk_video.hpp"
#endif
#include "bipedgen/common/input_error.hpp"
#include "python_inputs.hpp"

namespace bipedgen_python {
namespace {

void mujoco_warning_to_stderr(const char* message) { std::cerr << "bipedgen: MuJoCo: " << message << "\n"; }

biped::ControllerKind controller_of(const std::string& name) {
  static const std::map<std::string, biped::ControllerKind> kinds = {{"mujoco", biped::ControllerKind::mujoco_inverse_dynamics},
                                                                     {"generated", biped::ControllerKind::generated}};
  const auto found = kinds.find(name);
  if (found == kinds.end()) throw bipedgen::InputError("controller: '" + name + "' is neither 'mujoco' nor 'generated'");
  return found->second;
}

py::object simulate(const py::object& params, const py::object& gait, int steps, const std::string& controller,
                    const py::object& true_params, const std::optional<std::vector<double>>& push, const std::optional<double>& bandwidth,
                    const std::optional<double>& timestep, const std::optional<std::string>& out, const std::optional<std::string>& video) {
  const biped::ParameterSet robot = parameters_from(params);
  const biped::GaitSpec spec = gait_from(gait);
  biped::SimulationOptions options;
  options.controller = controller_of(controller);
  if (!true_params.is_none()) options.true_robot = parameters_from(true_params);
  if (push) options.push = biped::push_from(*push, steps, spec.step_period, "push");
  if (bandwidth) options.gains.omega = *bandwidth;
  if (timestep) options.contact.timestep = *timestep;
  if (steps < 1) throw bipedgen::InputError("steps: at least one step, got " + std::to_string(steps));
  if (video) {
#ifdef BIPEDGEN_HAVE_VIDEO
    biped::check_video_file(*video);
    options.frame_period = 1 / biped::VideoOptions{}.fps;
#else
    throw bipedgen::InputError("video: this build has no offscreen renderer (OSMesa was not found)");
#endif
  }
  mju_user_warning = mujoco_warning_to_stderr;  // MuJoCo would print on stdout
  nlohmann::ordered_json summary;
  {
    const py::gil_scoped_release unlocked;
    const biped::WalkReplay replay = biped::replay_walk(robot, spec, steps, options);
    if (out) biped::write_simulation(replay.walk, replay.tracked, replay.torso_fixed, *out);
#ifdef BIPEDGEN_HAVE_VIDEO
    if (video) biped::write_walk_video(options.true_robot.value_or(robot), replay.walk, replay.tracked, options.contact, *video, {});
#endif
    summary = biped::simulation_summary(replay.tracked, replay.torso_fixed);
  }
  return python_of(summary);
}

}  // namespace

void bind_simulation(py::module_& m) {
  m.def("simulate", &simulate, py::arg("params") = py::none(), py::arg("gait") = py::none(), py::arg("steps") = 10,
        py::arg("controller") = "mujoco", py::arg("true_params") = py::none(), py::arg("push") = py::none(),
        py::arg("bandwidth") = py::none(), py::arg("timestep") = py::none(), py::arg("out") = py::none(), py::arg("video") = py::none(),
        "Replays the planned walk of `steps` steps in MuJoCo with contacts, as `biped simulate`: once with the torso balancing, "
        "once with it held fixed (the ablation). Returns simulation_summary.json as a dict (steps completed, fell and when, "
        "the centre of pressure against the planned ZMP: RMS and largest error in m, margins in m, foot slip in m, ...). "
        "controller: 'mujoco' (inverse dynamics in MuJoCo's model) or 'generated' (the generated model); true_params: the robot "
        "MuJoCo simulates if not params (a model error); push: (time s, force N[, duration s]) on the torso; bandwidth: the "
        "tracking's natural frequency (rad/s); timestep: MuJoCo's (s); out: also write the CLI's files into this directory; "
        "video: also write the animation (GIF, as biped simulate --video).");
}

}  // namespace bipedgen_python
