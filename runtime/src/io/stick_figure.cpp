#include "biped/io/stick_figure.hpp"

#include <fmt/format.h>

namespace biped {

namespace fs = bipedgen::paper_biped::full_ss;

std::string stick_figure(const FullConstants& k, const Q& q, double stance_x, double sole_length) {
  const fs::Points<double> p = fs::point_positions(k, q);
  const fs::BodyPoints<double> c = fs::com_positions(k, q);
  const auto pt = [&](int col) { return fmt::format("{} {}\n", 100 * (p(0, col) + stance_x), 100 * p(1, col)); };
  const double torso_x = p(0, 2) + 2 * (c(0, 3) - p(0, 2)), torso_y = p(1, 2) + 2 * (c(1, 3) - p(1, 2));
  std::string out = fmt::format("{} 0\n", 100 * stance_x) + pt(0) + pt(1) + pt(2) + pt(3) + pt(4) + pt(5) + "\n";
  out += pt(2) + fmt::format("{} {}\n\n", 100 * (torso_x + stance_x), 100 * torso_y);
  out += fmt::format("{} 0\n{} 0\n\n", 100 * (stance_x - sole_length / 2), 100 * (stance_x + sole_length / 2));
  return out;
}

}  // namespace biped
