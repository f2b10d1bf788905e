// `biped passive` (docs/passive.md): the compass gait's passive walk.
//   - Garcia, Chatterjee, Ruina and Coleman, "The simplest walking model: stability, complexity,
//     and scaling", J. Biomech. Eng. 120 (1998): the compass gait in the limit of a heavy hip and
//     point feet carrying the legs' mass, on a slope of gamma = 0.009 rad. Its stable, long-period
//     gait, as we recall their table for this slope: theta* = 0.2003 rad, theta_dot* = -0.1998
//     (scaled time, sqrt(l/g)), with theta the stance leg's angle from the slope's normal, positive
//     backwards (bipedgen's angles are from the vertical, positive forwards: theta = gamma - th_st,
//     theta_dot = -th_st_dot). Printed to four digits; here to 1e-3, with m/mh = 1e-4 for their
//     limit (tests/data/simplest_walker_params.yaml). Their short-period gait (theta* ~ 0.1939) is
//     not checked: we do not trust our memory of its digits.
//   - bad input: exit 2, a message naming the file, key or option, and nothing written;
//   - two runs write byte-identical files.
// The independent route (Goswami et al.'s closed-form equations, scipy) is tests/passive_goswami.py.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "run_command.hpp"

namespace {

std::string passive(const std::string& args) { return std::string(BIPED_EXE) + " passive " + args; }

std::string data(const std::string& name) { return std::string(BIPEDGEN_TEST_DATA) + "/" + name; }

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string slope_deg(double rad) {
  std::ostringstream s;
  s.precision(17);
  s << rad * 180 / M_PI;
  return s.str();
}

}  // namespace

TEST_CASE("biped passive: the simplest walking model's stable gait at gamma = 0.009 (Garcia et al. 1998)", "[passive]") {
  const double gamma = 0.009;
  const auto out = test::fresh_dir("bipedgen_passive_garcia");
  const auto r = test::run_command(
      passive("--params " + data("simplest_walker_params.yaml") + " --slope " + slope_deg(gamma) + " --out " + out.string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json s = read_json(out / "summary.json");
  const double theta = gamma - s["fixed_point"]["th_st"].get<double>();
  const double theta_dot = -s["fixed_point"]["th_st_dot"].get<double>();
  WARN("simplest walker: theta* = " << theta << " theta_dot* = " << theta_dot << ", period " << s["step_period"] << ", eigenvalues "
                                    << s["eigenvalues"].dump());
  CHECK(theta == Approx(0.2003).margin(1e-3));
  CHECK(theta_dot == Approx(-0.1998).margin(1e-3));
  CHECK(s["stable"].get<bool>());
  // the heel strike's geometry: both feet on the slope, th_sw = 2 gamma - th_st, the step 2 l sin(theta)
  CHECK(s["fixed_point"]["th_sw"].get<double>() == Approx(2 * gamma - s["fixed_point"]["th_st"].get<double>()).margin(1e-12));
  CHECK(s["step_length"].get<double>() == Approx(2 * std::sin(theta)).margin(1e-9));
  std::filesystem::remove_all(out);
}

// Garcia et al. report the period-one gait losing its stability at gamma ~ 0.0151 rad (a period
// doubling follows), as we recall it; measured here (|eigenvalue| 0.9840 at 0.0150 rad, 1.0059 at
// 0.0151 rad, docs/passive.md): at about 0.01507 rad. The sweep 0.014, 0.015, 0.016 rad brackets it.
TEST_CASE("biped passive --slope-sweep: the simplest walker's gait loses stability near gamma = 0.0151 (Garcia et al. 1998)", "[passive]") {
  const auto out = test::fresh_dir("bipedgen_passive_garcia_sweep");
  const auto r = test::run_command(passive("--params " + data("simplest_walker_params.yaml") + " --slope-sweep " + slope_deg(0.0140) + ":" +
                                           slope_deg(0.0160) + ":" + slope_deg(0.0010) + " --out " + out.string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json s = read_json(out / "sweep_summary.json");
  REQUIRE(s["slopes_deg"].size() == 3);  // 0.014, 0.015, 0.016 rad
  REQUIRE(s["stability_changes"].size() == 1);
  CHECK(s["stability_changes"][0]["from_deg"].get<double>() == Approx(0.0150 * 180 / M_PI).epsilon(1e-9));
  CHECK_FALSE(s["stability_changes"][0]["stable_after"].get<bool>());
  std::filesystem::remove_all(out);
}

TEST_CASE("biped passive: a guess file (an earlier summary.json) gives the same gait, and its steps are the summary's", "[passive]") {
  const auto first = test::fresh_dir("bipedgen_passive_first"), second = test::fresh_dir("bipedgen_passive_second");
  REQUIRE(test::run_command(passive("--slope 3 --out " + first.string())).status == 0);
  const auto r = test::run_command(passive("--slope 3 --guess " + (first / "summary.json").string() + " --out " + second.string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json a = read_json(first / "summary.json"), b = read_json(second / "summary.json");
  for (const char* key : {"th_st", "th_sw", "th_st_dot", "th_sw_dot"})
    CHECK(b["fixed_point"][key].get<double>() == Approx(a["fixed_point"][key].get<double>()).margin(1e-9));
  // gait.csv: one step from the fixed point to the heel strike, 101 samples
  std::ifstream csv(first / "gait.csv");
  std::string header, line, last;
  std::getline(csv, header);
  CHECK(header == "t,th_st,th_sw,th_st_dot,th_sw_dot");
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    last = line;
  }
  CHECK(rows == 101);
  CHECK(std::stod(last.substr(0, last.find(','))) == Approx(a["step_period"].get<double>()).margin(1e-12));
  CHECK(std::filesystem::exists(first / "limit_cycle.svg"));
  std::filesystem::remove_all(first);
  std::filesystem::remove_all(second);
}

TEST_CASE("biped passive: two runs write byte-identical files", "[passive]") {
  const auto a = test::fresh_dir("bipedgen_passive_det_a"), b = test::fresh_dir("bipedgen_passive_det_b");
  for (const auto& d : {a, b}) REQUIRE(test::run_command(passive("--slope 2.5 --out " + d.string())).status == 0);
  for (const char* f : {"summary.json", "gait.csv", "limit_cycle.svg"}) {
    INFO(f);
    CHECK(read_file(a / f) == read_file(b / f));
    CHECK(!read_file(a / f).empty());
  }
  const auto c = test::fresh_dir("bipedgen_passive_det_c"), d = test::fresh_dir("bipedgen_passive_det_d");
  for (const auto& dir : {c, d}) REQUIRE(test::run_command(passive("--slope-sweep 3:5:1 --out " + dir.string())).status == 0);
  for (const char* f : {"sweep.csv", "sweep_summary.json"}) {
    INFO(f);
    CHECK(read_file(c / f) == read_file(d / f));
  }
  for (const auto& dir : {a, b, c, d}) std::filesystem::remove_all(dir);
}

TEST_CASE("biped passive --slope-sweep: continuation finds where Goswami et al.'s robot loses stability", "[passive]") {
  const auto out = test::fresh_dir("bipedgen_passive_sweep");
  const auto r = test::run_command(passive("--slope-sweep 3:5:0.5 --out " + out.string()));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const nlohmann::json s = read_json(out / "sweep_summary.json");
  REQUIRE(s["slopes_deg"].size() == 5);
  REQUIRE(s["stability_changes"].size() == 1);
  CHECK(s["stability_changes"][0]["from_deg"].get<double>() == Approx(4.0));
  CHECK(s["stability_changes"][0]["to_deg"].get<double>() == Approx(4.5));
  CHECK_FALSE(s["stability_changes"][0]["stable_after"].get<bool>());
  CHECK(r.err.find("stability lost between 4 and 4.5 deg") != std::string::npos);
  std::filesystem::remove_all(out);
}

TEST_CASE("biped passive: bad input exits 2, names the problem, and writes nothing", "[passive][cli]") {
  const auto out = test::fresh_dir("bipedgen_passive_bad");
  const auto dir = test::fresh_dir("bipedgen_passive_inputs");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "malformed.yaml") << "th_st: [1, 2\n";
  std::ofstream(dir / "word.yaml") << "th_st: -0.2\nth_st_dot: fast\nth_sw_dot: 0.3\n";
  std::ofstream(dir / "missing.yaml") << "fixed_point:\n  th_st: -0.2\n  th_st_dot: 1.0\n";
  std::ofstream(dir / "unknown.yaml") << "th_st: -0.2\nth_st_dot: 1.0\nth_sw_dot: 0.3\nth_hip: 0\n";
  std::ofstream(dir / "params.yaml") << "m: 5\nmh: 10\na: 0.5\nb: -0.5\ng: 9.81\n";
  struct Case {
    std::string args, expected;
  };
  const std::vector<Case> cases = {
      {"--slope 0", "no period-one gait at slope 0 deg"},
      {"--slope 40", "no period-one gait at slope 40 deg"},
      {"--slope -1", "--slope -1"},
      {"--slope 3 --guess " + (dir / "malformed.yaml").string(), "malformed.yaml"},
      {"--slope 3 --guess " + (dir / "word.yaml").string(), "th_st_dot"},
      {"--slope 3 --guess " + (dir / "missing.yaml").string(), "fixed_point.th_sw_dot"},
      {"--slope 3 --guess " + (dir / "unknown.yaml").string(), "th_hip"},
      {"--slope 3 --guess " + (dir / "absent.yaml").string(), "absent.yaml"},
      {"--slope 3 --params " + (dir / "params.yaml").string(), "'b'"},
      {"--robot paper_biped --slope 3", "--robot paper_biped"},
      {"--slope-sweep 1:2", "--slope-sweep 1:2"},
      {"--slope-sweep 1:x:0.5", "'x'"},
      {"--slope-sweep 3:1:0.5", "STEP goes away from TO"},
      {"--slope-sweep 0:2:0.5", "(0, 45)"},
      {"--slope-sweep 40:41:1", "no period-one gait at 40 deg"},
      {"--slope 3 --slope-sweep 1:2:0.5", "one of them"},
      {"", "one of them"},
  };
  for (const Case& c : cases) {
    const auto r = test::run_command(passive(c.args + " --out " + out.string()));
    INFO(c.args << "\n" << r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(c.expected) != std::string::npos);
    CHECK(!std::filesystem::exists(out));
    std::filesystem::remove_all(out);
  }
  std::filesystem::remove_all(dir);
}
