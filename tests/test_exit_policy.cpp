// The one exit-code policy of both command lines (common/exit_policy.hpp):
// 0 success, 2 bad input, 3 internal inconsistency, 1 anything else.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "bipedgen/common/exit_policy.hpp"
#include "bipedgen/common/input_error.hpp"

namespace {

// Runs a one-option command line whose command throws `error` (or returns 0).
template <class Error>
int exit_of(std::vector<std::string> args, const Error* error) {
  CLI::App app{"test", "test"};
  int value = 0;
  app.add_option("--value", value);
  std::vector<char*> argv;
  args.insert(args.begin(), "test");
  argv.reserve(args.size());
  for (std::string& a : args) argv.push_back(a.data());
  return bipedgen::run_command_line(app, static_cast<int>(argv.size()), argv.data(), [&] {
    if (error != nullptr) throw *error;
    return 0;
  });
}

}  // namespace

TEST_CASE("the exit code names the kind of failure", "[exit]") {
  const bipedgen::InputError bad_file("robot.yaml", "m1", 3, "must be positive");
  const bipedgen::InputError bad_option("--q: expected 3 values");
  const bipedgen::InternalError inconsistent("two routes disagree");
  const std::runtime_error other("disk full");
  CHECK(exit_of<std::runtime_error>({}, nullptr) == 0);
  CHECK(exit_of({}, &bad_file) == 2);
  CHECK(exit_of({}, &bad_option) == 2);
  CHECK(exit_of({}, &inconsistent) == 3);
  CHECK(exit_of({}, &other) == 1);
  CHECK(exit_of<std::runtime_error>({"--value", "seven"}, nullptr) == 2);  // a usage error is bad input
  CHECK(exit_of<std::runtime_error>({"--unknown"}, nullptr) == 2);
  CHECK(exit_of<std::runtime_error>({"--help"}, nullptr) == 0);
}

TEST_CASE("an input error names file, line, key and problem", "[exit]") {
  CHECK(std::string(bipedgen::InputError("robot.yaml", "m1", 3, "must be positive").what()) == "robot.yaml:3: key 'm1': must be positive");
  CHECK(std::string(bipedgen::InputError("robot.yaml", "", 0, "cannot open").what()) == "robot.yaml: cannot open");
}

TEST_CASE("nothing thrown while a command line is set up leaves main", "[exit]") {
  CHECK(bipedgen::guard_main("t", [] { return 7; }) == 7);
  CHECK(bipedgen::guard_main("t", []() -> int { throw bipedgen::InputError("--q: expected 3 values"); }) == 2);
  CHECK(bipedgen::guard_main("t", []() -> int { throw bipedgen::InternalError("two routes disagree"); }) == 3);
  CHECK(bipedgen::guard_main("t", []() -> int { throw 42; }) == 1);  // not even a std::exception
}
