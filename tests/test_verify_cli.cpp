// `bipedgen verify` as a program: the JSON contract of DESIGN.md and the
// exit codes for bad input.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_command.hpp"

namespace {
using Run = test::CommandResult;

Run run(const std::string& args) { return test::run_command(std::string(BIPEDGEN_EXE) + " " + args); }
}  // namespace

TEST_CASE("verify --json follows the contract", "[cli]") {
  const Run r = run(std::string("verify --json --model ") + BIPEDGEN_MODEL);
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j.contains("checks"));
  REQUIRE(j["checks"].size() == 27);
  for (const auto& c : j["checks"]) {
    for (const char* key : {"id", "verdict", "printed", "derived", "difference"}) CHECK(c.contains(key));
    const std::string verdict = c["verdict"];
    CHECK((verdict == "match" || verdict == "mismatch"));
    const std::string diff = c["difference"];
    CHECK((verdict == "match") == (diff.find_first_not_of("0[], ") == std::string::npos));
  }
}

TEST_CASE("bipedgen follows the exit policy: 2 for a usage error or a bad option value, 0 for --help", "[cli]") {
  CHECK(run("verify --no-such-option").status == 2);
  CHECK(run("emit").status == 2);  // --out is required
  CHECK(run("emit --out /nonexistent_dir_bipedgen").status == 2);
  CHECK(run("emit --out . --models no_such_model").status == 2);
  CHECK(run("--help").status == 0);
}

TEST_CASE("verify is deterministic: two runs, identical bytes", "[cli]") { CHECK(run("verify --json").out == run("verify --json").out); }

TEST_CASE("verify on a bad model file fails with nothing on stdout", "[cli]") {
  const std::string path = std::string(BIPEDGEN_TEST_DATA) + "/../../build_missing_model.yaml";
  const Run r = run("verify --model " + path);
  CHECK(r.status == 2);  // the exit policy: bad input
  CHECK(r.out.empty());
}
