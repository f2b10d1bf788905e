// The problem file's rejections (runtime/src/io/problem_file.cpp, the shared keys of
// paper_gait_keys.cpp and common/'s YamlReader), one row each: the message names the file,
// the line, the key and the problem, exactly; through `biped optimize` for some rows, which
// then exit 2 and write nothing. The values just inside each bound are accepted.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "biped/io/problem_file.hpp"
#include "bipedgen/common/input_error.hpp"
#include "run_command.hpp"

namespace {

// A valid problem, a key a line; the rows edit it by line number.
const std::vector<std::string> kBase = {
    "speed: 0.7",                                                          // 1
    "step_length: 0.4",                                                    // 2
    "sole_length: 0.2",                                                    // 3
    "cop_margin: 0.02",                                                    // 4
    "swing_clearance: 0.03",                                               // 5
    "clearance_window: 0.5",                                               // 6
    "friction: 0.7",                                                       // 7
    "normal_force_min: 10",                                                // 8
    "torque_limit: {d1L: 400, th2L: 150, th3: 150, d1R: 400, th2R: 150}",  // 9
    "rate_limit: {d1L: 2, th2L: 10, th3: 10, d1R: 2, th2R: 10}",           // 10
    "nodes: 40",                                                           // 11
    "objective: torque_squared",                                           // 12
};
constexpr int kAppend = 13;  // a row's edit at this line adds lines after the last
constexpr int kWhole = -1;   // a row's text is the whole file

// kBase with line `line` replaced by `text` (one or more lines; "" deletes it), or `text` appended,
// or `text` alone.
std::string edited(int line, const std::string& text) {
  if (line == kWhole) return text;
  std::string out;
  for (size_t i = 0; i < kBase.size(); ++i) {
    if (static_cast<int>(i) + 1 != line) {
      out += kBase[i] + "\n";
    } else if (!text.empty()) {
      out += text + "\n";
    }
  }
  if (line == kAppend) out += text + "\n";
  return out;
}

// The paper's constraints need double support and come after the base.
const std::string kPaper = "double_support_fraction: 0.2\npaper_constraints: true";

struct Rejection {
  int line;              // the line of kBase the edit replaces, kAppend or kWhole
  std::string text;      // what it puts there
  std::string location;  // the message's "p.yaml:<line>: key '<key>'"
  std::string problem;   // the rest of the message, after ": "
  bool cli = false;      // also through biped optimize
};

// Every throw of the problem file's reader, in the order of problem_file.cpp.
const std::vector<Rejection>& rejections() {
  static const std::vector<Rejection> rows = {
      // the file as YAML (common/yaml_reader.cpp)
      {9, "torque_limit: {d1L: 400, th2L: 150", "p.yaml:10", "malformed YAML: end of map flow not found", true},
      {kAppend, "---\nspeed: 0.9", "p.yaml:13", "a second YAML document ('---'): expected one"},
      {kAppend, "---\n[unclosed", "p.yaml:15", "malformed YAML: end of sequence flow not found"},
      {kWhole, ",\n", "p.yaml:1", "expected a mapping of problem keys"},
      {kAppend, "nodes: 80", "p.yaml:13: key 'nodes'", "duplicate key (first at line 11)", true},
      {kAppend, "? [nodes, 80]\n: 1", "p.yaml:13", "expected a name as key, got a sequence or a mapping"},
      // the top level
      {kWhole, "- speed: 0.7\n", "p.yaml:1", "expected a mapping of problem keys"},
      {kWhole, "0.7\n", "p.yaml:1", "expected a mapping of problem keys"},
      {kAppend, "speeed: 0.7", "p.yaml:13: key 'speeed'", "unknown key"},
      {1, "", "p.yaml:1: key 'speed'", "missing required key"},
      {1, "speed: fast", "p.yaml:1: key 'speed'", "expected a number, got 'fast'"},
      {1, "speed: .nan", "p.yaml:1: key 'speed'", "expected a finite number, got '.nan'", true},
      {1, "speed: -inf", "p.yaml:1: key 'speed'", "expected a finite number, got '-inf'"},
      {1, "speed: [0.7]", "p.yaml:1: key 'speed'", "expected a number"},
      {1, "speed: 0", "p.yaml:1: key 'speed'", "must be positive"},
      {1, "speed: -0.7", "p.yaml:1: key 'speed'", "must be positive"},
      {2, "step_length: 2.1", "p.yaml:2: key 'step_length'", "must be at most 2 m"},
      {1, "speed: 9", "p.yaml:1: key 'speed'", "gives a step period outside 0.05 to 10 s", true},
      {1, "speed: 0.039", "p.yaml:1: key 'speed'", "gives a step period outside 0.05 to 10 s"},
      {3, "sole_length: 0", "p.yaml:3: key 'sole_length'", "must be positive"},
      {4, "cop_margin: -0.01", "p.yaml:4: key 'cop_margin'", "must be >= 0 and less than half the sole"},
      {4, "cop_margin: 0.1", "p.yaml:4: key 'cop_margin'", "must be >= 0 and less than half the sole"},
      {4, "", "p.yaml:1: key 'cop_margin'", "missing required key"},
      {5, "swing_clearance: -0.01", "p.yaml:5: key 'swing_clearance'", "must be from 0 to 0.5 m"},
      {5, "swing_clearance: 0.51", "p.yaml:5: key 'swing_clearance'", "must be from 0 to 0.5 m"},
      {6, "clearance_window: 0", "p.yaml:6: key 'clearance_window'", "must be between 0 and 1"},
      {6, "clearance_window: 1", "p.yaml:6: key 'clearance_window'", "must be between 0 and 1"},
      {7, "friction: 1e400", "p.yaml:7: key 'friction'", "'1e400' is out of range: its magnitude exceeds the largest double (1.8e308)"},
      {7, "friction: 1e-320", "p.yaml:7: key 'friction'",
       "'1e-320' is out of range: a nonzero magnitude below the smallest normal double (2.2e-308)"},
      {7, "friction: 0", "p.yaml:7: key 'friction'", "must be positive"},
      {8, "normal_force_min: -1", "p.yaml:8: key 'normal_force_min'", "must be >= 0"},
      // the limits, per joint
      {9, "", "p.yaml:1: key 'torque_limit'", "missing required key"},
      {9, "torque_limit: 400", "p.yaml:9: key 'torque_limit'", "expected a mapping of the joints d1L th2L th3 d1R th2R"},
      {9, "torque_limit: [400, 150, 150, 400, 150]", "p.yaml:9: key 'torque_limit'",
       "expected a mapping of the joints d1L th2L th3 d1R th2R"},
      {9, "torque_limit: {d1L: 400, th2L: 150, th3: 150, d1R: 400, th2R: 150, th4: 1}", "p.yaml:9: key 'torque_limit.th4'", "unknown key"},
      {9, "torque_limit: {d1L: 400, th2L: 150, d1R: 400, th2R: 150}", "p.yaml:9: key 'torque_limit.th3'", "missing required key"},
      {9, "torque_limit: {d1L: 400, th2L: 150, th3: 0, d1R: 400, th2R: 150}", "p.yaml:9: key 'torque_limit.th3'", "must be positive"},
      {9, "torque_limit: {d1L: 400, th2L: 150, th3: NaN, d1R: 400, th2R: 150}", "p.yaml:9: key 'torque_limit.th3'",
       "expected a finite number, got 'NaN'"},
      {9, "torque_limit: {d1L: 400, th2L: 150, th3: 150, d1R: 400, th2R: 150, d1L: 1}", "p.yaml:9: key 'torque_limit.d1L'",
       "duplicate key (first at line 9)"},
      {10, "rate_limit:\n  d1L: 2\n  th2L: 10\n  th3: 10\n  d1R: -2\n  th2R: 10", "p.yaml:14: key 'rate_limit.d1R'", "must be positive"},
      {10, "rate_limit: {d1L: 2, th2L: 10, th3: 10, d1R: 2}", "p.yaml:10: key 'rate_limit.th2R'", "missing required key"},
      // the nodes: a whole number from 4 to 400
      {11, "nodes: 3", "p.yaml:11: key 'nodes'", "must be a whole number from 4 to 400"},
      {11, "nodes: 401", "p.yaml:11: key 'nodes'", "must be a whole number from 4 to 400", true},
      {11, "nodes: -40", "p.yaml:11: key 'nodes'", "must be a whole number from 4 to 400"},
      {11, "nodes: 40.5", "p.yaml:11: key 'nodes'", "must be a whole number from 4 to 400"},
      {11, "nodes: 1e300", "p.yaml:11: key 'nodes'", "must be a whole number from 4 to 400"},
      {11, "nodes: forty", "p.yaml:11: key 'nodes'", "expected a number, got 'forty'"},
      {11, "", "p.yaml:1: key 'nodes'", "missing required key"},
      {11, "nodes:", "p.yaml:11: key 'nodes'", "has no value (expected a number)"},
      // the objective
      {12, "objective: fastest", "p.yaml:12: key 'objective'", "expected torque_squared, cost_of_transport or zmp_margin, got 'fastest'"},
      {12, "objective: [torque_squared]", "p.yaml:12: key 'objective'", "expected a single value"},
      {12, "objective:", "p.yaml:12: key 'objective'", "has no value"},
      {12, "objective: ~", "p.yaml:12: key 'objective'", "has no value"},
      // double support: a fraction from 0 to 0.5 of at least 2 intervals, or {min, max}
      {kAppend, "double_support_fraction: 0.51", "p.yaml:13: key 'double_support_fraction'", "must be from 0 to 0.5"},
      {kAppend, "double_support_fraction: -0.1", "p.yaml:13: key 'double_support_fraction'", "must be from 0 to 0.5"},
      {kAppend, "double_support_fraction: 0.02", "p.yaml:13: key 'double_support_fraction'",
       "gives fewer than 2 of the 40 intervals (more nodes, or 0 for none)"},
      {kAppend, "double_support_fraction: {min: 0.1, max: 0.3, step: 2}", "p.yaml:13: key 'double_support_fraction.step'", "unknown key"},
      {kAppend, "double_support_fraction: {min: 0.1}", "p.yaml:13: key 'double_support_fraction.max'", "missing required key"},
      {kAppend, "double_support_fraction: {min: 0.1, max: .inf}", "p.yaml:13: key 'double_support_fraction.max'",
       "expected a finite number, got '.inf'"},
      {kAppend, "double_support_fraction: {min: 0.3, max: 0.1}", "p.yaml:13: key 'double_support_fraction'", "needs 0 < min < max <= 0.5"},
      {kAppend, "double_support_fraction: {min: 0, max: 0.3}", "p.yaml:13: key 'double_support_fraction'", "needs 0 < min < max <= 0.5"},
      {kAppend, "double_support_fraction: {min: 0.1, max: 0.6}", "p.yaml:13: key 'double_support_fraction'", "needs 0 < min < max <= 0.5"},
      {kAppend, "double_support_fraction: {min: 0.01, max: 0.03}", "p.yaml:13: key 'double_support_fraction'",
       "gives fewer than 2 of the 40 intervals (more nodes, or 0 for none)"},
      // the paper's constraints, and the keys read only with them
      {kAppend, "paper_constraints: yes please", "p.yaml:13: key 'paper_constraints'", "expected true or false, got 'yes please'"},
      {kAppend, "alpha_deg: 14", "p.yaml:13: key 'alpha_deg'", "is read only with paper_constraints: true"},
      {kAppend, "zmp_reference: {shape: smooth}", "p.yaml:13: key 'zmp_reference'", "is read only with paper_constraints: true"},
      {kAppend, "paper_constraints: false\npaper_lower_body: true", "p.yaml:14: key 'paper_lower_body'",
       "is read only with paper_constraints: true"},
      {kAppend, "paper_constraints: true", "p.yaml:13: key 'paper_constraints'",
       "needs double support (double_support_fraction > 0), as the paper's gait has"},
      {kAppend, "double_support_fraction: {min: 0.1, max: 0.3}\npaper_constraints: true", "p.yaml:14: key 'paper_constraints'",
       "needs a fixed double_support_fraction: the paper's reference is timed by it"},
      {kAppend, kPaper + "\nalpha_deg: 91", "p.yaml:15: key 'alpha_deg'", "must be between 0 and 90 degrees"},
      {kAppend, kPaper + "\nalpha_deg: 0", "p.yaml:15: key 'alpha_deg'", "must be between 0 and 90 degrees"},
      {kAppend, kPaper + "\npaper_lower_body: 1", "p.yaml:15: key 'paper_lower_body'", "expected true or false, got '1'"},
      {kAppend, kPaper + "\nzmp_reference: smooth", "p.yaml:15: key 'zmp_reference'",
       "expected {shape: smooth|linear, single_support_travel: m}"},
      {kAppend, kPaper + "\nzmp_reference: {shape: smooth, travel: 0.1}", "p.yaml:15: key 'zmp_reference.travel'", "unknown key"},
      {kAppend, kPaper + "\nzmp_reference: {shape: wavy}", "p.yaml:15: key 'zmp_reference.shape'", "expected smooth or linear, got 'wavy'"},
      {kAppend, kPaper + "\nzmp_reference: {shape: [smooth]}", "p.yaml:15: key 'zmp_reference.shape'", "expected a single value"},
      {kAppend, kPaper + "\nzmp_reference: {single_support_travel: 0.2}", "p.yaml:15: key 'zmp_reference.single_support_travel'",
       "must be at least 0 and shorter than the sole"},
      {kAppend, kPaper + "\nzmp_reference: {single_support_travel: -0.01}", "p.yaml:15: key 'zmp_reference.single_support_travel'",
       "must be at least 0 and shorter than the sole"},
  };
  return rows;
}

std::string rejection_of(const std::string& text) {
  try {
    (void)biped::parse_problem(text, "p.yaml");
  } catch (const bipedgen::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("every rejection of the problem file names its file, line, key and problem", "[optimize][problem_file]") {
  REQUIRE(rejection_of(edited(0, "")) == "(accepted)");  // the base itself
  for (const Rejection& row : rejections()) {
    INFO("line " << row.line << " made: " << row.text);
    CHECK(rejection_of(edited(row.line, row.text)) == row.location + ": " + row.problem);
  }
  CHECK(rejection_of("") == "p.yaml: expected a mapping of problem keys");
  CHECK_THROWS_WITH(biped::load_problem("no_such_problem.yaml"), "no_such_problem.yaml: cannot open the problem file");
}

TEST_CASE("biped optimize exits 2 on a bad problem file, names its file, line and key, and writes nothing",
          "[optimize][problem_file][cli]") {
  const auto dir = test::fresh_dir("biped_problem_file_");
  std::filesystem::create_directories(dir);
  const std::string problem = (dir / "p.yaml").string();
  const auto out = dir / "out";
  const auto optimize = [&](const std::string& file) {
    return test::run_command(std::string(BIPED_EXE) + " optimize --params " + BIPED_ROBOT_FILE + " --problem " + file + " --out " +
                             out.string());
  };
  int rows = 0;
  for (const Rejection& row : rejections()) {
    if (!row.cli) continue;
    INFO("line " << row.line << " made: " << row.text);
    std::ofstream(problem) << edited(row.line, row.text);
    const test::CommandResult r = optimize(problem);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains(dir.string() + "/" + row.location + ": " + row.problem));
    CHECK(r.out.empty());
    CHECK_FALSE(std::filesystem::exists(out));
    std::filesystem::remove_all(out);  // a failed row's output: not the next row's
    ++rows;
  }
  CHECK(rows >= 5);
  const test::CommandResult missing = optimize((dir / "none.yaml").string());
  CHECK(missing.status == 2);
  CHECK_THAT(missing.err, Catch::Contains((dir / "none.yaml").string() + ": cannot open the problem file"));
  CHECK_FALSE(std::filesystem::exists(out));
  std::filesystem::remove_all(dir);
}

TEST_CASE("the problem file accepts the values just inside each bound, and reads them", "[optimize][problem_file]") {
  const auto parse = [](int line, const std::string& text) { return biped::parse_problem(edited(line, text), "p.yaml"); };
  CHECK(parse(11, "nodes: 4").nodes == 4);
  CHECK(parse(11, "nodes: 400").nodes == 400);
  CHECK(parse(11, "nodes: 40.0").nodes == 40);
  CHECK(parse(1, "speed: 7.9").step_period() == Approx(0.4 / 7.9));  // just over 0.05 s
  CHECK(parse(1, "speed: 0.041").step_period() == Approx(0.4 / 0.041));
  CHECK(parse(2, "step_length: 2").step_length == 2);
  CHECK(parse(4, "cop_margin: 0").cop_margin == 0);
  CHECK(parse(4, "cop_margin: 0.099").cop_margin == 0.099);
  CHECK(parse(5, "swing_clearance: 0").swing_clearance == 0);
  CHECK(parse(5, "swing_clearance: 0.5").swing_clearance == 0.5);
  CHECK(parse(6, "clearance_window: 0.99").clearance_window == 0.99);
  CHECK(parse(6, "").clearance_window == 0.5);  // the default
  CHECK(parse(8, "normal_force_min: 0").normal_force_min == 0);
  CHECK(parse(8, "").normal_force_min == 0);
  CHECK(parse(12, "objective: zmp_margin").objective == biped::Objective::zmp_margin);
  CHECK(parse(12, "").objective == biped::Objective::torque_squared);
  CHECK(parse(kAppend, "double_support_fraction: 0.05").double_support_intervals() == 2);
  CHECK(parse(kAppend, "double_support_fraction: 0.5").double_support_intervals() == 20);
  CHECK(parse(kAppend, "double_support_fraction: 0").double_support_intervals() == 0);
  const biped::ProblemSpec free = parse(kAppend, "double_support_fraction: {min: 0.01, max: 0.5}");
  CHECK(free.double_support_min == 0.01);
  CHECK(free.double_support_max == 0.5);
  const biped::ProblemSpec paper =
      parse(kAppend, kPaper + "\nalpha_deg: 89.9\nzmp_reference: {shape: linear, single_support_travel: 0}\npaper_lower_body: false");
  CHECK(paper.paper.alpha == Approx(89.9 * std::numbers::pi / 180));
  CHECK(paper.paper.zmp_shape == biped::ZmpShape::linear);
  CHECK(paper.paper.zmp_single_support_travel == 0);
  CHECK(parse(kAppend, "...").speed == 0.7);  // a document's end marker is no second document
}
