// `biped simulate` end to end: the planned walk walks in MuJoCo, the
// torso-fixed ablation falls, and the command keeps its output contract.
#include <catch2/catch.hpp>

#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <tuple>

#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/mujoco/walking_simulation.hpp"
#include "csv_cell.hpp"
#include "run_command.hpp"

using namespace biped;

namespace {
// The default robot and its plan of ten steps, planned once for the whole file.
struct TenSteps {
  ParameterSet robot = load_parameters(BIPED_ROBOT_FILE);
  GaitSpec gait = [] {
    GaitSpec g = load_gait(BIPED_GAIT_FILE);
    g.steps = 10;
    return g;
  }();
  Walk walk = plan_walk(robot, gait);
};
const TenSteps& ten_steps() {
  static const TenSteps plan;
  return plan;
}
}  // namespace

TEST_CASE("the default walk walks ten steps in MuJoCo with the centre of pressure inside the sole", "[mujoco][simulate]") {
  const auto& [robot, gait, walk] = ten_steps();
  const SimulationResult r = simulate_walk(robot, walk, {});
  CHECK_FALSE(r.fell);
  CHECK(r.steps_completed == 10);
  CHECK(r.samples.back().t > 10 * gait.step_period - 0.01);
  // docs/mujoco.md and the README: 3.1 mm RMS, margin +15.2 mm, slip 0.03 mm, rolling 8.5 um; each within 10 %
  CHECK(r.cop_margin_min == Approx(0.0152).epsilon(0.1));
  CHECK(r.cop_error_rms == Approx(0.0031).epsilon(0.1));
  CHECK(r.foot_slip_max == Approx(3e-5).epsilon(0.1));
  CHECK(r.rolling_violation_max == Approx(8.5e-6).epsilon(0.1));
  // the robot moved forward by the planned ten steps
  CHECK(r.stick_frames.back().points[1][0] > 9 * gait.step_length);

  SimulationOptions fixed;
  fixed.torso_fixed = true;
  const SimulationResult ablation = simulate_walk(robot, walk, fixed);
  CHECK(ablation.fell);
  CHECK(ablation.fell_at == Approx(0.27).margin(0.01));  // README and docs/mujoco.md: falls at 0.27 s
  CHECK(ablation.steps_completed == 0);                  // counted from the soles' landings, not from the clock
  // the generated ZMP of the fixed-torso motion predicts it: it leaves the polygon before the fall
  CHECK(ablation.planned_zmp_margin_min < 0);
  CHECK(ablation.planned_zmp_outside_at > 0);
  CHECK(ablation.planned_zmp_outside_at < ablation.fell_at);
  CHECK(r.planned_zmp_margin_min > 0.9 * 0.05);  // the plan's own margin (summary.json of biped gait: 0.050 m)
}

TEST_CASE("the generated model alone drives the walk in MuJoCo", "[mujoco][simulate]") {
  const auto& [robot, gait, walk] = ten_steps();
  SimulationOptions options;
  options.controller = ControllerKind::generated;
  const SimulationResult r = simulate_walk(robot, walk, options);
  CHECK_FALSE(r.fell);
  CHECK(r.steps_completed == 10);
  // docs/mujoco.md: 3.2 mm RMS, margin +12.1 mm, slip 0.03 mm; each within 10 %
  CHECK(r.cop_margin_min == Approx(0.0121).epsilon(0.1));
  CHECK(r.cop_error_rms == Approx(0.0032).epsilon(0.1));
  CHECK(r.foot_slip_max == Approx(3e-5).epsilon(0.1));
}

TEST_CASE("a model error in the mass distribution costs tracking, not the walk: the geometry must match", "[mujoco][simulate]") {
  const auto& [robot, gait, walk] = ten_steps();
  const SimulationResult exact = simulate_walk(robot, walk, {});
  SimulationOptions heavier;
  heavier.true_robot = robot;  // MuJoCo's torso 20 % heavier than the plan and the controller know
  heavier.true_robot->values["m3"] *= 1.2;
  heavier.true_robot->values["I3"] *= 1.2;
  // docs/mujoco.md, torso x 1.2: 14.7 / 14.1 mm RMS, tilt 1.1 / 1.2 mrad (MuJoCo's inverse dynamics /
  // the generated model): each within 10 %
  const std::array<std::tuple<ControllerKind, double, double>, 2> figures = {
      {{ControllerKind::mujoco_inverse_dynamics, 0.0147, 1.1e-3}, {ControllerKind::generated, 0.0141, 1.2e-3}}};
  for (const auto& [c, rms, tilt] : figures) {
    heavier.controller = c;
    const SimulationResult r = simulate_walk(robot, walk, heavier);
    CHECK_FALSE(r.fell);
    CHECK(r.cop_error_rms > 2 * exact.cop_error_rms);  // the error is felt
    CHECK(r.cop_error_rms == Approx(rms).epsilon(0.1));
    CHECK(r.sole_tilt_max == Approx(tilt).epsilon(0.1));
  }
  SimulationOptions longer = heavier;
  longer.true_robot->values["l1"] += 0.01;
  longer.true_robot->file = "longer.yaml";
  CHECK_THROWS_WITH(simulate_walk(robot, walk, longer), Catch::Contains("longer.yaml") && Catch::Contains("'l1'"));
}

TEST_CASE("a small push is tracked out, a large one topples the robot", "[mujoco][simulate]") {
  const auto& [robot, gait, walk] = ten_steps();
  SimulationOptions small, large;
  small.push = {2.24, 15, 0.1};  // mid single support of the second step, 1.5 N s
  large.push = {2.24, 100, 0.1};
  const SimulationResult a = simulate_walk(robot, walk, small), b = simulate_walk(robot, walk, large);
  CHECK_FALSE(a.fell);
  CHECK(a.cop_error_rms > simulate_walk(robot, walk, {}).cop_error_rms);  // the push is felt
  CHECK(b.fell);
  CHECK(b.steps_completed == 1);  // pushed over in its second step (t = 1.4 .. 2.8 s)
  CHECK(a.steps_completed == 10);
  CHECK(b.fell_at > 2.24);
  CHECK(b.fell_at < 2.24 + gait.step_period);
}

TEST_CASE("biped simulate writes the CSV, the summary and the figures, and nothing for bad input", "[mujoco][simulate][cli]") {
  const auto out = test::fresh_dir("biped_sim_out_");
  const std::string common = std::string(BIPED_EXE) + " simulate --params " + BIPED_ROBOT_FILE + " --out " + out.string();
  const test::CommandResult ok = test::run_command(common + " --gait " + BIPED_GAIT_FILE);
  REQUIRE(ok.status == 0);
  const auto j = nlohmann::json::parse(ok.out);
  CHECK(j["planned_torso"]["fell"] == false);
  CHECK(j["torso_fixed"]["fell"] == true);
  std::ifstream in(out / "simulation_summary.json");
  CHECK(nlohmann::json::parse(in) == j);
  std::ifstream csv(out / "simulation.csv");
  std::string header;
  std::getline(csv, header);
  for (const char* column : {"time", "cop_x", "zmp_planned", "torso", "torso_planned", "cop_x_torso_fixed", "zmp_planned_torso_fixed"})
    CHECK_THAT(header, Catch::Contains(column));
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0)
    for (const char* f : {"simulation_cop.svg", "simulation_cop.png", "simulation_ablation.svg", "simulation_ablation.png",
                          "simulation_sticks.svg", "simulation_sticks.png"})
      CHECK(std::filesystem::file_size(out / f) > 1000);
  for (const auto& e : std::filesystem::directory_iterator(out)) CHECK(e.path().filename().string()[0] != '.');

  // deterministic: a second run writes the same bytes
  const auto again = test::fresh_dir("biped_sim_again_");
  REQUIRE(test::run_command(std::string(BIPED_EXE) + " simulate --params " + BIPED_ROBOT_FILE + " --gait " + BIPED_GAIT_FILE + " --out " +
                            again.string())
              .status == 0);
  const auto bytes = [](const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  CHECK(bytes(out / "simulation.csv") == bytes(again / "simulation.csv"));
  std::filesystem::remove_all(again);
  std::filesystem::remove_all(out);

  // bad input (docs/cli.md): exit 2, a message naming the file or option on stderr, nothing on stdout, no file written
  const auto temporary = [](const std::string& name) {
    return std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()) + ".yaml");
  };
  const auto bad_gait = temporary("bad_sim_gait_"), longer = temporary("longer_sim_robot_");
  std::ofstream(bad_gait) << "step_length: -0.2\n";
  {
    std::ifstream in(BIPED_ROBOT_FILE);
    std::ofstream to(longer);
    for (std::string line; std::getline(in, line);) to << (line.rfind("l1:", 0) == 0 ? "l1: 0.41" : line) << "\n";
  }
  const std::string robot = " --params " + std::string(BIPED_ROBOT_FILE), gait = " --gait " + std::string(BIPED_GAIT_FILE);
  struct Rejection {
    std::string args, named;
  };
  const std::vector<Rejection> rejections = {
      {robot + gait + " --timestep 0.01", "--timestep"},
      {robot + gait + " --push -1,20", "--push"},
      {robot + gait + " --controller magic", "--controller"},
      {robot + gait + " --split sideways", "--split"},
      {robot + gait + " --steps 0", "--steps"},
      {robot + gait + " --bandwidth 0.5", "--bandwidth"},
      {robot + gait + " --contact-timeconst 1", "--contact-timeconst"},
      {robot + gait + " --no-such-option", "--no-such-option"},
      {robot + " --gait " + bad_gait.string(), bad_gait.string()},
      {robot + gait + " --steps 1 --true-params " + longer.string(), longer.string()},
      {" --params /nonexistent/robot.yaml" + gait, "/nonexistent/robot.yaml"},
  };
  for (const Rejection& r : rejections) {
    const test::CommandResult failed = test::run_command(std::string(BIPED_EXE) + " simulate --out " + out.string() + r.args);
    INFO("biped simulate" << r.args << "\n" << failed.err);
    CHECK(failed.status == 2);
    CHECK(failed.out.empty());
    CHECK_THAT(failed.err, Catch::Contains(r.named));
    CHECK(test::files_under(out).empty());
  }
  std::filesystem::remove(bad_gait);
  std::filesystem::remove(longer);
}

TEST_CASE("biped simulate --plan replays a written step: the scripted one as planned, the optimised brisk walk upright",
          "[mujoco][simulate][cli][plan]") {
  const auto dir = test::fresh_dir("biped_sim_plan_");
  const std::string exe = std::string(BIPED_EXE) + " ", robot = " --params " + std::string(BIPED_ROBOT_FILE);
  const auto run = [&](const std::string& args) {
    const test::CommandResult r = test::run_command(exe + args);
    INFO(args << "\n" << r.err);
    REQUIRE(r.status == 0);
    return r.out;
  };
  // the scripted walk through its gait.csv: the same replay as planning it here (to the CSV's round trip),
  // with the same split of double support (by the commanded motion's ZMP)
  run("gait" + robot + " --gait " + BIPED_GAIT_FILE + " --out " + (dir / "gait").string());
  const auto replayed = nlohmann::json::parse(run("simulate" + robot + " --steps 3 --split motion --plan " + (dir / "gait").string() +
                                                  " --out " + (dir / "replayed").string()))["planned_torso"];
  const auto planned = nlohmann::json::parse(
      run("simulate" + robot + " --steps 3 --gait " + BIPED_GAIT_FILE + " --out " + (dir / "planned").string()))["planned_torso"];
  CHECK(replayed["fell"] == planned["fell"]);
  CHECK(replayed["steps_completed"] == planned["steps_completed"]);
  for (const char* key : {"cop_error_rms", "cop_margin_min", "foot_slip_max"})
    CHECK(replayed[key].get<double>() == Approx(planned[key].get<double>()).margin(1e-5));

  // biped optimize's brisk walk (0.7 m/s, single support, the support passed on at touch-down):
  // ten steps in MuJoCo upright; near what docs/optimize.md reports (COP 13.5 mm RMS from the
  // plan's, a stance sole slipping 0.19 mm): each within 10 %. The tenth landing is the replay's
  // last instant, before that sole carries: nine are counted.
  run("optimize" + robot + " --out " + (dir / "brisk").string());
  const auto brisk =
      nlohmann::json::parse(run("simulate" + robot + " --plan " + (dir / "brisk").string() + " --out " + (dir / "brisk_replay").string()));
  CHECK(brisk["planned_torso"]["fell"] == false);
  CHECK(brisk["planned_torso"]["steps_completed"].get<int>() >= 9);
  CHECK(brisk["planned_torso"]["cop_error_rms"].get<double>() == Approx(0.0136).epsilon(0.1));
  CHECK(brisk["planned_torso"]["foot_slip_max"].get<double>() == Approx(0.19e-3).epsilon(0.1));
  CHECK(brisk["torso_fixed"]["fell"] == true);

  // with double support (a fifth of the step): the plan's split decides which soles carry (the
  // front one nothing at touch-down, the rear one nothing at lift-off) and their horizontal shares.
  // Ten steps upright with it (docs/optimize.md: COP 36 mm RMS from the plan's); split by the
  // commanded motion's ZMP instead, the front sole carries from touch-down and the robot tips.
  const std::string ds_problem = (dir / "double_support.yaml").string();
  {
    std::ifstream in(std::string(BIPED_CONFIG_DIR) + "/optimize.yaml");
    std::ofstream out(ds_problem);
    out << in.rdbuf() << "\ndouble_support_fraction: 0.2\n";
  }
  run("optimize" + robot + " --problem " + ds_problem + " --out " + (dir / "ds").string());
  const auto ds =
      nlohmann::json::parse(run("simulate" + robot + " --plan " + (dir / "ds").string() + " --out " + (dir / "ds_replay").string()));
  CHECK(ds["planned_torso"]["fell"] == false);
  CHECK(ds["planned_torso"]["steps_completed"].get<int>() >= 9);
  CHECK(ds["planned_torso"]["cop_error_rms"].get<double>() == Approx(0.036).epsilon(0.1));  // docs/optimize.md: 36 mm
  const auto by_motion = nlohmann::json::parse(
      run("simulate" + robot + " --split motion --plan " + (dir / "ds").string() + " --out " + (dir / "ds_motion").string()));
  CHECK(by_motion["planned_torso"]["fell"] == true);
  // bad input (docs/cli.md): exit 2 naming it, nothing on stdout, nothing written
  const auto rejected = [&](const std::string& args, const std::filesystem::path& out, const std::vector<std::string>& named) {
    const test::CommandResult r = test::run_command(exe + "simulate" + robot + args + " --out " + out.string());
    INFO("biped simulate" << args << "\n" << r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    for (const std::string& n : named) CHECK_THAT(r.err, Catch::Contains(n));
    CHECK(test::files_under(out).empty());
  };
  // the generated controller has no split but the motion's: asked for the plan's
  rejected(" --controller generated --split plan --plan " + (dir / "ds").string(), dir / "ds_generated", {"--split motion"});
  // no gait.csv there
  rejected(" --plan " + (dir / "nowhere").string(), dir / "none", {"nowhere/gait.csv"});
  // a gait.csv outside the robot's limits (the unit tests hold every limit): refused before anything is simulated
  const auto bad_plan = dir / "bad_plan";
  std::filesystem::create_directories(bad_plan);
  {
    std::ifstream in(dir / "gait" / "gait.csv");
    std::ofstream(bad_plan / "gait.csv") << test::with_cell(std::string(std::istreambuf_iterator<char>(in), {}), 5, 3, "1e300");
  }
  rejected(" --plan " + bad_plan.string(), dir / "bad_replay", {(bad_plan / "gait.csv").string() + ":5: key 'q_d1L'", "|q_d1L| <= 0.1 m"});
  std::filesystem::remove_all(dir);
}
