// The paper check's findings pinned by a golden file a person reviewed
// (tests/data/verify_golden.json): a regression in the derivation, the
// canonical form or the correction search changes a verdict, a difference or a
// finding, and fails here even where the other tests' properties still hold.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>

#include "bipedgen/model_file.hpp"
#include "bipedgen/paper_check.hpp"
#include "bipedgen/printed_formulas.hpp"
#include "bipedgen/verify_report.hpp"

TEST_CASE("the paper check reports exactly the reviewed verdicts, differences and corrections", "[verify][golden]") {
  std::ifstream in(std::string(BIPEDGEN_TEST_DATA) + "/verify_golden.json");
  REQUIRE(in);
  const nlohmann::json golden = nlohmann::json::parse(in);
  const bipedgen::RobotDescription robot = bipedgen::load_robot(BIPEDGEN_MODEL);
  const nlohmann::json derived =
      bipedgen::verify_json(bipedgen::check_paper(robot, bipedgen::load_printed_formulas(BIPEDGEN_PRINTED, robot)));
  REQUIRE(derived["checks"].size() == golden["checks"].size());
  for (size_t i = 0; i < golden["checks"].size(); ++i) {
    const nlohmann::json& want = golden["checks"][i];
    const nlohmann::json& got = derived["checks"][i];
    INFO("check " << want["id"]);
    CHECK(got["id"] == want["id"]);
    CHECK(got["verdict"] == want["verdict"]);
    CHECK(got["difference"] == want["difference"]);
    CHECK(got["notes"] == want["notes"]);
  }
}
