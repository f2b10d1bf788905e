#include "biped/simulation_output.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "biped/atomic_file.hpp"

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
  j["foot_slip_max"] = r.foot_slip_max;
  j["rolling_violation_max"] = r.rolling_violation_max;
  return j;
}

std::string csv(const SimulationResult& a, const SimulationResult& b) {
  std::ostringstream out;
  out << "time,cop_x,zmp_planned,torso,torso_planned,hip_height,normal_force,cop_x_torso_fixed,torso_torso_fixed\n";
  for (size_t i = 0; i < a.samples.size(); ++i) {
    const SimulationSample& s = a.samples[i];
    const bool has_b = i < b.samples.size();
    out << fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{}\n", s.t, s.cop_x, s.zmp_planned, s.torso,
                       s.torso_planned, s.hip_height, s.normal_force, has_b ? fmt::format("{:.17g}", b.samples[i].cop_x) : "nan",
                       has_b ? fmt::format("{:.17g}", b.samples[i].torso) : "nan");
  }
  return out.str();
}

}  // namespace

nlohmann::ordered_json simulation_summary(const SimulationResult& tracked, const SimulationResult& torso_fixed) {
  return {{"planned_torso", one(tracked)}, {"torso_fixed", one(torso_fixed)}};
}

std::vector<std::string> write_simulation(const Walk& walk, const SimulationResult& tracked, const SimulationResult& fixed,
                                          const std::string& directory) {
  namespace fsys = std::filesystem;
  fsys::create_directories(directory);
  const fsys::path out(directory);
  std::vector<FileContent> files = {{out / "simulation.csv", csv(tracked, fixed)},
                                    {out / "simulation_summary.json", simulation_summary(tracked, fixed).dump(2) + "\n"}};
  write_files_atomically(files);
  std::vector<std::string> written = {files[0].path.string(), files[1].path.string()};
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    std::cerr << "biped: gnuplot not found: figures skipped\n";
    return written;
  }
  const fsys::path stage = out / (".simplots.tmp" + std::to_string(::getpid()));
  fsys::remove_all(stage);
  fsys::create_directories(stage);
  {
    std::ofstream d(stage / "cop.dat");
    const GaitSpec& g = walk.gait;
    for (size_t i = 0; i < tracked.samples.size(); i += 10) {
      const SimulationSample& s = tracked.samples[i];
      const size_t k = std::min(walk.samples.size() - 1, static_cast<size_t>(s.t / g.sample_period));
      const WalkSample& w = walk.samples[k];
      const double back = w.phase == Phase::double_support ? w.stance_x - g.step_length - g.sole_length / 2 : w.stance_x - g.sole_length / 2;
      d << fmt::format("{} {} {} {} {} {}\n", s.t, 100 * s.cop_x, 100 * s.zmp_planned, 100 * back, 100 * (w.stance_x + g.sole_length / 2),
                       i < fixed.samples.size() ? fmt::format("{}", 100 * fixed.samples[i].cop_x) : "NaN");
    }
    // torso, then each leg from the hip down to its sole: one file each, for the colours
    std::ofstream torso(stage / "torso.dat"), left(stage / "left.dat"), right(stage / "right.dat");
    for (const StickFrame& f : tracked.stick_frames) {
      const auto pt = [&](size_t i) { return fmt::format("{} {}\n", 100 * f.points[i][0], 100 * f.points[i][1]); };
      torso << pt(0) << pt(1) << "\n";
      left << pt(1) << pt(2) << pt(3) << pt(4) << "\n";
      right << pt(1) << pt(5) << pt(6) << pt(7) << "\n";
    }
  }
  std::ofstream(stage / "sim.gp") << "set grid\nset key outside right\n"
                                     "do for [fmt in 'svg pngcairo'] {\n"
                                     "  ext = fmt eq 'svg' ? 'svg' : 'png'\n"
                                     "  if (fmt eq 'svg') { set terminal svg size 900,600 dynamic } else { set terminal pngcairo size 900,600 }\n"
                                     "  set output 'simulation_cop.'.ext\n  set title 'MuJoCo replay: centre of pressure against the planned ZMP'\n"
                                     "  set xlabel 't (s)'\n  set ylabel 'x (cm)'\n"
                                     "  plot 'cop.dat' u 1:4:5 w filledcurves fc rgb '#d8f0d8' t 'support polygon', '' u 1:3 w l lw 2 t 'planned ZMP',"
                                     " '' u 1:2 w l t 'simulated COP', '' u 1:6 w l dt 2 t 'COP, torso held fixed'\n"
                                     "  set output 'simulation_sticks.'.ext\n  set title 'MuJoCo replay, every 0.2 s (left leg blue, right red)'\n  set xlabel 'x (cm)'\n"
                                     "  set ylabel 'z (cm)'\n  set size ratio -1\n  plot 'torso.dat' w l lc rgb '#404040' notitle, 'left.dat' w l lc rgb '#3050a0' notitle, 'right.dat' w l lc rgb '#a03030' notitle\n  set size noratio\n}\n";
  if (std::system(("cd '" + stage.string() + "' && gnuplot sim.gp > gnuplot.log 2>&1").c_str()) != 0) {
    std::ifstream log(stage / "gnuplot.log");
    std::string first;
    std::getline(log, first);
    fsys::remove_all(stage);
    throw std::runtime_error("gnuplot failed: " + first);
  }
  for (const char* name : {"simulation_cop", "simulation_sticks"})
    for (const char* ext : {".svg", ".png"}) {
      const std::string f = std::string(name) + ext;
      fsys::rename(stage / f, out / f);
      written.push_back((out / f).string());
    }
  fsys::remove_all(stage);
  return written;
}

}  // namespace biped
