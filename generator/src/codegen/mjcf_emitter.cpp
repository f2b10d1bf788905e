#include "bipedgen/codegen/mjcf_emitter.hpp"

#include <fmt/format.h>

namespace bipedgen::codegen {

std::string mjcf_functions(const MjcfTree& tree, const SymbolNames& names) {
  OpCount ops;
  const auto cpp = [&](const GiNaC::ex& e) { return to_plain_cpp(e, names, ops); };
  std::string qpos_names, map_lines;
  for (size_t r = 0; r < tree.qpos_names.size(); ++r) {
    qpos_names += (r == 0 ? "\"" : ", \"") + tree.qpos_names[r] + "\"";
    for (unsigned i = 0; i < tree.A.cols(); ++i) {
      const GiNaC::ex& a = tree.A(static_cast<unsigned>(r), i);
      if (!a.is_zero()) map_lines += fmt::format("  A({}, {}) = {};\n", r, i, cpp(a));
    }
    if (!tree.b[r].is_zero()) map_lines += fmt::format("  b({}) = {};\n", r, cpp(tree.b[r]));
  }
  std::string writer;
  for (const MjcfPiece& piece : mjcf_document(tree)) {
    writer += piece.is_number ? "  out += mjcf_number(" + cpp(piece.number) + ");\n" : "  out += R\"mjcf(" + piece.text + ")mjcf\";\n";
  }
  return fmt::format(
      "/// MuJoCo's joints in this model's MJCF, in qpos order: qpos = A q + b, qvel = A q'.\n"
      "inline constexpr int kQpos = {0};\n"
      "inline constexpr std::array<const char*, kQpos> kQposNames = {{{1}}};\n\n"
      "/// qpos = A q + b for one set of parameters.\n"
      "inline void qpos_map([[maybe_unused]] const Params<double>& p, Eigen::Matrix<double, kQpos, kDof>& A, Eigen::Matrix<double, kQpos, "
      "1>& b) {{\n"
      "  using S = double;\n  A.setZero();\n  b.setZero();\n{2}}}\n\n"
      "/// A number as MJCF text: 17 significant digits, so that MuJoCo reads back the same double.\n"
      "inline std::string mjcf_number(double v) {{\n"
      "  std::array<char, 32> text{{}};\n"
      "  std::snprintf(text.data(), text.size(), \"%.17g\", v);\n"
      "  return text.data();\n}}\n\n"
      "/// The MJCF of this model (its base fixed at the origin; the rows of qpos_map beyond its rank as equalities) for one set of "
      "parameters.\n"
      "inline std::string mjcf(const Params<double>& p) {{\n"
      "  using S = double;\n  std::string out;\n{3}  return out;\n}}\n\n",
      tree.qpos_names.size(), qpos_names, map_lines, writer);
}

}  // namespace bipedgen::codegen
