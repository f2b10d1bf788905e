#include "biped/io/gait_plots.hpp"
#include "biped/planning/support_polygon.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include "biped/io/gnuplot_figures.hpp"
#include "biped/io/stick_figure.hpp"

namespace biped {
namespace {

constexpr double kDeg = 180 / std::numbers::pi;
constexpr std::array<const char*, 6> kFigures = {"joints", "swing_path", "torso", "zmp", "torques", "stick_figures"};

std::string data_files(const Walk& w, const std::filesystem::path& dir) {
  const GaitSpec& g = w.gait;
  {  // one step: joints, swing sole, torques
    std::ofstream out(dir / "step.dat");
    for (const WalkSample& s : w.samples) {
      if (s.step != 0) break;
      out << fmt::format("{} {} {} {} {} {} {} {}", s.t, 100 * s.q(d1L), 100 * s.q(d1R), kDeg * s.q(th2L), kDeg * s.q(th2R),
                         kDeg * s.q(th3), 100 * s.swing_x, 100 * s.swing_y);
      for (int j = 0; j < 5; ++j)
        out << ' ' << s.tau_decoupled(j) << ' ' << (std::isfinite(s.tau_coupled(j)) ? fmt::format("{}", s.tau_coupled(j)) : "NaN");
      out << '\n';
    }
  }
  {  // the walk: ZMP and the support polygon
    std::ofstream out(dir / "walk.dat");
    for (const WalkSample& s : w.samples) {
      const SupportPolygon polygon = support_polygon(g, s.stance_x, s.phase == Phase::double_support);
      out << fmt::format("{} {} {} {} {}\n", s.t, 100 * s.x_zmp, 100 * s.zmp_reference, 100 * polygon.back, 100 * polygon.front);
    }
  }
  {  // torso: periodic solution and the paper's marching
    std::ofstream out(dir / "torso.dat");
    for (size_t i = 0; i < w.torso.theta.size(); ++i)
      out << static_cast<double>(i) * g.sample_period << ' ' << kDeg * w.torso.theta[i] << '\n';
    for (const TorsoMarch& m : w.marches) {
      out << "\n\n";
      for (size_t i = 0; i < m.trajectory.theta.size(); ++i)
        out << static_cast<double>(i) * g.sample_period << ' ' << kDeg * m.trajectory.theta[i] << '\n';
    }
  }
  {  // stick figures every 0.1 s: segments separated by blank lines
    std::ofstream out(dir / "sticks.dat");
    const int every = std::max(1, static_cast<int>(std::lround(0.1 / g.sample_period)));
    for (size_t i = 0; i < w.samples.size(); i += static_cast<size_t>(every)) {
      const WalkSample& s = w.samples[i];
      out << stick_figure(w.full, s.step % 2 == 1 ? swap_legs(s.q) : s.q, s.stance_x, g.sole_length);
    }
  }
  const double Tds = g.double_support_time();
  return fmt::format(
      "set grid\nset key outside right\nset style rect fc rgb '#e8e8f8' fs solid noborder\n"
      "set object 1 rect from 0, graph 0 to {0}, graph 1 behind\n"
      "set label 1 'D.S.' at {1}, graph 0.95 center\nset label 2 'S.S.' at {2}, graph 0.95 center\n"
      "do for [fmt in 'svg pngcairo'] {{\n"
      "  ext = fmt eq 'svg' ? 'svg' : 'png'\n  unset xlabel\n  set title ''\n"
      "  set object 1 rect from 0, graph 0 to {0}, graph 1 behind\n"
      "  set label 1 'D.S.' at {1}, graph 0.95 center\n  set label 2 'S.S.' at {2}, graph 0.95 center\n"
      "  if (fmt eq 'svg') {{ set terminal svg size 900,600 dynamic }} else {{ set terminal pngcairo size 900,600 }}\n"
      "  set output 'joints.'.ext\n  set multiplot layout 2,1 title 'Joint variables over one step (cf. the paper, Fig. 5)'\n"
      "  set ylabel 'rack travel (cm)'\n  plot 'step.dat' u 1:2 w l lw 2 t 'd1L (stance)', '' u 1:3 w l lw 2 t 'd1R (rear / swing)'\n"
      "  set xlabel 't (s)'\n  set ylabel 'angle (deg)'\n"
      "  plot 'step.dat' u 1:4 w l lw 2 t 'th2L', '' u 1:5 w l lw 2 t 'th2R', '' u 1:6 w l lw 2 t 'th3 (torso)'\n"
      "  unset multiplot\n  unset xlabel\n"
      "  set output 'torques.'.ext\n  set multiplot layout 5,1 title 'Joint forces and torques over one step: decoupled (paper) and "
      "coupled (full\\_ss)'\n"
      "  do for [j=0:4] {{\n    set ylabel word('F1L T2L T3 F1R T2R', j+1)\n"
      "    plot 'step.dat' u 1:(column(9+2*j)) w l lw 2 t 'decoupled / kappa-blend', '' u 1:(column(10+2*j)) w l lw 1 dt 2 t 'coupled "
      "full\\_ss'\n  }}\n"
      "  unset multiplot\n"
      "  unset object 1\n  unset label 1\n  unset label 2\n"
      "  set output 'swing_path.'.ext\n  set title 'Swing sole path Y0R against X0R (cf. Fig. 6)'\n  set xlabel 'X (cm)'\n  set ylabel 'Y "
      "(cm)'\n"
      "  set size ratio -1\n  plot 'step.dat' u 7:8 every ::{3} w l lw 2 t 'swing sole centre'\n  set size noratio\n"
      "  set output 'torso.'.ext\n  set title 'Torso angle over one step: the paper''s marching from three starts, and the periodic "
      "solution (cf. Fig. 9)'\n"
      "  set xlabel 't (s)'\n  set ylabel 'theta3 (deg)'\n  set yrange [-30:30]\n"
      "  plot 'torso.dat' index 0 w l lw 3 t 'periodic (Newton)', '' index 1 w l t 'march from {4} deg', '' index 2 w l t 'march from {5} "
      "deg', '' index 3 w l t 'march from {6} deg'\n"
      "  set yrange [*:*]\n"
      "  set output 'zmp.'.ext\n  set title 'ZMP and the support polygon'\n  set ylabel 'x (cm)'\n"
      "  plot 'walk.dat' u 1:4:5 w filledcurves fc rgb '#d8f0d8' t 'support polygon', '' u 1:2 w l lw 2 t 'ZMP (planned torso)', '' u 1:3 "
      "w l dt 2 t 'reference'\n"
      "  set output 'stick_figures.'.ext\n  set title 'The walk, every 0.1 s'\n  set xlabel 'x (cm)'\n  set ylabel 'y (cm)'\n  set size "
      "ratio -1\n"
      "  plot 'sticks.dat' w l lc rgb '#3050a0' notitle\n  set size noratio\n  set title ''\n"
      "}}\n",
      Tds, Tds / 2, (Tds + g.step_period) / 2, static_cast<int>(std::lround(Tds / g.sample_period)), kMarchStartDegrees[0],
      kMarchStartDegrees[1], kMarchStartDegrees[2]);
}

}  // namespace

std::vector<std::string> render_plots(const Walk& w, const std::string& directory) {
  return render_figures(directory, {kFigures.begin(), kFigures.end()},
                        [&](const std::filesystem::path& stage) { return data_files(w, stage); });
}

}  // namespace biped
