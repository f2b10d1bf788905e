// bipedgen.simulate: the MuJoCo replay of `biped simulate` (replay_walk), its summary as a dict. A replay
// takes seconds: the GIL is released.
#include <mujoco/mujoco.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <utility>

#include "bindings.hpp"
#include "biped/io/gait_columns.hpp"
#include "biped/io/gait_output.hpp"
#include "biped/io/plan_file.hpp"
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

// One of two named choices (option: the argument's name); an InputError naming both otherwise.
template <class Kind>
Kind choice_of(const char* option, const std::string& name, const std::pair<const char*, Kind>& first,
               const std::pair<const char*, Kind>& second) {
  if (name == first.first) return first.second;
  if (name == second.first) return second.second;
  throw bipedgen::InputError(std::string(option) + ": '" + name + "' is neither '" + first.first + "' nor '" + second.first + "'");
}

biped::ControllerKind controller_of(const std::string& name) {
  return choice_of<biped::ControllerKind>("controller", name, {"mujoco", biped::ControllerKind::mujoco_inverse_dynamics},
                                          {"generated", biped::ControllerKind::generated});
}

biped::DoubleSupportSplit split_of(const std::string& name) {
  return choice_of<biped::DoubleSupportSplit>("split", name, {"motion", biped::DoubleSupportSplit::commanded_motion},
                                              {"plan", biped::DoubleSupportSplit::plan});
}

// The planned step of `plan`: a directory with a gait.csv (as --plan DIR), or a dict with gait.csv's
// columns (a step of optimize, or a walk of plan_gait: its step 0), written as that CSV and read back by
// the same reader, with the same checks.
biped::PlannedStep planned_step_of(const py::handle& plan, const biped::PlanLimits& limits) {
  if (is_path(plan)) return biped::read_planned_step((std::filesystem::path(path_of(plan)) / "gait.csv").string(), limits);
  if (!py::isinstance<py::dict>(plan))
    throw py::type_error("plan: expected a directory with a gait.csv or a dict of its columns, got " +
                         std::string(py::str(py::type::of(plan).attr("__name__"))));
  const auto dict = py::reinterpret_borrow<py::dict>(plan);
  std::vector<biped::GaitColumn> columns = biped::gait_columns(biped::Walk{});
  for (biped::GaitColumn& c : columns) {
    if (!dict.contains(c.name))
      throw bipedgen::InputError("plan dict: no column '" + c.name + "' (gait.csv's columns, as optimize returns them)");
    const py::object values = dict[py::str(c.name)];
    if (c.name == "phase")
      c.labels = py::cast<std::vector<std::string>>(py::list(values));
    else
      c.numbers = py::cast<std::vector<double>>(py::list(values));
    const size_t rows = std::max(c.labels.size(), c.numbers.size()), first = columns[0].numbers.size();
    if (rows != first)
      throw bipedgen::InputError("plan dict: column '" + c.name + "' has " + std::to_string(rows) + " rows, time has " +
                                 std::to_string(first));
  }
  return biped::parse_planned_step(biped::columns_csv(columns), "plan dict", limits);
}

py::object simulate(const py::object& params, const py::object& gait, int steps, const std::string& controller,
                    const py::object& true_params, const std::optional<std::vector<double>>& push, const std::optional<double>& bandwidth,
                    const std::optional<double>& timestep, const std::optional<std::string>& out, const std::optional<std::string>& video,
                    const py::object& plan, const std::optional<std::string>& split) {
  const biped::ParameterSet robot = parameters_from(params);
  const biped::GaitSpec spec = gait_from(gait);
  biped::SimulationOptions options;
  options.controller = controller_of(controller);
  if (split) options.split = split_of(*split);
  if (!true_params.is_none()) options.true_robot = parameters_from(true_params);
  const auto check_steps = [steps] {
    if (steps < 1) throw bipedgen::InputError("steps: at least one step, got " + std::to_string(steps));
  };
  std::optional<biped::Walk> planned;
  if (!plan.is_none()) {
    check_steps();
    planned = biped::walk_from_step(planned_step_of(plan, biped::PlanLimits(robot, spec.sole_length)), spec, steps);
    options = biped::options_for_plan(options, split.has_value());
  }
  if (push) options.push = biped::push_from(*push, steps, planned ? planned->gait.step_period : spec.step_period, "push");
  if (bandwidth) options.gains.omega = *bandwidth;
  if (timestep) options.contact.timestep = *timestep;
  check_steps();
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
    const biped::WalkReplay replay =
        planned ? biped::replay_planned_walk(robot, std::move(*planned), options) : biped::replay_walk(robot, spec, steps, options);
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
        py::arg("plan") = py::none(), py::arg("split") = py::none(),
        "Replays the planned walk of `steps` steps in MuJoCo with contacts, as `biped simulate`: once with the torso balancing, "
        "once with it held fixed (the ablation). Returns simulation_summary.json as a dict (steps completed, fell and when, "
        "the centre of pressure against the planned ZMP: RMS and largest error in m, margins in m, foot slip in m, ...). "
        "controller: 'mujoco' (inverse dynamics in MuJoCo's model) or 'generated' (the generated model); true_params: the robot "
        "MuJoCo simulates if not params (a model error); push: (time s, force N[, duration s]) on the torso; bandwidth: the "
        "tracking's natural frequency (rad/s); timestep: MuJoCo's (s); out: also write the CLI's files into this directory; "
        "video: also write the animation (GIF, as biped simulate --video); plan: replay this step instead of planning one, "
        "as biped simulate --plan (the step of optimize, a dict of gait.csv's columns, or a directory with a gait.csv; legs "
        "swapped every step; gait then gives only the sole length and the sample period); split: double support's split of "
        "the ground reaction, 'motion' or 'plan' (as --split; default 'plan' with a plan and the mujoco controller).");
}

}  // namespace bipedgen_python
