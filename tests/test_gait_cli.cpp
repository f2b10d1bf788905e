// `biped gait` as a program: the outputs it promises, and no partial output
// for bad input.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "figure_check.hpp"
#include "run_command.hpp"

namespace {
int run(const std::string& args) {
  const std::string cmd = std::string(BIPED_EXE) + " gait " + args + " > /dev/null 2>&1";
  return WEXITSTATUS(std::system(cmd.c_str()));
}
}  // namespace

TEST_CASE("biped gait writes the CSV, the summary and the figures", "[gait][cli]") {
  const auto out = test::fresh_dir("biped_gait_out_");
  REQUIRE(run(std::string("--params ") + BIPED_ROBOT_FILE + " --gait " + BIPED_GAIT_FILE + " --out " + out.string()) == 0);
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* key : {"zmp_margin_min", "torso_periodicity_residual", "swing_clearance_min", "knee_flexion_min", "continuity_jump_max",
                          "decoupling_torque_error", "steps", "samples"}) {
    CHECK(j.contains(key));
  }
  CHECK(j["zmp_margin_min"].get<double>() > 0);
  std::ifstream csv(out / "gait.csv");
  std::string header;
  std::getline(csv, header);
  for (const char* column : {"time", "step", "phase", "q_th3", "x_zmp", "zmp_reference", "kappa", "tau_decoupled_d1L", "tau_coupled_th2R",
                             "swing_x", "swing_y"}) {
    CHECK_THAT(header, Catch::Contains(column));
  }
  size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  CHECK(rows == j["samples"].get<size_t>());
  test::check_figures(out, {"joints", "swing_path", "torso", "zmp", "torques", "stick_figures"});
  for (const auto& e : std::filesystem::directory_iterator(out)) CHECK(e.path().filename().string()[0] != '.');  // no temporaries left
  std::filesystem::remove_all(out);
}

TEST_CASE("biped gait with bad input leaves no output behind", "[gait][cli]") {
  const auto out = test::fresh_dir("biped_gait_bad_");
  const auto bad = std::filesystem::temp_directory_path() / ("bad_gait_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(bad) << "step_length: 0.2\nstep_period: 1.4\n";
  CHECK(run(std::string("--params ") + BIPED_ROBOT_FILE + " --gait " + bad.string() + " --out " + out.string()) != 0);
  CHECK_FALSE(std::filesystem::exists(out / "gait.csv"));
  CHECK_FALSE(std::filesystem::exists(out / "summary.json"));
  std::filesystem::remove(bad);
}

TEST_CASE("biped gait without --params and --gait plans the bundled robot's walk, and says which files it used", "[gait][cli]") {
  const auto bundled = test::fresh_dir("biped_gait_bundled_");
  const auto given = test::fresh_dir("biped_gait_given_");
  const test::CommandResult r = test::run_command(std::string(BIPED_EXE) + " gait --out " + bundled.string());
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Catch::Contains("bundled robot") && Catch::Contains("robot.yaml") && Catch::Contains("bundled gait"));
  REQUIRE(run(std::string("--params ") + BIPED_ROBOT_FILE + " --gait " + BIPED_GAIT_FILE + " --out " + given.string()) == 0);
  const auto bytes = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  CHECK(bytes(bundled / "gait.csv") == bytes(given / "gait.csv"));
}
