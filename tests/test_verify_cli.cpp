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

// The physics checks' numbers too: GiNaC's operand order changes from run to run, their sums must not.
TEST_CASE("verify --physics is deterministic: two runs, identical bytes", "[cli][physics]") {
  CHECK(run("verify --json --physics").out == run("verify --json --physics").out);
  const std::string chain = "verify --json --model " + std::string(BIPEDGEN_TEST_DATA) + "/slider_chain.yaml";
  CHECK(run(chain).out == run(chain).out);
}

TEST_CASE("verify on a bad model file fails with nothing on stdout", "[cli]") {
  const std::string path = std::string(BIPEDGEN_TEST_DATA) + "/../../build_missing_model.yaml";
  const Run r = run("verify --model " + path);
  CHECK(r.status == 2);  // the exit policy: bad input
  CHECK(r.out.empty());
}

TEST_CASE("verify on a model without printed formulas runs the physics checks and exits 0", "[cli][physics]") {
  const Run r = run("verify --json --model " + std::string(BIPEDGEN_TEST_DATA) + "/slider_chain.yaml");
  REQUIRE(r.status == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["checks"].size() == 12);  // two models, six checks each: no paper check
  for (const auto& c : j["checks"]) {
    INFO(c.dump());
    CHECK(c["group"] == "physics");
    CHECK(c["verdict"] == "pass");
    CHECK(c["residual"].is_number());
    CHECK(c["detail"].is_string());
    const std::string id = c["id"];
    CHECK((id.starts_with("chain.") || id.starts_with("arm.")));
  }
  const Run table = run("verify --model " + std::string(BIPEDGEN_TEST_DATA) + "/slider_chain.yaml");
  CHECK(table.status == 0);
  CHECK(table.out.find("chain.energy_balance") != std::string::npos);
  CHECK(table.out.find("12 physics checks: 12 pass, 0 fail") != std::string::npos);
}

TEST_CASE("verify --physics adds the physics checks after the paper's, which stay as they are", "[cli][physics]") {
  const Run plain = run("verify --json");
  const Run both = run("verify --json --physics");
  REQUIRE(both.status == 0);
  const auto p = nlohmann::json::parse(plain.out), b = nlohmann::json::parse(both.out);
  REQUIRE(b["checks"].size() == p["checks"].size() + 24);  // four models (the floating view too), six checks each
  for (size_t i = 0; i < p["checks"].size(); ++i) CHECK(b["checks"][i] == p["checks"][i]);
  for (size_t i = p["checks"].size(); i < b["checks"].size(); ++i) {
    INFO(b["checks"][i].dump());
    CHECK(b["checks"][i]["group"] == "physics");
    CHECK(b["checks"][i]["verdict"] == "pass");
  }
  for (const auto& c : p["checks"]) CHECK(c["group"] != "physics");  // none without --physics
}
