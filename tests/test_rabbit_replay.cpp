// RABBIT's optimised step replayed in MuJoCo (`biped optimize --robot rabbit --replay 10`): on the
// MJCF its generated floating view writes, with point-foot contacts, no torque at the feet, legs
// swapped at each touch-down, the motors on virtual constraints. It must walk the 10 steps upright
// at the plan's step length, starting at its pace.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_command.hpp"

TEST_CASE("biped optimize --robot rabbit --replay 10: RABBIT walks 10 steps in MuJoCo", "[walker][mujoco]") {
  const auto out = test::fresh_dir("bipedgen_rabbit_replay_");
  const test::CommandResult r = test::run_command(std::string(BIPED_EXE) + " optimize --robot rabbit --replay 10 --out " + out.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json summary = nlohmann::json::parse(r.out);
  const nlohmann::json& replay = summary.at("replay");
  INFO(replay.dump(2));
  CHECK(replay["steps_walked"] == 10);
  CHECK(replay["fell"] == false);
  const double period = summary["step_period"].get<double>(), length = summary["step_length"].get<double>();
  for (const auto& s : replay["step_lengths_m"]) CHECK(s.get<double>() == Approx(length).epsilon(0.02));
  // docs/walker.md: the first step at the plan's pace (0.500 s against 0.533), then slower, to
  // 0.85 s by the tenth (the soft landing takes energy that the plan, landing with zero
  // velocity, does not give back)
  const auto& periods = replay["step_periods_s"];
  CHECK(periods.front().get<double>() == Approx(period).epsilon(0.10));
  for (const auto& s : periods) {
    CHECK(s.get<double>() > 0.9 * period);
    CHECK(s.get<double>() < 1.7 * period);
  }
  CHECK(periods.back().get<double>() == Approx(0.847).epsilon(0.10));
  CHECK(replay["torque_max"].get<double>() < 1.1 * 100);  // the plan's limit, with the feedback on top
  CHECK(std::filesystem::exists(out / "simulation.csv"));
  std::filesystem::remove_all(out);
}
