// The emitted headers' hand-written parts are templates (generator/templates/*.in): a
// placeholder without a value is a bug of the emitter, not silently left in a header.
#include <catch2/catch.hpp>

#include "bipedgen/codegen/header_templates.hpp"
#include "bipedgen/codegen/model_header.hpp"
#include "bipedgen/common/input_error.hpp"

using bipedgen::codegen::fill_template;

TEST_CASE("a template is filled by name, and an unfilled placeholder is an internal error", "[codegen]") {
  CHECK(fill_template("// @file@ from @model@.", {{"file", "a.hpp"}, {"model", "m"}}) == "// a.hpp from m.");
  CHECK_THROWS_AS(fill_template("// @file@ from @model@.", {{"file", "a.hpp"}}), bipedgen::InternalError);
  CHECK_THROWS_AS(fill_template("// @file", {{"file", "a.hpp"}}), bipedgen::InternalError);
  // every shipped template fills with the values the emitter passes
  CHECK_THAT(fill_template(bipedgen::codegen::templates::dynamics_wrappers, {{"first", "const Constants<S>& k"}, {"pass", "k"}}),
             Catch::Contains("inverse_dynamics(const Constants<S>& k,"));
}

TEST_CASE("the model file's stem names the generated namespace, and must be an identifier", "[codegen]") {
  CHECK(bipedgen::codegen::robot_namespace("models/paper_biped.yaml") == "paper_biped");
  CHECK_THROWS_AS(bipedgen::codegen::robot_namespace("models/paper-biped.yaml"), bipedgen::InputError);
}
