#include "biped/io/optimised_gait_plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <numbers>

#include "biped/io/gnuplot_figures.hpp"
#include "biped/io/stick_figure.hpp"
#include "biped/optimize/step_objective.hpp"

namespace biped {
namespace {

constexpr double kDeg = 180 / std::numbers::pi;
constexpr std::array<const char*, 6> kFigures = {"joints", "swing_path", "torso", "zmp", "torques", "stick_figures"};
constexpr int kSticksPerStep = 8;

void write_nodes(const OptimisedGait& g, const std::filesystem::path& file) {
  std::ofstream out(file);
  for (size_t k = 0; k < g.nodes.size(); ++k) {
    const Q& q = g.nodes[k].q;
    out << fmt::format("{} {} {} {} {} {} {} {} {}", g.time[k], 100 * q(d1L), 100 * q(d1R), kDeg * q(th2L), kDeg * q(th2R), kDeg * q(th3),
                       100 * g.swing_sole[k](0), 100 * g.swing_sole[k](1), 100 * g.cop[k]);
    for (int j = 0; j < 5; ++j) out << ' ' << g.tau[k](j);
    out << '\n';
  }
}

// Two steps: this one from the stance sole at 0, the next with the legs swapped one step on.
void write_sticks(const OptimisedGait& g, const FullConstants& k, const std::filesystem::path& file) {
  std::ofstream out(file);
  const ProblemSpec& p = g.problem;
  const size_t every = std::max<size_t>(1, (g.nodes.size() - 1) / kSticksPerStep);
  for (int step = 0; step < 2; ++step)
    for (size_t n = 0; n + 1 < g.nodes.size(); n += every) out << stick_figure(k, g.nodes[n].q, step * p.step_length, p.sole_length);
  out << stick_figure(k, g.nodes.back().q, p.step_length, p.sole_length);
}

// gnuplot's enhanced text reads _ as a subscript.
std::string gnuplot_text(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '_' ? std::string("\\_") : std::string(1, c);
  return out;
}

std::string script(const OptimisedGait& g) {
  const ProblemSpec& p = g.problem;
  const double edge = 100 * p.sole_length / 2, margin = 100 * (p.sole_length / 2 - p.cop_margin);
  std::string torques;
  for (int j = 0; j < 5; ++j) {
    const double limit = p.torque_limit[static_cast<size_t>(j)];
    torques += fmt::format(
        "    set ylabel '{0}'\n    set yrange [-1.2*{2}:1.2*{2}]\n    set ytics {2}\n    plot 'nodes.dat' u 1:{1} w lp lw 2 pt 7 ps 0.5 t "
        "'optimised', {2} w l dt 2 lc rgb 'red' t 'limit', "
        "-{2} w l dt 2 lc rgb 'red' notitle\n",
        std::array{"F1L (N)", "T2L (N m)", "T3 (N m)", "F1R (N)", "T2R (N m)"}[static_cast<size_t>(j)], 10 + j, limit);
  }
  return fmt::format(
      "set grid\nset key outside right\n"
      "do for [fmt in 'svg pngcairo'] {{\n"
      "  ext = fmt eq 'svg' ? 'svg' : 'png'\n  unset xlabel\n  set title ''\n"
      "  if (fmt eq 'svg') {{ set terminal svg size 900,600 dynamic }} else {{ set terminal pngcairo size 900,600 }}\n"
      "  set output 'joints.'.ext\n  set multiplot layout 2,1 title 'Joint variables over the optimised step ({0:.2f} m/s, {1})'\n"
      "  set ylabel 'rack travel (cm)'\n  plot 'nodes.dat' u 1:2 w lp lw 2 pt 7 ps 0.5 t 'd1L (stance)', '' u 1:3 w lp lw 2 pt 7 ps 0.5 "
      "t 'd1R (swing)'\n"
      "  set xlabel 't (s)'\n  set ylabel 'angle (deg)'\n"
      "  plot 'nodes.dat' u 1:4 w lp lw 2 pt 7 ps 0.5 t 'th2L', '' u 1:5 w lp lw 2 pt 7 ps 0.5 t 'th2R', '' u 1:6 w lp lw 2 pt 7 ps 0.5 "
      "t 'th3 (torso)'\n"
      "  unset multiplot\n  unset xlabel\n"
      "  set output 'torques.'.ext\n  set multiplot layout 5,1 title 'Joint forces and torques (full\\_ss inverse dynamics) and their "
      "limits'\n{2}"
      "  unset multiplot\n  set yrange [*:*]\n  set ytics autofreq\n"
      "  set output 'swing_path.'.ext\n  set title 'Swing sole path (lands at {3:.2f} m at rest)'\n  set xlabel 'X (cm)'\n"
      "  set ylabel 'Y (cm)'\n  set size ratio -1\n  plot 'nodes.dat' u 7:8 w lp lw 2 pt 7 ps 0.5 t 'swing sole centre'\n"
      "  set size noratio\n"
      "  set output 'torso.'.ext\n  set title 'Torso angle over the optimised step'\n  set xlabel 't (s)'\n"
      "  set ylabel 'theta3 (deg)'\n  plot 'nodes.dat' u 1:6 w lp lw 3 pt 7 ps 0.5 t 'th3'\n"
      "  set output 'zmp.'.ext\n  set title 'Centre of pressure on the stance sole'\n  set ylabel 'x (cm)'\n  set yrange "
      "[-1.25*{4}:1.25*{4}]\n"
      "  plot {4} w l lc rgb 'black' t 'sole edges', -{4} w l lc rgb 'black' notitle, {5} w l dt 2 lc rgb '#208020' "
      "t 'cop\\_margin', -{5} w l dt 2 lc rgb '#208020' notitle, 'nodes.dat' u 1:9 w lp lw 2 pt 7 ps 0.5 lc rgb '#3050a0' t 'centre of "
      "pressure'\n  set yrange [*:*]\n"
      "  set output 'stick_figures.'.ext\n  set title 'Two optimised steps, the second with the legs swapped'\n  set xlabel 'x (cm)'\n"
      "  set ylabel 'y (cm)'\n  set size ratio -1\n"
      "  plot 'sticks.dat' w l lc rgb '#3050a0' notitle\n  set size noratio\n  set title ''\n"
      "}}\n",
      p.speed, gnuplot_text(objective_name(p.objective)), torques, p.step_length, edge, margin);
}

}  // namespace

std::vector<std::string> render_optimised_plots(const OptimisedGait& gait, const FullConstants& k, const std::string& directory) {
  return render_figures(directory, {kFigures.begin(), kFigures.end()}, [&](const std::filesystem::path& stage) {
    write_nodes(gait, stage / "nodes.dat");
    write_sticks(gait, k, stage / "sticks.dat");
    return script(gait);
  });
}

}  // namespace biped
