// The checker itself: correct formulas must all match, deliberately corrupted
// ones must be flagged, and the correction it proposes must undo the damage.
#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "bipedgen/model_file.hpp"
#include "bipedgen/paper_check.hpp"
#include "bipedgen/printed_formulas.hpp"

using namespace bipedgen;

namespace {
const RobotDescription& robot() {
  static const RobotDescription r = load_robot(BIPEDGEN_MODEL);
  return r;
}

PrintedPaper corrected() { return load_printed_formulas(std::string(BIPEDGEN_TEST_DATA) + "/printed_corrected.yaml", robot()); }

const CheckResult& result(const std::vector<CheckResult>& checks, const std::string& id) {
  auto it = std::find_if(checks.begin(), checks.end(), [&](const CheckResult& c) { return c.id == id; });
  REQUIRE(it != checks.end());
  return *it;
}

bool has_note(const CheckResult& r, const std::string& text) {
  return std::any_of(r.notes.begin(), r.notes.end(), [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

PrintedCoefficient& coefficient(PrintedPaper& p, const std::string& id) {
  for (PrintedGroup& g : p.groups)
    for (PrintedCoefficient& c : g.coefficients)
      if (c.id == id) return c;
  throw std::out_of_range(id);
}

PrintedFormula& formula(PrintedPaper& p, const std::string& id) {
  for (PrintedGroup& g : p.groups)
    for (PrintedFormula& f : g.formulas)
      if (f.id == id) return f;
  throw std::out_of_range(id);
}

GiNaC::ex parameter(const std::string& name) { return robot().parameter(name).symbol; }
}  // namespace

TEST_CASE("every id of the verify contract is checked, and the exact and numeric verdicts agree", "[verify]") {
  const auto checks = check_paper(robot(), load_printed_formulas(BIPEDGEN_PRINTED, robot()));
  std::set<std::string> ids;
  for (const CheckResult& c : checks) {
    ids.insert(c.id);
    INFO(c.id);
    CHECK(c.numeric_agrees);
    CHECK(c.match == (c.difference.find_first_not_of("0[], ") == std::string::npos));
  }
  for (const char* id : {"A1", "A2", "A3",   "A4",   "A5",   "A6",   "A7", "A8", "A9", "B1",     "B2",     "B3",     "B4",  "B5",
                         "B6", "B7", "eq13", "eq15", "eq16", "eq17", "H",  "C",  "G",  "Hswing", "Cswing", "Gswing", "eq20"}) {
    CHECK(ids.count(id) == 1);
  }
}

TEST_CASE("hand-corrected formulas all match", "[verify]") {
  for (const CheckResult& c : check_paper(robot(), corrected())) {
    INFO(c.id << ": " << c.difference);
    CHECK(c.match);
    CHECK(c.numeric_agrees);
  }
}

TEST_CASE("a coefficient with one flipped sign is flagged and the sign found", "[verify]") {
  PrintedPaper p = corrected();
  PrintedCoefficient& a3 = coefficient(p, "A3");
  a3.definition = a3.definition - 2 * parameter("m") * GiNaC::pow(parameter("l2"), 2);  // + m l2^2 -> - m l2^2
  const auto checks = check_paper(robot(), p);
  const CheckResult& r = result(checks, "A3");
  CHECK_FALSE(r.match);
  CHECK(r.numeric_agrees);
  CHECK(has_note(r, "wrong sign"));
  CHECK(has_note(r, "(difference with the correction: 0)"));
  CHECK(result(checks, "A4").match);  // and nothing else is blamed
}

TEST_CASE("a misprinted symbol is found by name", "[verify]") {
  PrintedPaper p = corrected();
  PrintedCoefficient& a8 = coefficient(p, "A8");
  const GiNaC::symbol B3("B3");  // b3 printed as B3, as the paper prints L1 for l1
  a8.definition = a8.definition.subs(parameter("b3") == B3);
  p.groups[0].unknown_symbols.emplace_back("B3");
  p.groups[0].table["B3"] = B3;
  const CheckResult r = result(check_paper(robot(), p), "A8");
  CHECK_FALSE(r.match);
  CHECK(has_note(r, "misprinted symbol: B3 should be b3"));
}

TEST_CASE("a coefficient missing a division by R is flagged with its correction", "[verify]") {
  PrintedPaper p = corrected();
  PrintedCoefficient& b6 = coefficient(p, "B6");
  b6.definition = b6.definition.subs(parameter("R") == 1);  // drop the 1/R factors
  const CheckResult r = result(check_paper(robot(), p), "B6");
  CHECK_FALSE(r.match);
  CHECK_FALSE(r.notes.empty());
}

TEST_CASE("a matrix entry with the wrong angle is flagged", "[verify]") {
  PrintedPaper p = corrected();
  PrintedFormula& h = formula(p, "Hswing");
  const GiNaC::symbol& th2 = robot().coordinate("th2R").q;
  h.value(0, 1) = h.value(0, 1).subs(GiNaC::cos(th2) == GiNaC::sin(th2));
  const auto checks = check_paper(robot(), p);
  CHECK_FALSE(result(checks, "Hswing").match);
  CHECK(result(checks, "Hswing").numeric_agrees);
  CHECK(result(checks, "Gswing").match);
}

TEST_CASE("a potential with a term dropped is flagged and the missing term named", "[verify]") {
  PrintedPaper p = corrected();
  PrintedFormula& P = formula(p, "eq15");
  const GiNaC::ex m = parameter("m");
  P.value(0, 0) = GiNaC::expand(P.value(0, 0)).subs(m == 0);  // the hip mass forgotten, as in the paper
  const CheckResult r = result(check_paper(robot(), p), "eq15");
  CHECK_FALSE(r.match);
  CHECK(has_note(r, "missing term"));
}

TEST_CASE("a ZMP formula with the sign of its moment flipped is flagged", "[verify]") {
  PrintedPaper p = corrected();
  PrintedFormula& z = formula(p, "eq20");
  z.per_body[2].second = "I_i*w_dot";  // M_i = +I w' instead of -I w'
  const CheckResult r = result(check_paper(robot(), p), "eq20");
  CHECK_FALSE(r.match);
  CHECK(r.numeric_agrees);
}

TEST_CASE("the verdicts on the paper as printed are stable from run to run", "[verify]") {
  const auto a = check_paper(robot(), load_printed_formulas(BIPEDGEN_PRINTED, robot()));
  const auto b = check_paper(robot(), load_printed_formulas(BIPEDGEN_PRINTED, robot()));
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].difference == b[i].difference);
    CHECK(a[i].notes == b[i].notes);
  }
}

TEST_CASE("a printed C is judged as a matrix: the Christoffel form and H' - 2C skew, or which entries are not", "[verify]") {
  std::ifstream in(std::string(BIPEDGEN_TEST_DATA) + "/printed_corrected.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  // the paper's swing C: right as C q', but its second row moves -B5 th2' sin(th2) d1' between the columns
  const std::vector<CheckResult> paper = check_paper(robot(), parse_printed_formulas(yaml, "corrected.yaml", robot()));
  CHECK(result(paper, "Cswing").match);
  CHECK(has_note(result(paper, "Cswing"), "not the Christoffel form (entries (2,1), (2,2) differ)"));
  CHECK(has_note(result(paper, "Cswing"), "is not skew-symmetric (entries (1,2), (2,2))"));
  // the Christoffel symbols of the printed H (worked by hand): C21 = -(B4/R) d1' sin(beta + th1 - th2), C22 = 0
  const std::string row2 = "          - [-(B4/R)*d1_dot*sin(beta+theta1-theta2) - B5*theta2_dot*sin(theta2), B5*d1_dot*sin(theta2)]";
  const size_t at = yaml.find(row2);
  REQUIRE(at != std::string::npos);
  yaml.replace(at, row2.size(), "          - [-(B4/R)*d1_dot*sin(beta+theta1-theta2), 0]");
  const std::vector<CheckResult> christoffel = check_paper(robot(), parse_printed_formulas(yaml, "christoffel.yaml", robot()));
  CHECK(result(christoffel, "Cswing").match);
  CHECK(has_note(result(christoffel, "Cswing"), "the Christoffel form; H' - 2C is skew-symmetric"));
}

TEST_CASE("an unknown name in the printed formulas is a transcription error unless the group declares it", "[verify]") {
  std::ifstream in(BIPEDGEN_PRINTED);
  std::stringstream text;
  text << in.rdbuf();
  const std::string yaml = text.str();
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = yaml;
    const size_t at = t.find(from);
    REQUIRE(at != std::string::npos);
    return t.replace(at, from.size(), to);
  };
  CHECK_NOTHROW(parse_printed_formulas(yaml, "printed.yaml", robot()));  // L1 is declared: the paper prints it
  CHECK_THROWS_WITH(parse_printed_formulas(replaced("A4: m3*b3^2 + I3", "A4: m4*b3^2 + I3"), "printed.yaml", robot()),
                    Catch::Contains("groups.stance_torso.coefficients.A4") && Catch::Contains("'m4'") && Catch::Contains("transcription"));
  CHECK_THROWS_WITH(parse_printed_formulas(replaced("    paper_only_symbols: [L1]", ""), "printed.yaml", robot()), Catch::Contains("'L1'"));
}
