#include "biped/io/simulation_output.hpp"
#include "biped/planning/support_polygon.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "biped/io/gnuplot_figures.hpp"
#include "bipedgen/common/atomic_file.hpp"
#include "bipedgen/common/number_format.hpp"

namespace biped {
namespace {

nlohmann::ordered_json one(const SimulationResult& r) {
  nlohmann::ordered_json j;
  j["fell"] = r.fell;
  if (r.fell) j["fell_at"] = r.fell_at;
  j["steps_completed"] = r.steps_completed;
  j["cop_error_rms"] = r.cop_error_rms;
  j["cop_error_max"] = r.cop_error_max;
  j["cop_margin_min"] = r.cop_margin_min;
  j["planned_zmp_margin_min"] = r.planned_zmp_margin_min;
  if (r.planned_zmp_outside_at >= 0) j["planned_zmp_outside_at"] = r.planned_zmp_outside_at;
  j["foot_slip_max"] = r.foot_slip_max;
  j["rolling_violation_max"] = r.rolling_violation_max;
  j["sole_tilt_max"] = r.sole_tilt_max;
  return j;
}

std::string csv(const SimulationResult& a, const SimulationResult& b) {
  std::ostringstream out;
  out << "time,cop_x,zmp_planned,torso,torso_planned,hip_height,normal_force,cop_x_torso_fixed,zmp_planned_torso_fixed,torso_torso_fixed\n";
  for (size_t i = 0; i < a.samples.size(); ++i) {
    const SimulationSample& s = a.samples[i];
    const bool has_b = i < b.samples.size();
    const auto other = [&](double SimulationSample::*field) { return has_b ? bipedgen::round_trip(b.samples[i].*field) : "nan"; };
    for (const double v : {s.t, s.cop_x, s.zmp_planned, s.torso, s.torso_planned, s.hip_height, s.normal_force})
      out << bipedgen::round_trip(v) << ',';
    out << other(&SimulationSample::cop_x) << ',' << other(&SimulationSample::zmp_planned) << ',' << other(&SimulationSample::torso)
        << '\n';
  }
  return out.str();
}

// cop.dat: t, COP, planned ZMP, support polygon (back, front), and for the ablation COP and its motion's ZMP (cm)
void write_cop_data(const Walk& walk, const SimulationResult& tracked, const SimulationResult& fixed, const std::filesystem::path& stage) {
  std::ofstream d(stage / "cop.dat");
  const GaitSpec& g = walk.gait;
  const auto polygon = [&](double t) {
    const WalkSample& w = walk.samples[std::min(walk.samples.size() - 1, static_cast<size_t>(t / g.sample_period))];
    return support_polygon(g, w.stance_x, w.phase == Phase::double_support);
  };
  const size_t n = std::max(tracked.samples.size(), fixed.samples.size());
  for (size_t i = 0; i < n; i += 4) {
    const auto cm = [&](const SimulationResult& r, double SimulationSample::*field) {
      return i < r.samples.size() ? fmt::format("{}", 100 * (r.samples[i].*field)) : std::string("NaN");
    };
    const double t = i < tracked.samples.size() ? tracked.samples[i].t : fixed.samples[i].t;
    const auto [back, front] = polygon(t);
    d << fmt::format("{} {} {} {} {} {} {}\n", t, cm(tracked, &SimulationSample::cop_x), cm(tracked, &SimulationSample::zmp_planned),
                     100 * back, 100 * front, cm(fixed, &SimulationSample::cop_x), cm(fixed, &SimulationSample::zmp_planned));
  }
}

// torso, then each leg from the hip down to its sole: one file each, for the colours
void write_stick_data(const SimulationResult& tracked, const std::filesystem::path& stage) {
  std::ofstream torso(stage / "torso.dat"), left(stage / "left.dat"), right(stage / "right.dat");
  for (const StickFrame& f : tracked.stick_frames) {
    const auto pt = [&](size_t i) { return fmt::format("{} {}\n", 100 * f.points[i][0], 100 * f.points[i][1]); };
    torso << pt(0) << pt(1) << "\n";
    left << pt(1) << pt(2) << pt(3) << pt(4) << "\n";
    right << pt(1) << pt(5) << pt(6) << pt(7) << "\n";
  }
}

constexpr std::array<const char*, 3> kSimulationFigures = {"simulation_cop", "simulation_ablation", "simulation_sticks"};

const char* const kSimulationPlots =
    "set grid\nset key outside right\n"
    "do for [fmt in 'svg pngcairo'] {\n"
    "  ext = fmt eq 'svg' ? 'svg' : 'png'\n"
    "  if (fmt eq 'svg') { set terminal svg size 900,600 dynamic } else { set terminal pngcairo size 900,600 }\n"
    "  set output 'simulation_cop.'.ext\n  set title 'MuJoCo replay: centre of pressure against the planned ZMP'\n"
    "  set xlabel 't (s)'\n  set ylabel 'x (cm)'\n"
    "  plot 'cop.dat' u 1:4:5 w filledcurves fc rgb '#d8f0d8' t 'support polygon', '' u 1:3 w l lw 2 t 'planned ZMP',"
    " '' u 1:2 w l t 'simulated COP'\n"
    "  set output 'simulation_ablation.'.ext\n  set title 'Ablation: the torso held at its start angle (first second)'\n"
    "  set xrange [0:1]\n"
    "  plot 'cop.dat' u 1:4:5 w filledcurves fc rgb '#d8f0d8' t 'support polygon', '' u 1:3 w l lw 2 t 'planned ZMP (torso balancing)',"
    " '' u 1:2 w l t 'COP (torso balancing)', '' u 1:7 w l lw 2 dt 2 t 'ZMP of the motion, torso fixed', '' u 1:6 w l t 'COP, torso "
    "fixed'\n"
    "  set xrange [*:*]\n"
    "  set output 'simulation_sticks.'.ext\n  set title 'MuJoCo replay, every 0.2 s (left leg blue, right red)'\n  set xlabel 'x (cm)'\n"
    "  set ylabel 'z (cm)'\n  set size ratio -1\n"
    "  plot 'torso.dat' w l lc rgb '#404040' notitle, 'left.dat' w l lc rgb '#3050a0' notitle, 'right.dat' w l lc rgb '#a03030' notitle\n"
    "  set size noratio\n}\n";

}  // namespace

nlohmann::ordered_json simulation_summary(const SimulationResult& tracked, const SimulationResult& torso_fixed) {
  return {{"planned_torso", one(tracked)}, {"torso_fixed", one(torso_fixed)}};
}

std::vector<std::string> write_simulation(const Walk& walk, const SimulationResult& tracked, const SimulationResult& fixed,
                                          const std::string& directory) {
  namespace fsys = std::filesystem;
  fsys::create_directories(directory);
  const fsys::path out(directory);
  std::vector<bipedgen::FileContent> files = {{out / "simulation.csv", csv(tracked, fixed)},
                                              {out / "simulation_summary.json", simulation_summary(tracked, fixed).dump(2) + "\n"}};
  bipedgen::write_files_atomically(files);
  std::vector<std::string> written = {files[0].path.string(), files[1].path.string()};
  const std::vector<std::string> figures =
      render_figures(out, {kSimulationFigures.begin(), kSimulationFigures.end()}, [&](const fsys::path& stage) {
        write_cop_data(walk, tracked, fixed, stage);
        write_stick_data(tracked, stage);
        return std::string(kSimulationPlots);
      });
  written.insert(written.end(), figures.begin(), figures.end());
  return written;
}

}  // namespace biped
