// biped simulate --passive (docs/passive.md#the-mujoco-replay): biped passive's period-one gait of
// the compass gait replayed in MuJoCo with no torque, on the generated floating MJCF.
//   - at 3 degrees (stable per the stride map's eigenvalues) it walks 20 steps, each step's period
//     and length within 1 % of the Newton fixed point's (measured: at most 0.61 % and 0.48 %);
//   - at 5 degrees (unstable: an eigenvalue -1.54) it leaves the period-one gait: its periods
//     alternate, long and short, by more than 3 % (measured: about +5 % and -6 to -8 %);
//   - with the swing foot's contact left on, the mid-stance scuff trips it within 20 steps;
//   - bad plans and options: exit 2, the file, key or option named, nothing written.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "biped/io/passive_output.hpp"
#include "biped/io/passive_plan_file.hpp"
#include "biped/mujoco/passive_replay.hpp"
#include "run_command.hpp"

namespace {

std::string biped_command(const std::string& args) { return std::string(BIPED_EXE) + " " + args; }

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// biped passive's gait at a slope, in a fresh folder.
std::filesystem::path passive_gait(const std::string& slope_deg, const std::string& name) {
  auto dir = test::fresh_dir(name);
  const auto r = test::run_command(biped_command("passive --slope " + slope_deg + " --out " + dir.string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  return dir;
}

}  // namespace

TEST_CASE("biped simulate --passive: the compass gait walks 20 steps down 3 degrees with no torque, as the fixed point",
          "[passive][mujoco]") {
  const auto plan = passive_gait("3", "bipedgen_passive_replay_plan3");
  const auto out = test::fresh_dir("bipedgen_passive_replay3");
  const auto r = test::run_command(biped_command("simulate --plan " + plan.string() + " --passive --steps 20 --out " + out.string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json s = read_json(out / "simulation_summary.json");
  const nlohmann::json fp = read_json(plan / "summary.json");
  REQUIRE(fp["stable"].get<bool>());
  CHECK(s["torque"].get<double>() == 0);
  CHECK_FALSE(s["fell"].get<bool>());
  REQUIRE(s["steps_walked"].get<int>() == 20);
  WARN("3 deg: period error mean " << s["period_error_mean"] << " max " << s["period_error_max"] << ", length error mean "
                                   << s["length_error_mean"] << " max " << s["length_error_max"] << ", after "
                                   << s["after_error_max"].dump());
  for (const auto& step : s["steps"]) {
    // the step from the simulated times and feet, against the Newton fixed point's
    CHECK(step["period"].get<double>() == Approx(fp["step_period"].get<double>()).epsilon(0.01));
    CHECK(step["length"].get<double>() == Approx(fp["step_length"].get<double>()).epsilon(0.01));
    // the post-impact angles (continuous through the impact) to 2 mrad; the stance rate to 5 %
    for (const char* angle : {"th_st", "th_sw"})
      CHECK(step["after"][angle].get<double>() == Approx(fp["fixed_point"][angle].get<double>()).margin(2e-3));
    CHECK(step["after"]["th_st_dot"].get<double>() == Approx(fp["fixed_point"]["th_st_dot"].get<double>()).epsilon(0.05));
  }
  // the feet alternate, and the swing foot never touched the slope while its contact was on before the heel strike
  for (size_t i = 1; i < s["steps"].size(); ++i) CHECK(s["steps"][i]["stance_foot"] != s["steps"][i - 1]["stance_foot"]);
  CHECK(s["armed_clearance_min"].get<double>() > 0);
  // simulation.csv: a row per millisecond until the last step's impact is over
  std::ifstream csv(out / "simulation.csv");
  std::string header;
  std::getline(csv, header);
  CHECK(header == "time,th_st,th_sw,th_st_dot,th_sw_dot,stance_foot,hip_height,swing_clearance,normal_force");
  std::filesystem::remove_all(plan);
  std::filesystem::remove_all(out);
}

TEST_CASE("biped simulate --passive: at 5 degrees, past the period doubling, the walk leaves the period-one gait", "[passive][mujoco]") {
  const auto plan = passive_gait("5", "bipedgen_passive_replay_plan5");
  const auto out = test::fresh_dir("bipedgen_passive_replay5");
  const auto r = test::run_command(biped_command("simulate --plan " + plan.string() + " --passive --steps 30 --out " + out.string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  REQUIRE_FALSE(read_json(plan / "summary.json")["stable"].get<bool>());
  const nlohmann::json s = read_json(out / "simulation_summary.json");
  REQUIRE(s["steps_walked"].get<int>() == 30);
  const nlohmann::json& steps = s["steps"];
  // the first step starts on the fixed point; the last ten alternate about it by more than 3 %
  CHECK(std::abs(steps[0]["period_error"].get<double>()) < 0.01);
  for (size_t i = 20; i < steps.size(); ++i) {
    const double e = steps[i]["period_error"].get<double>(), before = steps[i - 1]["period_error"].get<double>();
    CHECK(std::abs(e) > 0.03);
    CHECK(e * before < 0);
  }
  std::filesystem::remove_all(plan);
  std::filesystem::remove_all(out);
}

TEST_CASE("passive replay: with the swing foot's contact left on, the mid-stance scuff trips the compass gait", "[passive][mujoco]") {
  const auto plan_dir = passive_gait("3", "bipedgen_passive_replay_scuff");
  const biped::passive::PassivePlan plan = biped::passive::load_passive_plan(plan_dir.string());
  const biped::passive::Params p = biped::passive::load_compass_parameters(std::string(BIPED_CONFIG_DIR) + "/compass_gait.yaml");
  biped::passive::ReplayOptions options;
  options.steps = 20;
  const auto gated = biped::passive::replay_passive(p, plan.slope_deg * std::numbers::pi / 180, plan.fixed_point, options);
  options.gate_swing_contact = false;
  const auto scuffing = biped::passive::replay_passive(p, plan.slope_deg * std::numbers::pi / 180, plan.fixed_point, options);
  CHECK_FALSE(gated.fell);
  CHECK(gated.steps.size() == 20);
  CHECK(gated.scuff_depth_max > 1e-3);  // what the gating lets through: the foot below the slope, behind the stance foot
  CHECK(scuffing.fell);
  int real_steps = 0;  // heel strikes a step's length ahead
  for (const auto& s : scuffing.steps) real_steps += s.length > 0.5 * plan.step_length ? 1 : 0;
  CHECK(real_steps < 20);
  WARN("swing contact on: fell at " << scuffing.fell_at << " s (" << scuffing.fell_why << ") after " << real_steps << " steps");
  std::filesystem::remove_all(plan_dir);
}

TEST_CASE("biped simulate --passive: bad plans and options exit 2, name the file, key or option, and write nothing",
          "[passive][mujoco][cli]") {
  const auto out = test::fresh_dir("bipedgen_passive_replay_bad");
  const auto dir = test::fresh_dir("bipedgen_passive_replay_inputs");
  const auto plan = passive_gait("3", "bipedgen_passive_replay_good");
  const auto make_plan = [&](const std::string& name, const std::string& text) {
    const auto d = dir / name;
    std::filesystem::create_directories(d);
    std::ofstream(d / "summary.json") << text;
    return d.string();
  };
  std::filesystem::create_directories(dir / "empty");
  const auto motors_plan = dir / "biped_gait";  // a real plan of the robot with motors
  REQUIRE(test::run_command(biped_command("gait --out " + motors_plan.string())).status == 0);
  nlohmann::json no_rate = read_json(plan / "summary.json");
  no_rate["fixed_point"].erase("th_sw_dot");
  nlohmann::json no_fixed_point = read_json(plan / "summary.json");
  no_fixed_point.erase("fixed_point");
  struct Case {
    std::string args, expected;
  };
  const std::vector<Case> cases = {
      {"--plan " + (dir / "empty").string() + " --passive", "summary.json"},
      {"--plan " + make_plan("motors", R"({"robot": "paper_biped", "step_period": 0.8})") + " --passive", "key 'robot'"},
      {"--plan " + motors_plan.string() + " --passive", "biped_gait/summary.json: key 'robot'"},
      {"--plan " + make_plan("no_fixed_point", no_fixed_point.dump()) + " --passive", "key 'fixed_point'"},
      {"--plan " + make_plan("no_rate", no_rate.dump()) + " --passive", "key 'fixed_point.th_sw_dot'"},
      {"--plan " + make_plan("text", "not json") + " --passive", "summary.json"},
      {"--plan " + plan.string() + " --passive --params " + std::string(BIPEDGEN_TEST_DATA) + "/compass_gait_params_light_hip.yaml",
       "compass_gait_params_light_hip.yaml"},
      {"--passive", "--plan DIR"},
      {"--plan " + plan.string() + " --passive --gait " + std::string(BIPED_GAIT_FILE), "--gait: not with --passive"},
  };
  for (const Case& c : cases) {
    INFO(c.args);
    const auto r = test::run_command(biped_command("simulate " + c.args + " --out " + out.string()));
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(c.expected) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(out));
  }
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(plan);
}
