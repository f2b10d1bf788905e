#include "biped/io/passive_plan_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>

#include "bipedgen/common/input_error.hpp"
#include "bipedgen/common/yaml_reader.hpp"

namespace biped::passive {
namespace {

double number(const nlohmann::json& j, const std::string& file, const std::string& key, const char* what) {
  if (!j.is_number())
    throw bipedgen::InputError(file, key, 0, fmt::format("expected a number ({}); not a summary.json of biped passive", what));
  return j.get<double>();
}

const nlohmann::json& member(const nlohmann::json& j, const std::string& file, const std::string& path, const std::string& key) {
  const std::string full = path.empty() ? key : path + "." + key;
  if (!j.contains(key))
    throw bipedgen::InputError(file, full, 0,
                               "missing: --passive replays the gait of biped passive --slope DEG --out DIR (its summary.json)");
  return j.at(key);
}

}  // namespace

PassivePlan load_passive_plan(const std::string& dir) {
  PassivePlan plan;
  plan.file = (std::filesystem::path(dir) / "summary.json").string();
  const std::string text = bipedgen::read_text_file(plan.file, "plan summary");
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw bipedgen::InputError(plan.file, "", 0, "not a JSON object: expected biped passive's summary.json");
  const nlohmann::json& robot = member(j, plan.file, "", "robot");
  if (!robot.is_string() || robot.get<std::string>() != stance_view::Traits::robot)
    throw bipedgen::InputError(plan.file, "robot", 0,
                               fmt::format("{}: --passive replays a robot with no motor, the {} (biped passive's gait)", robot.dump(),
                                           stance_view::Traits::robot));
  const nlohmann::json& fixed_point = member(j, plan.file, "", "fixed_point");
  if (!fixed_point.is_object()) throw bipedgen::InputError(plan.file, "fixed_point", 0, "expected a mapping of coordinate name: value");
  const std::vector<std::string> names = state_names();
  for (int i = 0; i < kState; ++i) {
    const std::string& name = names[static_cast<size_t>(i)];
    plan.fixed_point(i) = number(member(fixed_point, plan.file, "fixed_point", name), plan.file, "fixed_point." + name, "rad or rad/s");
  }
  plan.slope_deg = number(member(j, plan.file, "", "slope_deg"), plan.file, "slope_deg", "deg");
  if (!(plan.slope_deg > 0 && plan.slope_deg < 45))
    throw bipedgen::InputError(plan.file, "slope_deg", 0, fmt::format("{}: expected a slope in (0, 45) degrees", plan.slope_deg));
  plan.step_period = number(member(j, plan.file, "", "step_period"), plan.file, "step_period", "s");
  plan.step_length = number(member(j, plan.file, "", "step_length"), plan.file, "step_length", "m");
  if (!(plan.step_period > 0) || !(plan.step_length > 0))
    throw bipedgen::InputError(plan.file, plan.step_period > 0 ? "step_length" : "step_period", 0, "expected a positive number");
  if (j.contains("stable") && j.at("stable").is_boolean()) plan.stable = j.at("stable").get<bool>();
  return plan;
}

void check_plan_matches_robot(const PassivePlan& plan, const Params& p, const std::string& params_file) {
  const Walker walker(p, plan.slope_deg * std::numbers::pi / 180);
  std::string why;
  const auto step = walker.step(plan.fixed_point, &why);
  if (!step)
    throw bipedgen::InputError(
        fmt::format("{}: the robot of {} takes no step from this fixed_point ({}): give biped simulate the --params "
                    "biped passive was given",
                    plan.file, params_file, why));
  if (std::abs(step->period - plan.step_period) > 1e-6 * plan.step_period)
    throw bipedgen::InputError(
        fmt::format("{}: step_period {} s, but the robot of {} steps in {} s from this fixed_point: not its gait "
                    "(give biped simulate the --params biped passive was given)",
                    plan.file, plan.step_period, params_file, step->period));
}

}  // namespace biped::passive
