// Bad model files: each problem gets a message naming the file, the key and
// (where yaml-cpp knows it) the line.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bipedgen/common/input_error.hpp"
#include "bipedgen/kinematics.hpp"
#include "bipedgen/model_file.hpp"

using namespace bipedgen;

namespace {
std::string model_text() {
  std::ifstream in(BIPEDGEN_MODEL);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string t = model_text();
  const size_t at = t.find(from);
  REQUIRE(at != std::string::npos);
  return t.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    parse_robot(text, "robot.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no error raised");
  return "";
}

// The bundled model with `from` replaced by `to` must be refused naming `key` and the problem.
struct Rejection {
  std::string from, to, key, problem;
};
void check_rejections(const std::vector<Rejection>& cases) {
  for (const Rejection& c : cases) {
    INFO(c.to);
    const std::string e = error_of(replaced(c.from, c.to));
    CHECK_THAT(e, Catch::Contains("robot.yaml:") && Catch::Contains("'" + c.key + "'") && Catch::Contains(c.problem));
  }
}

int line_of(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}
}  // namespace

TEST_CASE("the bundled model loads with the paper's symbols", "[model]") {
  const RobotDescription r = load_robot(BIPEDGEN_MODEL);
  for (const char* p : {"m0", "m1", "m2", "m", "m3", "I1", "I2", "I3", "b1", "b2", "b3", "l1", "l2", "R", "beta", "g"}) {
    CHECK(r.has_parameter(p));
  }
  CHECK(r.models.size() == 4);
  CHECK(r.model("full_ss").coordinates.size() == 5);
}

TEST_CASE("malformed YAML names the file and line", "[model]") {
  const std::string text = replaced("  m1:   {kind: mass, ", "  m1:   {kind: mass, [");
  const std::string e = error_of(text);
  CHECK_THAT(e, Catch::Contains("robot.yaml:"));
  CHECK_THAT(e, Catch::Contains("malformed YAML"));
}

TEST_CASE("an unknown symbol in an expression names the key and line", "[model]") {
  const std::string text = replaced("kneeL: {from: aL, length: l1,", "kneeL: {from: aL, length: l7,");
  const std::string e = error_of(text);
  CHECK_THAT(e, Catch::Contains("points.kneeL.length"));
  CHECK_THAT(e, Catch::Contains("l7"));
  CHECK_THAT(e, Catch::Contains("robot.yaml:" + std::to_string(line_of(text, "length: l7"))));
}

TEST_CASE("a missing key is named with its parent", "[model]") {
  const std::string e = error_of(replaced("torso:  {mass: m3, inertia: I3, com:", "torso:  {inertia: I3, com:"));
  CHECK_THAT(e, Catch::Contains("bodies.torso.mass"));
  CHECK_THAT(e, Catch::Contains("missing required key"));
}

TEST_CASE("a body that depends on no coordinate of its model is rejected", "[model]") {
  const std::string e = error_of(replaced("hipmass: {mass: m, com: {point: hip}}", "hipmass: {mass: m, com: {at: [0, l2]}}"));
  CHECK_THAT(e, Catch::Contains("models.stance_torso.bodies"));
  CHECK_THAT(e, Catch::Contains("depends on no coordinate"));
}

TEST_CASE("a body outside its model's coordinates is rejected", "[model]") {
  const std::string e =
      error_of(replaced("bodies: [shankL, thighL, hipmass, torso]\n", "bodies: [shankL, thighL, hipmass, torso, footR]\n"));
  CHECK_THAT(e, Catch::Contains("depends on coordinate"));
}

TEST_CASE("a non-positive literal mass is rejected", "[model]") {
  const std::string e = error_of(replaced("hipmass: {mass: m,", "hipmass: {mass: -2,"));
  CHECK_THAT(e, Catch::Contains("bodies.hipmass.mass"));
  CHECK_THAT(e, Catch::Contains("positive"));
}

TEST_CASE("an unknown parameter kind and a bad derived angle are rejected", "[model]") {
  CHECK_THAT(error_of(replaced("m0:   {kind: mass,", "m0:   {kind: weight,")), Catch::Contains("parameters.m0.kind"));
  CHECK_THAT(error_of(replaced("th1L: d1L/R", "th1L: d1L^2/R")), Catch::Contains("constant multiple"));
}

TEST_CASE("a missing model file is reported by name", "[model]") {
  CHECK_THROWS_WITH(load_robot("/nonexistent/robot.yaml"), Catch::Contains("/nonexistent/robot.yaml"));
}

TEST_CASE("a name that cannot be a C++ identifier is refused with its key", "[model]") {
  const std::string point = error_of(replaced("  kneeL: {from: aL,", "  knee-L: {from: aL,"));
  CHECK_THAT(point, Catch::Contains("points.knee-L") && Catch::Contains("identifier"));
  const std::string model = error_of(replaced("  full_ss:", "  2full_ss:"));
  CHECK_THAT(model, Catch::Contains("models.2full_ss") && Catch::Contains("identifier"));
}

TEST_CASE("a model too large to derive is refused with the limit before any algebra", "[model][limits]") {
  const std::string deep = "l1" + std::string(20, ')');
  const std::string nested =
      error_of(replaced("kneeL: {from: aL, length: l1,", "kneeL: {from: aL, length: " + std::string(20, '(') + deep + ","));
  CHECK_THAT(nested, Catch::Contains("points.kneeL.length") && Catch::Contains("nested 20 deep") && Catch::Contains("limit is 12"));
  std::string sum = "l1";
  for (int i = 0; i < 200; ++i) sum += " + l1";
  CHECK_THAT(error_of(replaced("kneeL: {from: aL, length: l1,", "kneeL: {from: aL, length: " + sum + ",")),
             Catch::Contains("characters") && Catch::Contains("limit is 400"));
  std::string many;
  for (int i = 0; i < 30; ++i) many += "  extra" + std::to_string(i) + ": {kind: angle}\n";
  CHECK_THAT(error_of(replaced("coordinates:         # the paper's joint variables\n", "coordinates:\n" + many)),
             Catch::Contains("coordinates") && Catch::Contains("the limit is 32"));
  std::string few;  // 16 more: 21 in the file, within its limit, but 21 in one model
  for (int i = 0; i < 16; ++i) few += "  extra" + std::to_string(i) + ": {kind: angle}\n";
  std::string names = "d1L, th2L, th3, d1R, th2R";
  for (int i = 0; i < 16; ++i) names += ", extra" + std::to_string(i);
  std::string text = replaced("coordinates:         # the paper's joint variables\n", "coordinates:\n" + few);
  const std::string list = "coordinates: [d1L, th2L, th3, d1R, th2R]";
  text.replace(text.find(list), list.size(), "coordinates: [" + names + "]");
  CHECK_THAT(error_of(text), Catch::Contains("models.full_ss.coordinates") && Catch::Contains("the limit is 20"));
}

TEST_CASE("a division by zero in an expression is refused before GiNaC evaluates it", "[model]") {
  // GiNaC's own error on 1/0 leaks the half-built power (LeakSanitizer): the guard answers first.
  for (const char* divisor : {"0", "(b1 - b1)", "(2.5e-1 - 0.25)"}) {
    const std::string text = replaced("length: b2, angle: th2L", std::string("length: b2/") + divisor + ", angle: th2L");
    const std::string message = error_of(text);
    CHECK_THAT(message, Catch::Contains("robot.yaml:" + std::to_string(line_of(text, "b2/"))));
    CHECK_THAT(message, Catch::Contains("com.length"));
    CHECK_THAT(message, Catch::Contains("division by zero ('"));  // the guard's words, not GiNaC's
  }
  CHECK_THAT(error_of(replaced("length: b2, angle: th2L", "length: b2*(b1 - b1)^0, angle: th2L")), Catch::Contains("0^0 is undefined"));
}

TEST_CASE("divisors that are not zero pass the guard unchanged", "[model]") {
  // A divisor is zero only once its names and numbers are put in: nothing may cancel before.
  for (const char* length : {"b2/2", "b2*(l2 - b2)^(-1)*b2", "b2*(b1 - b1)^2/l2 + b2", "b2^-1*b2^2", "(1/2)^(-1)*b2/2"}) {
    const std::string text = replaced("length: b2, angle: th2L", std::string("length: ") + length + ", angle: th2L");
    CHECK_NOTHROW(parse_robot(text, "robot.yaml"));
  }
}

TEST_CASE("walking roles are read: contacts, legs, actuation, limits, parameter constraints", "[model][walking]") {
  const RobotDescription r = load_robot(BIPEDGEN_MODEL);
  REQUIRE(r.contacts.size() == 2);
  CHECK(r.contact("soleR").shape == ContactShape::rolling);
  CHECK(r.contact("soleR").coordinate == "d1R");
  REQUIRE(r.legs.has_value());
  CHECK(r.legs->stance == "soleL");
  CHECK(r.legs->swap[0].source == "d1R");  // d1L <- d1R
  CHECK(r.actuated.size() == 5);
  REQUIRE(r.limits.size() == 2);
  CHECK(r.limits[0].name == "knee_flexion_L");
  REQUIRE(r.parameter_constraints.size() == 2);
  CHECK((r.parameter_constraints[0].value - (r.parameter("l1").symbol - r.parameter("b1").symbol)).expand().is_zero());
}

TEST_CASE("bad walking roles name the key and the problem", "[model][walking]") {
  const std::vector<Rejection> cases = {
      {"soleR: {point: soleR, rolling", "soleR: {point: toe, rolling", "contacts.soleR.point", "unknown point 'toe'"},
      {"rolling: {radius: R, coordinate: d1R", "rolling: {radius: l1, coordinate: d1R", "contacts.soleR.rolling.coordinate",
       "rolling needs d = radius * theta"},
      {"rolling: {radius: R, coordinate: d1R", "rolling: {radius: R, coordinate: th2R", "contacts.soleR.rolling.coordinate",
       "not a length coordinate"},
      {"rolling: {radius: R, coordinate: d1R, length: 0.2}", "rolling: {radius: R, coordinate: d1R, length: 0}",
       "contacts.soleR.rolling.length", "must be positive"},
      {"rolling: {radius: R, coordinate: d1R, length: 0.2}", "rolling: {radius: d1R, coordinate: d1R, length: 0.2}",
       "contacts.soleR.rolling.radius", "in the parameters only"},
      {"soleR: {point: soleR, rolling: {radius: R, coordinate: d1R, length: 0.2}}",
       "soleR: {point: soleR, shape: point, flat: {length: 1}}", "contacts.soleR", "a contact has one shape"},
      {"  swing: soleR\n", "  swing: soleL\n", "legs.swing", "must differ"},
      {"  swing: soleR\n", "  swing: heel\n", "legs.swing", "'heel' is not a contact"},
      {"th2R: th2L}", "th2R: th3}", "legs.swap.th2R", "already the source"},
      {"th2R: th2L}", "th2R: 2*th2L}", "legs.swap.th2R", "a permutation with signs or offsets"},
      {"th2R: th2L}", "th2R: th2L + d1L}", "legs.swap.th2R", "a permutation with signs or offsets"},
      {"d1R: d1L, th2R: th2L}", "d1R: d1L}", "legs.swap", "no entry for coordinate 'th2R'"},
      {"actuated: [d1L, th2L", "actuated: [d1L, d1L", "actuated", "listed twice"},
      {"actuated: [d1L, th2L", "actuated: [d1L, knee", "actuated", "unknown coordinate 'knee'"},
      {"\"beta + th1L - th2L >= 0\"", "\"beta + th1L - th2L\"", "limits.knee_flexion_L", "one '>=' or '<='"},
      {"\"beta + th1L - th2L >= 0\"", "\"beta >= 0\"", "limits.knee_flexion_L", "a limit names a coordinate"},
      {"\"beta + th1L - th2L >= 0\"", "\"th2L_dot >= 0\"", "limits.knee_flexion_L", "th2L_dot"},  // rates are no names here
      {"\"b1 <= l1\"", "\"b1 <= d1L\"", "parameter_constraints.b1", "names parameters only"},
      {"\"b1 <= l1\"", "\"b1 <= l9\"", "parameter_constraints.b1", "l9"},
      {"actuated: [", "actuators: [", "actuators", "unknown key"},
  };
  check_rejections(cases);
}

TEST_CASE("a floating view gets the free base's coordinates before its own", "[model][floating]") {
  const RobotDescription r = load_robot(BIPEDGEN_MODEL);
  CHECK(r.model("floating").base == "soleL");
  REQUIRE(r.base_coordinates.size() == 3);
  CHECK(r.base_coordinates[0].name == "base_x");
  CHECK_FALSE(r.base_coordinates[1].is_angle);
  CHECK(r.base_coordinates[2].is_angle);
  CHECK(r.model("full_ss").base.empty());
}

TEST_CASE("bad floating views name the key and the problem", "[model][floating]") {
  const std::vector<Rejection> cases = {
      {"    base: soleL\n", "    base: heel\n", "models.floating.base", "'heel' is not a contact"},
      {"    base: soleL\n", "    base: soleR\n", "models.floating.base", "moves with the coordinates"},
      {"    base: soleL\n", "    base: soleL\n    origin: hip\n", "models.floating.base", "no fixed 'origin'"},
      {"    base: soleL\n", "    bass: soleL\n", "models.floating.bass", "unknown key"},
      {"  th2R: {kind: angle", "  base_x: {kind: length}\n  th2R: {kind: angle", "models.floating.base", "'base_x' is already defined"},
      {"    base: soleL\n", "    base: soleL\n    base_pitch: maybe\n", "models.floating.base_pitch", "expected true or false"},
      {"    balance: th3", "    base_pitch: false\n    balance: th3", "models.full_ss.base_pitch", "belongs to a floating view"},
  };
  check_rejections(cases);
}

TEST_CASE("a floating view with base_pitch: false only slides: the compass gait", "[model][floating]") {
  const RobotDescription r = load_robot((std::filesystem::path(BIPEDGEN_MODEL).parent_path() / "compass_gait.yaml").string());
  CHECK(r.model("floating").base == "foot_st");
  CHECK_FALSE(r.model("floating").base_pitch);
  CHECK(r.model("single_support").base.empty());
  const TrigRing ring = r.ring();
  const ModelKinematics k = build_kinematics(r, "floating", ring);
  REQUIRE(k.q.size() == 4);
  CHECK(k.q[0].name == "base_x");
  CHECK(k.q[1].name == "base_y");
  CHECK(k.q[2].name == "th_st");
}

TEST_CASE("decimal literals are read exactly", "[model]") {
  const RobotDescription r = load_robot(BIPEDGEN_MODEL);
  CHECK(r.contact("soleL").length == GiNaC::numeric(1, 5));
}

TEST_CASE("the largest model accepted: a 20-link chain loads", "[model][limits]") {
  const RobotDescription r = load_robot(std::string(BIPEDGEN_TEST_DATA) + "/models/chain20.yaml");
  CHECK(r.model("chain").coordinates.size() == 20);
  CHECK(r.parameters.size() == 81);
}
