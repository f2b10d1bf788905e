#include "biped/walker/walk_plots.hpp"

#include <fmt/format.h>

#include <array>
#include <fstream>
#include <numbers>

#include "biped/io/gnuplot_figures.hpp"

namespace biped {
namespace {

constexpr double kDeg = 180 / std::numbers::pi;
constexpr std::array<const char*, 4> kFigures = {"walk_joints", "walk_torques", "walk_forces", "walk_swing_path"};

// One row per node: t, the coordinates (deg), the motors' torques, Fx, Fy, swing x, y (cm).
void write_nodes(const WalkSolution& s, const std::filesystem::path& file) {
  std::ofstream out(file);
  for (size_t k = 0; k < s.time.size(); ++k) {
    out << s.time[k];
    for (Eigen::Index i = 0; i < s.q[k].size(); ++i) out << ' ' << kDeg * s.q[k](i);
    for (Eigen::Index j = 0; j < s.u[k].size(); ++j) out << ' ' << s.u[k](j);
    out << ' ' << s.reaction[k](0) << ' ' << s.reaction[k](1) << ' ' << 100 * s.swing_foot[k](0) << ' ' << 100 * s.swing_foot[k](1) << '\n';
  }
}

// gnuplot's enhanced text reads _ as a subscript.
std::string label(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '_' ? std::string("\\_") : std::string(1, c);
  return out;
}

std::string script(const WalkSolution& s) {
  const size_t n = s.coordinates.size(), m = s.motors.size();
  std::string joints, torques;
  for (size_t i = 0; i < n; ++i)
    joints += fmt::format("{}'nodes.dat' u 1:{} w lp lw 2 pt 7 ps 0.5 t '{}'", i == 0 ? "" : ", ", 2 + i, label(s.coordinates[i]));
  for (size_t j = 0; j < m; ++j)
    torques += fmt::format("{}'nodes.dat' u 1:{} w lp lw 2 pt 7 ps 0.5 t 'u {}'", j == 0 ? "" : ", ", 2 + n + j, label(s.motors[j]));
  const size_t fx = 2 + n + m, fy = fx + 1, sx = fx + 2, sy = fx + 3;
  return fmt::format(
      "set grid\nset key outside right\n"
      "do for [fmt in 'svg pngcairo'] {{\n"
      "  ext = fmt eq 'svg' ? 'svg' : 'png'\n"
      "  if (fmt eq 'svg') {{ set terminal svg size 900,500 dynamic }} else {{ set terminal pngcairo size 900,500 }}\n"
      "  set xlabel 't (s)'\n"
      "  set output 'walk_joints.'.ext\n  set title '{0}: coordinates over the optimised step ({1:.2f} m/s)'\n"
      "  set ylabel 'angle (deg)'\n  plot {2}\n"
      "  set output 'walk_torques.'.ext\n  set title 'Motor torques and their limit'\n  set ylabel 'torque (N m)'\n"
      "  plot {3}, {4} w l dt 2 lc rgb 'red' t 'limit', -{4} w l dt 2 lc rgb 'red' notitle\n"
      "  set output 'walk_forces.'.ext\n  set title 'The floor on the stance foot (friction {5})'\n  set ylabel 'force (N)'\n"
      "  plot 'nodes.dat' u 1:{7} w lp lw 2 pt 7 ps 0.5 t 'Fy', '' u 1:{6} w lp lw 2 pt 7 ps 0.5 t 'Fx', "
      "'' u 1:({5}*${7}) w l dt 2 lc rgb 'red' t 'friction cone', '' u 1:(-{5}*${7}) w l dt 2 lc rgb 'red' notitle\n"
      "  set output 'walk_swing_path.'.ext\n  set title 'Swing foot path (lands at {10:.2f} m at rest)'\n  set xlabel 'x (cm)'\n"
      "  set ylabel 'y (cm)'\n  set size ratio -1\n  plot 'nodes.dat' u {8}:{9} w lp lw 2 pt 7 ps 0.5 t 'swing foot'\n"
      "  set size noratio\n"
      "}}\n",
      label(s.robot), s.speed, joints, torques, s.torque_limit, s.friction, fx, fy, sx, sy, s.step_length);
}

}  // namespace

std::vector<std::string> render_walk_plots(const WalkSolution& step, const std::string& directory) {
  return render_figures(directory, {kFigures.begin(), kFigures.end()}, [&](const std::filesystem::path& stage) {
    write_nodes(step, stage / "nodes.dat");
    return script(step);
  });
}

}  // namespace biped
