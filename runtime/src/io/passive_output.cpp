#include "biped/io/passive_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <set>
#include <sstream>

#include "biped/io/gnuplot_figures.hpp"
#include "bipedgen/common/atomic_file.hpp"
#include "bipedgen/common/number_format.hpp"
#include "bipedgen/common/parameter_values.hpp"
#include "bipedgen/common/yaml_reader.hpp"

namespace biped::passive {
namespace {

constexpr double kDeg = 180 / std::numbers::pi;

class GuessReader : bipedgen::YamlReader {
 public:
  using YamlReader::YamlReader;
  [[nodiscard]] Section read(const YAML::Node& root) const {
    if (!root.IsMap()) fail("", root, "expected a mapping: the state just after heel strike by coordinate name (or a summary.json)");
    const bool nested = root["fixed_point"].IsDefined();
    const YAML::Node map = nested ? root["fixed_point"] : root;
    const std::string path = nested ? "fixed_point" : "";
    if (!map.IsMap()) fail(path, map, "expected a mapping of coordinate name: value");
    const std::vector<std::string> names = state_names();
    only_keys(map, std::set<std::string>(names.begin(), names.end()), path);
    State x = State::Zero();
    for (int i = 0; i < kState; ++i) {
      const std::string& name = names[static_cast<size_t>(i)];
      if (i == kDof - 1) {  // the constrained coordinate: optional, recomputed
        if (map[name].IsDefined()) (void)number(map, name, path);
        continue;
      }
      x(i) = number(map, name, path);
    }
    return Walker::reduce(x);
  }
};

std::vector<bipedgen::DeclaredParameter> declared() {
  std::vector<bipedgen::DeclaredParameter> out;
  out.reserve(bipedgen::compass_gait::kParameters);
  for (int i = 0; i < bipedgen::compass_gait::kParameters; ++i)
    out.push_back({bipedgen::compass_gait::kParameterNames[i], bipedgen::compass_gait::kParameterKinds[i]});
  return out;
}

class CompassParameterReader : bipedgen::YamlReader {
 public:
  using YamlReader::YamlReader;
  [[nodiscard]] Params read(const YAML::Node& root) const {
    const auto values = bipedgen::read_parameter_values(*this, root, declared(), "expected the compass gait's parameters");
    return bipedgen::compass_gait::make_params<double>([&](const char* name) { return values.at(name); });
  }
};

nlohmann::ordered_json eigen_pairs(const Gait& g) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const auto& e : g.eigenvalues) out.push_back({e.real(), e.imag()});
  return out;
}

// gnuplot's enhanced text reads _ as a subscript.
std::string gnuplot_text(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '_' ? std::string("\\_") : std::string(1, c);
  return out;
}

// The limit cycle in each leg's phase plane (angle, rate): a leg is the stance leg for one step and
// the swing leg for the next, so its cycle is the stance curve, the impact's jump (the swap), the
// swing curve and the jump back.
std::string limit_cycle_script(const Gait& g, const std::filesystem::path& stage) {
  {
    std::ofstream out(stage / "step.dat");
    for (const Sample& s : g.samples) {
      out << s.t;
      for (int i = 0; i < kState; ++i) out << ' ' << kDeg * s.x(i);
      out << '\n';
    }
  }
  {  // the jumps: the end of the stance curve to the start of the swing curve, and back
    std::ofstream out(stage / "jumps.dat");
    const State& a = g.step.before;
    const State& b = g.fixed_point;
    out << kDeg * a(0) << ' ' << kDeg * a(kDof) << '\n' << kDeg * b(1) << ' ' << kDeg * b(kDof + 1) << "\n\n\n";
    out << kDeg * a(1) << ' ' << kDeg * a(kDof + 1) << '\n' << kDeg * b(0) << ' ' << kDeg * b(kDof) << '\n';
  }
  const std::vector<std::string> n = state_names();
  std::string script;
  for (const char* format : {"svg", "png"}) {
    script += fmt::format(
        "set terminal {} size 720,520\nset output 'limit_cycle.{}'\nset grid\nset key outside bottom center horizontal\n"
        "set xlabel 'leg angle from the vertical (deg)'\nset ylabel 'leg rate (deg/s)'\n"
        "set title 'passive limit cycle: slope {:.3g} deg, period {:.4g} s, step {:.4g} m, {}'\n"
        "plot 'step.dat' using 2:4 with lines lw 2 title '{} (stance)', '' using 3:5 with lines lw 2 title '{} (swing)', "
        "'jumps.dat' index 0 using 1:2 with linespoints dt 2 lc rgb 'black' pt 7 title 'heel strike (impact and swap)', "
        "'' index 1 using 1:2 with linespoints dt 2 lc rgb 'black' pt 7 notitle\nunset output\n",
        std::string(format) == "png" ? "pngcairo" : "svg", format, g.slope_deg, g.step_period, g.step_length,
        g.stable ? "stable" : "unstable", gnuplot_text(n[0]), gnuplot_text(n[1]));
  }
  return script;
}

std::string sweep_script(const std::vector<SweepPoint>& points, const std::filesystem::path& stage) {
  {
    std::ofstream out(stage / "sweep.dat");
    for (const SweepPoint& p : points) {
      out << p.slope_deg;
      for (const auto& e : p.gait.eigenvalues) out << ' ' << std::abs(e);
      out << '\n';
    }
  }
  std::string plots;
  for (int i = 0; i < kSection; ++i)
    plots += fmt::format("{}'sweep.dat' using 1:{} with linespoints lw 2 pt 7 title '|eigenvalue {}|'", i == 0 ? "" : ", ", i + 2, i + 1);
  std::string script;
  for (const char* format : {"svg", "png"}) {
    script += fmt::format(
        "set terminal {} size 720,420\nset output 'sweep_eigenvalues.{}'\nset grid\nset key top left\n"
        "set xlabel 'slope (deg)'\nset ylabel 'modulus'\nset title 'stride map eigenvalues along the slope (biped passive --slope-sweep)'\n"
        "plot {}, 1 with lines dt 2 lc rgb 'red' title 'stability limit'\nunset output\n",
        std::string(format) == "png" ? "pngcairo" : "svg", format, plots);
  }
  return script;
}

// The files (all or none), then one figure; the paths written, in that order.
std::vector<std::string> write_with_figure(const std::filesystem::path& d, const std::vector<bipedgen::FileContent>& files,
                                           const std::string& figure,
                                           const std::function<std::string(const std::filesystem::path& stage)>& script) {
  bipedgen::write_files_atomically(files);
  std::vector<std::string> names;
  names.reserve(files.size() + 2);
  for (const auto& f : files) names.push_back(f.path.string());
  for (std::string& f : render_figures(d, {figure}, script)) names.push_back(std::move(f));
  return names;
}

}  // namespace

Section load_guess(const std::string& path) { return parse_guess(bipedgen::read_text_file(path, "guess file"), path); }

Section parse_guess(const std::string& text, const std::string& file) {
  return bipedgen::read_yaml(text, file, [&](const YAML::Node& root) { return GuessReader(file).read(root); });
}

Params load_compass_parameters(const std::string& path) {
  return parse_compass_parameters(bipedgen::read_text_file(path, "parameter file"), path);
}

Params parse_compass_parameters(const std::string& text, const std::string& file) {
  return bipedgen::read_yaml(text, file, [&](const YAML::Node& root) { return CompassParameterReader(file).read(root); });
}

nlohmann::ordered_json summary_json(const Gait& g) {
  const std::vector<std::string> names = state_names();
  nlohmann::ordered_json fp;
  for (int i = 0; i < kState; ++i) fp[names[static_cast<size_t>(i)]] = g.fixed_point(i);
  nlohmann::ordered_json j;
  j["robot"] = stance_view::Traits::robot;
  j["model"] = stance_view::Traits::name;
  j["slope_deg"] = g.slope_deg;
  j["section"] = "just after heel strike (impact and leg swap); angles from the vertical, positive towards +x (downhill)";
  j["fixed_point"] = fp;
  j["step_period"] = g.step_period;
  j["step_length"] = g.step_length;
  j["speed"] = g.speed;
  j["eigenvalues"] = eigen_pairs(g);
  j["eigenvalue_moduli"] = nlohmann::ordered_json::array();
  for (const auto& e : g.eigenvalues) j["eigenvalue_moduli"].push_back(std::abs(e));
  j["stable"] = g.stable;
  j["newton_iterations"] = g.iterations;
  j["newton_residual"] = g.residual;
  j["impulse"] = {g.step.impulse(0), g.step.impulse(1)};
  j["impulse_normal"] = g.step.impulse_normal;
  j["liftoff_speed"] = g.step.liftoff_speed;
  return j;
}

std::string gait_csv(const Gait& g) {
  std::ostringstream out;
  out << "t";
  for (const std::string& n : state_names()) out << ',' << n;
  out << '\n';
  for (const Sample& s : g.samples) {
    out << bipedgen::round_trip(s.t);
    for (int i = 0; i < kState; ++i) out << ',' << bipedgen::round_trip(s.x(i));
    out << '\n';
  }
  return out.str();
}

std::vector<std::string> write_gait(const Gait& g, const std::string& dir) {
  const std::filesystem::path d(dir);
  std::filesystem::create_directories(d);
  return write_with_figure(d, {{d / "summary.json", summary_json(g).dump(2) + "\n"}, {d / "gait.csv", gait_csv(g)}}, "limit_cycle",
                           [&](const std::filesystem::path& stage) { return limit_cycle_script(g, stage); });
}

std::string sweep_csv(const std::vector<SweepPoint>& points) {
  std::ostringstream out;
  out << "slope_deg";
  for (const std::string& n : state_names()) out << ',' << n;
  out << ",step_period,step_length,speed";
  for (int i = 0; i < kSection; ++i) out << ",eig" << i + 1 << "_re,eig" << i + 1 << "_im,eig" << i + 1 << "_abs";
  out << ",stable\n";
  for (const SweepPoint& p : points) {
    const Gait& g = p.gait;
    out << bipedgen::round_trip(p.slope_deg);
    for (int i = 0; i < kState; ++i) out << ',' << bipedgen::round_trip(g.fixed_point(i));
    out << ',' << bipedgen::round_trip(g.step_period) << ',' << bipedgen::round_trip(g.step_length) << ',' << bipedgen::round_trip(g.speed);
    for (const auto& e : g.eigenvalues)
      out << ',' << bipedgen::round_trip(e.real()) << ',' << bipedgen::round_trip(e.imag()) << ',' << bipedgen::round_trip(std::abs(e));
    out << ',' << (g.stable ? 1 : 0) << '\n';
  }
  return out.str();
}

nlohmann::ordered_json sweep_summary_json(const std::vector<SweepPoint>& points, const std::string& stopped) {
  nlohmann::ordered_json j;
  j["robot"] = stance_view::Traits::robot;
  j["slopes_deg"] = nlohmann::ordered_json::array();
  for (const SweepPoint& p : points) j["slopes_deg"].push_back(p.slope_deg);
  // where stability is lost (or gained) along the sweep: between two slopes
  nlohmann::ordered_json changes = nlohmann::ordered_json::array();
  for (size_t i = 1; i < points.size(); ++i)
    if (points[i].gait.stable != points[i - 1].gait.stable)
      changes.push_back({{"from_deg", points[i - 1].slope_deg}, {"to_deg", points[i].slope_deg}, {"stable_after", points[i].gait.stable}});
  j["stability_changes"] = changes;
  j["stopped"] = stopped.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(stopped);
  return j;
}

std::vector<std::string> write_sweep(const std::vector<SweepPoint>& points, const std::string& stopped, const std::string& dir) {
  const std::filesystem::path d(dir);
  std::filesystem::create_directories(d);
  return write_with_figure(
      d, {{d / "sweep.csv", sweep_csv(points)}, {d / "sweep_summary.json", sweep_summary_json(points, stopped).dump(2) + "\n"}},
      "sweep_eigenvalues", [&](const std::filesystem::path& stage) { return sweep_script(points, stage); });
}

}  // namespace biped::passive
