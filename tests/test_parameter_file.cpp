// Parameter files: every problem named with the file, the key and the line.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"

namespace {
std::string robot_text() {
  std::ifstream in(BIPED_ROBOT_FILE);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string t = robot_text();
  const size_t at = t.find(from);
  REQUIRE(at != std::string::npos);
  return t.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    biped::parse_parameters(text, "robot.yaml");
  } catch (const biped::ParameterError& e) {
    return e.what();
  }
  FAIL("no error raised");
  return "";
}
}  // namespace

TEST_CASE("the shipped robot loads", "[params]") {
  const biped::ParameterSet p = biped::load_parameters(BIPED_ROBOT_FILE);
  CHECK(p.values.size() == 16);
  CHECK(p.values.at("m3") > p.values.at("m2"));  // the heavy torso the paper asks for
}

TEST_CASE("bad parameter files are rejected with file, key and line", "[params]") {
  CHECK_THAT(error_of(replaced("m3: 12.0", "m3: -12.0")),
             Catch::Contains("robot.yaml:") && Catch::Contains("'m3'") && Catch::Contains("positive"));
  CHECK_THAT(error_of(replaced("R: 0.10", "R: 0")), Catch::Contains("'R'") && Catch::Contains("positive"));
  CHECK_THAT(error_of(replaced("l2: 0.42", "l2: long")), Catch::Contains("'l2'") && Catch::Contains("number"));
  CHECK_THAT(error_of(replaced("I3: 0.36\n", "")), Catch::Contains("'I3'") && Catch::Contains("missing"));
  CHECK_THAT(error_of(replaced("g: 9.81", "g: 9.81\nmass: 3")), Catch::Contains("'mass'") && Catch::Contains("unknown"));
  CHECK_THAT(error_of(replaced("g: 9.81", "g: 9.81\nm3: 13")), Catch::Contains("'m3'") && Catch::Contains("duplicate key (first at line"));
  CHECK_THAT(error_of(replaced("b1: 0.22", "b1: [0.22]")), Catch::Contains("'b1'"));
  CHECK_THAT(error_of("m0: [1, 2"), Catch::Contains("malformed YAML"));
  CHECK_THAT(error_of(replaced("m1: 1.2", "m1: .nan")), Catch::Contains("'m1'"));
  // angles may be negative
  CHECK_NOTHROW(biped::parse_parameters(replaced("beta: 0.0", "beta: -0.1"), "robot.yaml"));
}

TEST_CASE("the line of the offending key is given", "[params]") {
  const std::string text = replaced("m3: 12.0", "m3: -1");
  const size_t at = text.find("m3: -1");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  CHECK_THAT(error_of(text), Catch::Contains("robot.yaml:" + std::to_string(line)));
}

TEST_CASE("numbers out of a double's range are named as such, and parameters out of their stated range are refused", "[params]") {
  // what the number is, not "not a finite number"
  CHECK_THAT(error_of(replaced("R: 0.10", "R: 1e-320")), Catch::Contains("'R'") && Catch::Contains("smallest normal double"));
  CHECK_THAT(error_of(replaced("R: 0.10", "R: 1e-400")), Catch::Contains("'R'") && Catch::Contains("smallest normal double"));
  CHECK_THAT(error_of(replaced("l1: 0.40", "l1: 1e400")), Catch::Contains("'l1'") && Catch::Contains("largest double"));
  CHECK_THAT(error_of(replaced("m1: 1.2", "m1: .inf")), Catch::Contains("'m1'") && Catch::Contains("finite"));
  // finite but absurd: huge lengths would overflow the generated functions
  CHECK_THAT(error_of(replaced("l1: 0.40", "l1: 1e308")), Catch::Contains("'l1'") && Catch::Contains("[1e-06, 1000] m"));
  CHECK_THAT(error_of(replaced("m3: 12.0", "m3: 1e9")), Catch::Contains("'m3'") && Catch::Contains("kg"));
  CHECK_THAT(error_of(replaced("beta: 0.0", "beta: 2.0")), Catch::Contains("'beta'") && Catch::Contains("pi/2"));
  // a centre of mass beyond its link's end
  CHECK_THAT(error_of(replaced("b1: 0.22", "b1: 0.45")), Catch::Contains("'b1'") && Catch::Contains("b1 <= l1 does not hold"));
  CHECK_THAT(error_of(replaced("b2: 0.20", "b2: 0.43")), Catch::Contains("'b2'") && Catch::Contains("l2"));
  CHECK_NOTHROW(biped::parse_parameters(replaced("b1: 0.22", "b1: 0.40"), "robot.yaml"));  // at the knee: allowed
}
