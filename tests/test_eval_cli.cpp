// `biped eval` as a program: the JSON contract of DESIGN.md, physical sanity
// of what it prints, and bad input (message on stderr, non-zero exit,
// nothing on stdout).
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_command.hpp"

namespace {
using Run = test::CommandResult;

Run run(const std::string& args) { return test::run_command(std::string(BIPED_EXE) + " " + args); }

std::string with_robot(const std::string& args) { return "eval --params " + std::string(BIPED_ROBOT_FILE) + " " + args; }

std::string bad_robot_file(const std::string& from, const std::string& to) {
  std::ifstream in(BIPED_ROBOT_FILE);
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  t.replace(t.find(from), from.size(), to);
  static int serial = 0;
  const auto path =
      std::filesystem::temp_directory_path() / ("biped_bad_robot_" + std::to_string(::getpid()) + "_" + std::to_string(serial++) + ".yaml");
  std::ofstream(path) << t;
  return path.string();
}
}  // namespace

TEST_CASE("biped eval prints the contract's JSON for every model", "[eval]") {
  struct Case {
    const char* model;
    const char* q;
    const char* qd;
    const char* qdd;
    size_t n;
    bool zmp;
  };
  for (const Case& c : {Case{"stance_torso", "0.01,0.1,-0.05", "0.2,0.3,0.1", "0.1,0.2,0.3", 3, true},
                        Case{"swing", "-0.01,-0.2", "0.5,1.0", "0.1,0.2", 2, false},
                        Case{"full_ss", "0.01,0.1,-0.05,-0.02,-0.2", "0.2,0.3,0.1,0.4,0.9", "0.1,0.2,0.3,0.0,0.1", 5, true}}) {
    const Run r = run(with_robot(std::string("--model ") + c.model + " --q " + c.q + " --qd " + c.qd + " --qdd " + c.qdd));
    INFO(c.model << ": " << r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["model"] == c.model);
    REQUIRE(j["H"].size() == c.n);
    for (size_t i = 0; i < c.n; ++i) {
      REQUIRE(j["H"][i].size() == c.n);
      CHECK(j["H"][i][i].get<double>() > 0);
      for (size_t k = 0; k < c.n; ++k) CHECK(j["H"][i][k].get<double>() == Approx(j["H"][k][i].get<double>()));
    }
    CHECK(j["c"].size() == c.n);
    CHECK(j["G"].size() == c.n);
    CHECK(j["T"].get<double>() > 0);
    CHECK(j.contains("P"));
    CHECK(j.contains("x_zmp") == c.zmp);
  }
}

TEST_CASE("biped eval: at rest the ZMP is the ground projection of the centre of mass", "[eval]") {
  // with q' = q'' = 0 only gravity acts: x_zmp = sum m x / sum m over the moving bodies
  const Run r = run(with_robot("--model stance_torso --q 0,0,0 --qd 0,0,0 --qdd 0,0,0"));
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["x_zmp"].get<double>() == Approx(0.0).margin(1e-15));  // everything upright above the sole centre
  const Run leaning = run(with_robot("--model stance_torso --q 0,0,0.2 --qd 0,0,0 --qdd 0,0,0"));
  // torso (12 kg, COM 0.3 m above the hip) leaning 0.2 rad forward: x = 12 * 0.3 sin(0.2) / 16.7
  const double expected = 12.0 * 0.3 * std::sin(0.2) / (1.2 + 2.0 + 1.5 + 12.0);
  CHECK(nlohmann::json::parse(leaning.out)["x_zmp"].get<double>() == Approx(expected).epsilon(1e-12));
}

TEST_CASE("biped eval rejects bad input with a message and nothing on stdout", "[eval]") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {with_robot("--model walker --q 0,0,0 --qd 0,0,0"), "unknown model"},
      {with_robot("--model stance_torso --q 0,0 --qd 0,0,0"), "--q"},
      {with_robot("--model stance_torso --q 0,0,0 --qd 0,0,0 --qdd 1"), "--qdd"},
      {with_robot("--model stance_torso --q 0,zero,0 --qd 0,0,0"), "--q"},
      {"eval --model swing --params /nonexistent.yaml --q 0,0 --qd 0,0", "/nonexistent.yaml"},
      {"eval --model swing --params " + bad_robot_file("m2: 2.0", "m2: -2.0") + " --q 0,0 --qd 0,0", "'m2'"},
      {"eval --model swing --params " + bad_robot_file("l1: 0.40", "") + " --q 0,0 --qd 0,0", "'l1'"},
  };
  for (const auto& [args, message] : cases) {
    const Run r = run(args);
    INFO(args << " -> " << r.err);
    CHECK(r.status == 2);  // the exit policy: bad input
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Contains(message));
  }
}

TEST_CASE("eval never prints a non-finite number: an overflow is an error naming the quantity", "[cli]") {
  const Run huge = run(with_robot("--model stance_torso --q 0,0,0 --qd 1e200,1e200,1e200"));
  CHECK(huge.status == 2);
  CHECK(huge.out.empty());
  CHECK_THAT(huge.err, Catch::Contains("overflowed") && Catch::Contains("c is not finite"));
  const Run inf = run(with_robot("--model swing --q inf,0 --qd 0,0"));
  CHECK(inf.status == 2);
  CHECK_THAT(inf.err, Catch::Contains("--q") && Catch::Contains("not a finite number"));
}
