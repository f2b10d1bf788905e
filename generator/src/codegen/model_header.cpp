#include "bipedgen/codegen/model_header.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <optional>
#include <regex>

#include "bipedgen/codegen/constant_pool.hpp"
#include "bipedgen/codegen/cpp_expression.hpp"
#include "bipedgen/codegen/expression_dag.hpp"
#include "bipedgen/codegen/function_catalogue.hpp"
#include "bipedgen/codegen/header_templates.hpp"
#include "bipedgen/codegen/mjcf_emitter.hpp"
#include "bipedgen/codegen/polynomial_emitter.hpp"
#include "bipedgen/common/input_error.hpp"
#include "bipedgen/ex_hash.hpp"
#include "bipedgen/expression_text.hpp"
#include "bipedgen/monomial_split.hpp"

namespace bipedgen::codegen {
using GiNaC::ex;

std::string header_file_name(const std::string& model, bool plain) { return model + (plain ? "_plain" : "") + ".hpp"; }

std::string robot_namespace(const std::filesystem::path& model_file) {
  std::string stem = model_file.stem().string();
  const bool identifier =
      !stem.empty() && std::isdigit(static_cast<unsigned char>(stem[0])) == 0 &&
      std::all_of(stem.begin(), stem.end(), [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_'; });
  if (!identifier) {
    throw InputError(model_file.string(), "", 0,
                     "the file name '" + stem + "' must be a C++ identifier: it names the generated namespace and include folder");
  }
  return stem;
}

namespace {

// "a", "b", ...: the names of items as a C++ initialiser list's elements.
template <class Items, class Name>
std::string quoted_names(const Items& items, Name&& name) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "\"" : ", \"") + name(item) + "\"";
  return out;
}

class HeaderWriter {
 public:
  HeaderWriter(const RobotDescription& robot, const Mechanics& m, const HeaderOptions& o)
      : robot_(robot),
        m_(m),
        k_(m.kinematics),
        ring_(*m.kinematics.ring),
        options_(o),
        robot_ns_(robot_namespace(o.model_file_name)),
        catalogue_(model_functions(m)) {
    choose_emitted_angles();
    if (!o.plain) {  // a plain twin has no MJCF writer
      try {
        mjcf_tree_ = mjcf_tree(robot, m.kinematics);
      } catch (const InputError& e) {
        mjcf_problem_ = e.what();
      }
    }
  }

  std::string write() {
    std::string bodies, with_trig;
    for (const FunctionSpec& f : catalogue_.functions) {
      if (options_.plain) {
        bodies += plain_function(f);
        continue;
      }
      const OptimisedFunction o = optimised_function(f);
      bodies += o.original;
      with_trig += o.with_trig;
    }
    if (!options_.plain) bodies += trig_section() + with_trig;
    std::string out = banner() + includes() + "namespace bipedgen::" + ns() + " {\n\n" + declarations() + walking_declarations() +
                      zmp_split_declarations();
    if (!options_.plain) out += constants_struct() + constants_function();
    out += bodies + body_masses() + walking_functions() + mjcf() + wrappers() + traits() + "}  // namespace bipedgen::" + ns() + "\n";
    return out;
  }

 private:
  [[nodiscard]] std::string model_name() const { return k_.model + (options_.plain ? "_plain" : ""); }
  [[nodiscard]] std::string ns() const { return robot_ns_ + "::" + model_name(); }
  [[nodiscard]] size_t n() const { return m_.dof(); }
  [[nodiscard]] std::string first_argument() const { return options_.plain ? "const Params<S>& p" : "const Constants<S>& k"; }
  // first_argument()'s name, as a call passes it on
  [[nodiscard]] std::string pass_argument() const { return options_.plain ? "p" : "k"; }

  [[nodiscard]] std::string banner() const {
    return fill_template(templates::model_banner, {{"file", header_file_name(k_.model, options_.plain)},
                                                   {"version", generator_version()},
                                                   {"model_file", options_.model_file_name},
                                                   {"model", k_.model},
                                                   {"plain_note", options_.plain ? " (plain: no CSE, no hoisting)" : ""},
                                                   {"plain_flag", options_.plain ? " --plain" : ""},
                                                   {"doc", robot_.model(k_.model).doc}});
  }

  [[nodiscard]] std::string includes() const {
    return "#include <Eigen/Cholesky>\n#include <Eigen/Core>\n#include <array>\n#include <cmath>\n#include <cstdio>\n#include <string>\n\n"
           "#include \"bipedgen/" +
           robot_ns_ + "/parameters.hpp\"\n\n";
  }

  template <class Items, class Name>
  static std::string index_enum(const std::string& space, const std::string& what, const Items& items, Name&& name) {
    std::string values;
    for (size_t i = 0; i < items.size(); ++i) values += fmt::format("{}{} = {}", i == 0 ? "" : ", ", name(items[i]), i);
    return fmt::format("/// Index of each {} ({}::name).\nnamespace {} {{\nenum Index : int {{ {} }};\n}}  // namespace {}\n", what, space,
                       space, values, space);
  }

  [[nodiscard]] std::string declarations() const {
    const auto coordinate = [](const Coordinate& c) { return c.name; };
    const auto body = [](const BodyKinematics& b) { return b.name; };
    const auto point = [](const PointKinematics& p) { return p.name; };
    return fmt::format(
        "using {0}::Params;\n"
        "using {0}::make_params;\n\n"
        "inline constexpr int kDof = {1};\n"
        "inline constexpr int kBodies = {2};\n"
        "inline constexpr const char* kCoordinateNames[kDof] = {{{3}}};\n"
        "/// true for an angle, false for a length.\n"
        "inline constexpr bool kCoordinateIsAngle[kDof] = {{{10}}};\n"
        "inline constexpr const char* kBodyNames[kBodies] = {{{4}}};\n"
        "inline constexpr int kPoints = {5};\n"
        "inline constexpr const char* kPointNames[kPoints] = {{{6}}};\n\n"
        "{7}{8}{9}\n"
        "template <class S> using Vector = Eigen::Matrix<S, kDof, 1>;\n"
        "template <class S> using Matrix = Eigen::Matrix<S, kDof, kDof>;\n"
        "template <class S> using BodyPoints = Eigen::Matrix<S, 2, kBodies>;\n"
        "template <class S> using Point = Eigen::Matrix<S, 2, 1>;\n"
        "template <class S> using Points = Eigen::Matrix<S, 2, kPoints>;\n"
        "template <class S> using PointJacobian = Eigen::Matrix<S, 2, kDof>;\n\n",
        robot_ns_, n(), k_.bodies.size(), quoted_names(k_.q, coordinate), quoted_names(k_.bodies, body), k_.points.size(),
        quoted_names(k_.points, point), index_enum("coordinate", "coordinate in q", k_.q, coordinate),
        index_enum("body", "body's column in kBodyNames order", k_.bodies, body),
        index_enum("point", "point's column in kPointNames order", k_.points, point), is_angle_list());
  }

  [[nodiscard]] std::string is_angle_list() const {
    std::vector<std::string> out;
    for (const Coordinate& c : k_.q) out.emplace_back(c.is_angle ? "true" : "false");
    return fmt::format("{}", fmt::join(out, ", "));
  }

  [[nodiscard]] std::string zmp_split_declarations() const {
    if (!catalogue_.zmp_split) return "";
    std::string exponents;
    for (const ZmpSplitTerm& t : catalogue_.zmp_split->terms) {
      const auto& e = t.exponents;
      exponents += fmt::format("{}{{{}, {}, {}, {}}}", exponents.empty() ? "" : ", ", e[0], e[1], e[2], e[3]);
    }
    return fmt::format(
        "/// The balance coordinate of zmp_split, and its monomials: exponents of (sin, cos, rate, acceleration).\n"
        "inline constexpr int kBalanceCoordinate = {};\n"
        "inline constexpr int kZmpSplitTerms = {};\n"
        "inline constexpr int kZmpSplitExponents[kZmpSplitTerms][4] = {{{}}};\n\n",
        catalogue_.zmp_split->balance, catalogue_.zmp_split->terms.size(), exponents);
  }

  // What this model is and has, for code written once for every model (e.g. `biped eval`).
  // Its functions are found by argument-dependent lookup on Constants (or Params for a plain twin).
  [[nodiscard]] std::string traits() const {
    std::string constraints;
    for (const ConstraintMechanics& c : m_.constraints) constraints += (constraints.empty() ? "\"" : ", \"") + c.name + "\"";
    const std::string first = options_.plain ? "Params" : "Constants";
    return fmt::format(
        "/// What this model is and has, for generic code; its functions are found by argument-dependent lookup on {5}<S>.\n"
        "struct Traits {{\n"
        "  static constexpr const char* robot = \"{0}\";\n"
        "  static constexpr const char* name = \"{1}\";\n"
        "  static constexpr int dof = kDof;\n"
        "  static constexpr int bodies = kBodies;\n"
        "  static constexpr int points = kPoints;\n"
        "  static constexpr const char* const* coordinate_names = kCoordinateNames;\n"
        "  static constexpr const bool* coordinate_is_angle = kCoordinateIsAngle;\n"
        "  /// The first coordinates are a free base's base_x, base_y and (but for `base_pitch: false`) base_pitch (a floating view).\n"
        "  static constexpr bool free_base = {10};\n"
        "  static constexpr int base_coordinates = {11};\n"
        "  /// impact(), impact_<contact>() per contact (a floating view); impact_and_swap() where it swaps legs.\n"
        "  static constexpr bool has_impact = {12};\n"
        "  static constexpr const char* const* body_names = kBodyNames;\n"
        "  static constexpr const char* const* point_names = kPointNames;\n"
        "  /// x_zmp, zmp_moment and zmp_vertical_force (the model's origin is fixed to the ground).\n"
        "  static constexpr bool has_zmp = {2};\n"
        "  /// zmp_split on a balance coordinate.\n"
        "  static constexpr bool has_zmp_split = {3};\n"
        "  /// Points held on the ground in double support: <name>_position, _jacobian, _jacobian_dot_qd, _velocity_jacobian, "
        "_acceleration_jacobian.\n"
        "  static constexpr int constraints = {4};\n"
        "  static constexpr std::array<const char*, constraints> constraint_names = {{{6}}};\n"
        "  /// Contacts by index (contact_positions, contact_jacobians, ...), limits, motors and the leg swap.\n"
        "  static constexpr int contacts = kContacts;\n"
        "  static constexpr int limits = kLimits;\n"
        "  static constexpr int actuated = kActuated;\n"
        "  static constexpr bool has_swap = {8};\n"
        "  /// mjcf(), qpos_map() and kQposNames.\n"
        "  static constexpr bool has_mjcf = {9};\n"
        "  template <class S> using Vector = {1}::Vector<S>;\n"
        "  template <class S> using Matrix = {1}::Matrix<S>;\n"
        "{7}"
        "}};\n\n",
        robot_ns_, model_name(), catalogue_.has_zmp ? "true" : "false", catalogue_.zmp_split ? "true" : "false", m_.constraints.size(),
        first, constraints,
        options_.plain
            ? ""
            : fmt::format("  template <class S> using Constants = {0}::Constants<S>;\n"
                          "  /// The constants of every function of this model, for one set of parameters.\n"
                          "  template <class S> static Constants<S> constants(const Params<S>& p) {{ return {0}::constants(p); }}\n{1}{2}",
                          model_name(), walking_role_traits(),
                          mjcf_tree_ ? fmt::format("  /// The MJCF of this model and its qpos map (mjcf(), qpos_map()).\n"
                                                   "  static constexpr int qpos = kQpos;\n"
                                                   "  static constexpr const char* const* qpos_names = kQposNames.data();\n"
                                                   "  static std::string mjcf(const Params<double>& p) {{ return {0}::mjcf(p); }}\n"
                                                   "  static void qpos_map(const Params<double>& p, Eigen::Matrix<double, kQpos, kDof>& A, "
                                                   "Eigen::Matrix<double, kQpos, 1>& b) {{ {0}::qpos_map(p, A, b); }}\n",
                                                   model_name())
                                     : ""),
        has_swap() || floating_swap() ? "true" : "false", mjcf_tree_ ? "true" : "false",
        robot_.model(k_.model).base.empty() ? "false" : "true", base_count(), has_impact() ? "true" : "false");
  }

  // The Traits' walking roles: what generic code cannot reach by argument-dependent lookup.
  [[nodiscard]] std::string walking_role_traits() const {
    std::string out = fmt::format(
        "  /// The robot's parameters (parameters.hpp), for reading a parameter file into Parameters<S>.\n"
        "  template <class S> using Parameters = ::bipedgen::{0}::Params<S>;\n"
        "  static constexpr int parameter_count = ::bipedgen::{0}::kParameters;\n"
        "  static constexpr const char* const* parameter_names = ::bipedgen::{0}::kParameterNames;\n"
        "  static constexpr const char* const* parameter_kinds = ::bipedgen::{0}::kParameterKinds;\n"
        "  template <class S, class Lookup> static Parameters<S> make_parameters(Lookup&& value_of) {{\n"
        "    return ::bipedgen::{0}::make_params<S>(value_of);\n"
        "  }}\n"
        "  static constexpr int parameter_constraint_count = ::bipedgen::{0}::kParameterConstraints;\n"
        "  static constexpr const char* const* parameter_constraint_names = ::bipedgen::{0}::kParameterConstraintNames.data();\n"
        "  static constexpr const char* const* parameter_constraint_texts = ::bipedgen::{0}::kParameterConstraintTexts.data();\n"
        "  static constexpr const char* const* parameter_constraint_docs = ::bipedgen::{0}::kParameterConstraintDocs.data();\n"
        "  template <class S> static auto parameter_constraint_values(const Parameters<S>& p) {{\n"
        "    return ::bipedgen::{0}::parameter_constraint_values(p);\n"
        "  }}\n",
        robot_ns_);
    out += fmt::format(
        "  /// The bodies' masses, in body_names order.\n"
        "  template <class S> static Eigen::Matrix<S, 1, kBodies> body_masses(const Parameters<S>& p) {{ return {0}::body_masses(p); }}\n"
        "  /// The motors: their coordinates (indices into q) and the actuation matrix B (generalised forces B u).\n"
        "  static constexpr const int* actuated_coordinates = kActuatedCoordinates.data();\n"
        "  static constexpr const char* const* limit_names = kLimitNames.data();\n"
        "  /// The contacts' names (their MJCF geoms' too) and shapes.\n"
        "  static constexpr const char* const* contact_names = kContactNames.data();\n"
        "  static constexpr const char* const* contact_shapes = kContactShapes.data();\n"
        "  template <class S> static Eigen::Matrix<S, kDof, kActuated> actuation_matrix() {{ return {0}::actuation_matrix<S>(); }}\n",
        model_name());
    if (has_leg_contacts()) {
      out += fmt::format(
          "  /// The legs' contacts, as indices into kContactNames.\n"
          "  static constexpr int stance_contact = kStanceContact;\n"
          "  static constexpr int swing_contact = kSwingContact;\n");
    }
    if (has_swap()) {
      out += fmt::format(
          "  /// The leg swap at touch-down (a view with every coordinate, on the ground).\n"
          "  static constexpr const int* swap_source = kSwapSource.data();\n"
          "  static constexpr const int* swap_sign = kSwapSign.data();\n"
          "  template <class S>\n"
          "  static void swap_legs(const Params<S>& p, const Vector<S>& q, const Vector<S>& qd, Vector<S>& q_next, Vector<S>& qd_next) {{\n"
          "    {0}::swap_legs(p, q, qd, q_next, qd_next);\n"
          "  }}\n",
          model_name());
    }
    return out;
  }

  // ---- walking roles ----------------------------------------------------------
  // The coordinates of this model with a motor, as indices into q.
  [[nodiscard]] std::vector<size_t> actuated() const {
    std::vector<size_t> out;
    for (size_t i = 0; i < n(); ++i) {
      if (std::find(robot_.actuated.begin(), robot_.actuated.end(), k_.q[i].name) != robot_.actuated.end()) out.push_back(i);
    }
    return out;
  }
  // The leg swap applies to a model that has every coordinate of the model file.
  [[nodiscard]] bool has_swap() const { return robot_.legs.has_value() && n() == robot_.coordinates.size(); }
  // A floating view's free base: base_x, base_y and, unless `base_pitch: false`, base_pitch (0 on the ground).
  [[nodiscard]] size_t base_count() const {
    const ModelView& view = robot_.model(k_.model);
    return view.base.empty() ? 0 : view.base_pitch ? 3 : 2;
  }
  // A floating view has an impact map per contact.
  [[nodiscard]] bool has_impact() const { return base_count() > 0 && !k_.contacts.empty(); }
  // A floating view swaps legs when it has every coordinate and its base is the stance contact.
  [[nodiscard]] bool floating_swap() const {
    return robot_.legs.has_value() && base_count() > 0 && robot_.model(k_.model).base == robot_.legs->stance &&
           n() == base_count() + robot_.coordinates.size() && contact_index(robot_.legs->swing) < k_.contacts.size();
  }
  // Both legs' contacts move with this model (and it swaps legs): kStanceContact, kSwingContact.
  [[nodiscard]] bool has_leg_contacts() const {
    return (has_swap() || floating_swap()) && contact_index(robot_.legs->stance) < k_.contacts.size() &&
           contact_index(robot_.legs->swing) < k_.contacts.size();
  }
  [[nodiscard]] size_t contact_index(const std::string& name) const {
    for (size_t i = 0; i < k_.contacts.size(); ++i) {
      if (k_.contacts[i].name == name) return i;
    }
    return k_.contacts.size();
  }
  [[nodiscard]] size_t index_of(const std::string& coordinate) const {
    for (size_t i = 0; i < n(); ++i) {
      if (k_.q[i].name == coordinate) return i;
    }
    return n();
  }

  [[nodiscard]] std::string walking_declarations() const {
    const std::string contact_names = quoted_names(k_.contacts, [](const PointKinematics& c) { return c.name; });
    const std::string shapes =
        quoted_names(k_.contacts, [&](const PointKinematics& c) { return std::string(to_string(robot_.contact(c.name).shape)); });
    const std::string limit_names = quoted_names(k_.limits, [](const auto& l) { return l.first; });
    const std::string actuated_indices = fmt::format("{}", fmt::join(actuated(), ", "));
    std::string out = fmt::format(
        "/// The contacts that move with this model (model file order) and their shapes (point, flat, rolling).\n"
        "inline constexpr int kContacts = {0};\n"
        "inline constexpr std::array<const char*, kContacts> kContactNames = {{{1}}};\n"
        "inline constexpr std::array<const char*, kContacts> kContactShapes = {{{2}}};\n"
        "/// The joint limits in this model's coordinates: limits(q) >= 0.\n"
        "inline constexpr int kLimits = {3};\n"
        "inline constexpr std::array<const char*, kLimits> kLimitNames = {{{4}}};\n"
        "/// The coordinates with a motor, as indices into q (the actuation matrix's columns).\n"
        "inline constexpr int kActuated = {5};\n"
        "inline constexpr std::array<int, kActuated> kActuatedCoordinates = {{{6}}};\n"
        "template <class S> using ContactPoints = Eigen::Matrix<S, 2, kContacts>;\n"
        "template <class S> using ContactJacobian = Eigen::Matrix<S, 2 * kContacts, kDof>;\n",
        k_.contacts.size(), contact_names, shapes, k_.limits.size(), limit_names, actuated().size(), actuated_indices);
    if (has_swap() || floating_swap()) {
      std::vector<size_t> sources;
      std::vector<int> signs;
      for (size_t i = 0; i < n(); ++i) {
        sources.push_back(i < base_count() ? i : index_of(swap_entry(i).source));
        signs.push_back(i < base_count() ? 1 : swap_entry(i).sign);
      }
      const std::string base_note =
          floating_swap() ? fmt::format(" + the base's move to the swing contact (swap_legs); the swing contact is kContactNames[{}]",
                                        contact_index(robot_.legs->swing))
                          : "";
      out += fmt::format(
          "/// The leg swap at touch-down: the next step starts at q_next(i) = kSwapSign[i] * q(kSwapSource[i]) + swap_offsets(p)(i){}.\n"
          "inline constexpr std::array<int, kDof> kSwapSource = {{{}}};\n"
          "inline constexpr std::array<int, kDof> kSwapSign = {{{}}};\n",
          base_note, fmt::join(sources, ", "), fmt::join(signs, ", "));
      if (has_leg_contacts()) {
        out += fmt::format(
            "/// The legs' contacts, as indices into kContactNames.\n"
            "inline constexpr int kStanceContact = {};\ninline constexpr int kSwingContact = {};\n",
            contact_index(robot_.legs->stance), contact_index(robot_.legs->swing));
      }
    }
    if (base_count() > 0)
      out += fmt::format("/// The free base's coordinates, first in q: base_x, base_y{}.\ninline constexpr int kBaseCoordinates = {};\n",
                         base_count() == 3 ? ", base_pitch" : " (no pitch: `base_pitch: false`)", base_count());
    return out + "\n";
  }

  // The MJCF writer (not in a plain twin); a view MuJoCo's tree cannot hold has none, and says why.
  [[nodiscard]] std::string mjcf() const {
    if (!mjcf_problem_.empty()) return "// No MJCF: " + mjcf_problem_ + "\n\n";
    return mjcf_tree_ ? mjcf_functions(*mjcf_tree_, parameter_names()) : "";
  }

  [[nodiscard]] const SwapEntry& swap_entry(size_t i) const {
    for (const SwapEntry& e : robot_.legs->swap) {
      if (e.target == k_.q[i].name) return e;
    }
    throw std::logic_error("no swap entry for " + k_.q[i].name);
  }

  [[nodiscard]] std::string walking_functions() const {
    std::string out =
        "/// The actuation matrix B (generalised forces B u for the motors' torques u, kActuatedCoordinates order).\n"
        "template <class S>\nEigen::Matrix<S, kDof, kActuated> actuation_matrix() {\n"
        "  Eigen::Matrix<S, kDof, kActuated> out = Eigen::Matrix<S, kDof, kActuated>::Zero();\n"
        "  for (int j = 0; j < kActuated; ++j) out(kActuatedCoordinates[static_cast<size_t>(j)], j) = S(1);\n"
        "  return out;\n}\n\n";
    if (has_impact()) out += impact_functions();
    if (!has_swap() && !floating_swap()) return out;
    const SymbolNames names = parameter_names();
    OpCount ops;
    std::string lines;
    for (size_t i = 0; i < n(); ++i) {
      const std::string offset = i < base_count() ? "S(0)" : to_plain_cpp(swap_entry(i).offset, names, ops);
      lines += fmt::format("  out({}) = {};  // {}\n", i, offset, k_.q[i].name);
    }
    out +=
        "/// The swap's offsets (parameters only).\ntemplate <class S>\nVector<S> swap_offsets([[maybe_unused]] const Params<S>& p) {\n"
        "  Vector<S> out;\n" +
        lines + "  return out;\n}\n\n";
    if (floating_swap()) return out + floating_swap_functions();
    return out +
           "/// The next step's start from the state at touch-down: q and q' through the leg swap.\n"
           "template <class S>\nvoid swap_legs(const Params<S>& p, const Vector<S>& q, const Vector<S>& qd, Vector<S>& q_next, Vector<S>& "
           "qd_next) {\n"
           "  const Vector<S> offsets = swap_offsets(p);\n"
           "  for (int i = 0; i < kDof; ++i) {\n"
           "    const auto at = static_cast<size_t>(i);\n"
           "    q_next(i) = S(kSwapSign[at]) * q(kSwapSource[at]) + offsets(i);\n"
           "    qd_next(i) = S(kSwapSign[at]) * qd(kSwapSource[at]);\n"
           "  }\n}\n\n";
  }

  // The impact map of each contact (impact_functions.in), by index and by name.
  [[nodiscard]] std::string impact_functions() const {
    std::string out = fill_template(templates::impact_functions, {{"first", first_argument()}, {"pass", pass_argument()}});
    for (size_t i = 0; i < k_.contacts.size(); ++i) {
      out += fmt::format(
          "/// impact() of contact {0} (index {1}).\n"
          "template <class S>\n"
          "void impact_{0}({2}, const Vector<S>& q, const Vector<S>& qd_minus, Vector<S>& qd_plus, Eigen::Matrix<S, 2, 1>& impulse) {{\n"
          "  impact({3}, q, qd_minus, {1}, qd_plus, impulse);\n"
          "}}\n\n",
          k_.contacts[i].name, i, first_argument(), pass_argument());
    }
    return out;
  }

  // A floating view's leg swap: the view's own coordinates through kSwapSource, kSwapSign and
  // swap_offsets as a fixed view's; the base moves from the stance contact to the swing contact
  // (base_pitch, where there is one, is kept: the model file's angles are measured in the base's frame).
  [[nodiscard]] std::string floating_swap_functions() const {
    const std::string first = options_.plain ? "" : "const Constants<S>& k, ";
    const std::string pass = pass_argument();
    const std::string swing = robot_.legs->swing, stance = robot_.legs->stance;
    return fmt::format(
        "/// The next step's start from the state at touch-down, on the free base: the view's own coordinates through\n"
        "/// the leg swap (kSwapSource, kSwapSign, swap_offsets), and the base moved from the stance contact ({0}) to the\n"
        "/// swing contact ({1}): base_x, base_y (and their rates) gain the swing contact's position (velocity) less the\n"
        "/// stance contact's, so that every point of the robot stays where it is, relabelled; base_pitch is kept.\n"
        "template <class S>\n"
        "void swap_legs(const Params<S>& p, {2}const Vector<S>& q, const Vector<S>& qd, Vector<S>& q_next, Vector<S>& qd_next) {{\n"
        "  const Vector<S> offsets = swap_offsets(p);\n"
        "  const ContactPoints<S> at = contact_positions({3}, q);\n"
        "  const Eigen::Matrix<S, 2 * kContacts, 1> velocity = contact_jacobians({3}, q) * qd;\n"
        "  for (int i = 0; i < kDof; ++i) {{\n"
        "    const auto j = static_cast<size_t>(i);\n"
        "    q_next(i) = S(kSwapSign[j]) * q(kSwapSource[j]) + offsets(i);\n"
        "    qd_next(i) = S(kSwapSign[j]) * qd(kSwapSource[j]);\n"
        "  }}\n"
        "  for (int a = 0; a < 2; ++a) {{\n"
        "    q_next(a) += at(a, kSwingContact) - at(a, kStanceContact);\n"
        "    qd_next(a) += velocity(2 * kSwingContact + a) - velocity(2 * kStanceContact + a);\n"
        "  }}\n"
        "}}\n\n"
        "/// Heel strike: the plastic impact of the swing contact ({1}, impact()), then swap_legs. The next step starts\n"
        "/// at (q_next, qd_next) with the struck foot as its stance foot, at rest (qd_next's base_x, base_y rates are 0);\n"
        "/// impulse is the one impact() gives.\n"
        "template <class S>\n"
        "void impact_and_swap(const Params<S>& p, {2}const Vector<S>& q, const Vector<S>& qd_minus, Vector<S>& q_next, Vector<S>& "
        "qd_next,\n"
        "                     Eigen::Matrix<S, 2, 1>& impulse) {{\n"
        "  Vector<S> qd_plus;\n"
        "  impact({3}, q, qd_minus, kSwingContact, qd_plus, impulse);\n"
        "  swap_legs(p, {4}q, qd_plus, q_next, qd_next);\n"
        "}}\n\n",
        stance, swing, first, pass, options_.plain ? "" : "k, ");
  }

  // ---- names ---------------------------------------------------------------
  [[nodiscard]] SymbolNames parameter_names() const {
    SymbolNames names;
    for (const Parameter& p : robot_.parameters) names[p.name] = "p." + p.name;
    for (const BaseAngle& a : ring_.angles()) {
      if (robot_.has_parameter(a.name)) {
        names[a.s.get_name()] = "s_" + a.name;
        names[a.c.get_name()] = "c_" + a.name;
      }
    }
    return names;
  }

  [[nodiscard]] SymbolNames state_names() const {
    SymbolNames names = parameter_names();
    for (size_t i = 0; i < n(); ++i) {
      names[k_.q[i].q.get_name()] = fmt::format("q({})", i);
      names[k_.q[i].qd.get_name()] = fmt::format("qd({})", i);
      names[k_.q[i].qdd.get_name()] = fmt::format("qdd({})", i);
    }
    return names;
  }

  // ---- the emitted base angles ----------------------------------------------
  // The emitted code picks its own base angles. Where a body's absolute angle
  // is one state angle (coefficient +-1) plus parameter angles, e.g. the
  // shank's beta + th1L, the code takes the sine and cosine of that absolute
  // angle (named after the body) in place of the state angle's: the ring's
  // s_th1L, c_th1L are rewritten through it (th1L = shankL - beta) and reduced
  // in a ring of the emitted angles, so that sin and cos of beta cancel out of
  // the expressions instead of being multiplied in through constants. The
  // derivation and its ring are untouched; the plain twin is emitted as derived.
  void choose_emitted_angles() {
    const std::vector<BaseAngle>& base = ring_.angles();
    const auto is_parameter = [&](size_t j) { return robot_.has_parameter(base[j].name); };
    const auto in_model = [&](size_t j) {
      return std::any_of(k_.q.begin(), k_.q.end(), [&](const Coordinate& c) { return base[j].in_coordinates.has(c.q); });
    };
    const auto taken = [&](const std::string& name) {
      return robot_.has_parameter(name) || std::any_of(base.begin(), base.end(), [&](const BaseAngle& a) { return a.name == name; }) ||
             std::any_of(k_.q.begin(), k_.q.end(), [&](const Coordinate& c) { return c.name == name; });
    };
    std::vector<const Body*> body_of(base.size(), nullptr);
    std::vector<std::vector<int>> combination_of(base.size());
    std::vector<bool> is_body_angle(base.size(), false);  // a body turns with the state angle itself: keep it
    for (const BodyKinematics& b : k_.bodies) {
      const Body& body = robot_.body(b.name);
      if (!body.rotates) continue;
      const std::vector<int> k = ring_.combination(body.angle);
      int state = -1;
      bool parameters = false, simple = true;
      for (size_t j = 0; j < k.size(); ++j) {
        if (k[j] == 0) continue;
        if (is_parameter(j)) {
          parameters = true;
        } else if (state >= 0 || (k[j] != 1 && k[j] != -1) || !in_model(j)) {
          simple = false;
        } else {
          state = static_cast<int>(j);
        }
      }
      if (!simple || state < 0) continue;
      const auto j = static_cast<size_t>(state);
      if (!parameters) {
        is_body_angle[j] = true;
      } else if (body_of[j] == nullptr && !taken(body.name)) {
        body_of[j] = &body;
        combination_of[j] = k;
      }
    }
    for (size_t j = 0; j < base.size(); ++j) {
      if (body_of[j] == nullptr || is_body_angle[j]) {
        emitted_ring_.add_angle(base[j]);
        continue;
      }
      const std::vector<int>& k = combination_of[j];
      ex in_coordinates = 0, parameters = 0;
      for (size_t i = 0; i < k.size(); ++i) {
        in_coordinates += k[i] * base[i].in_coordinates;
        if (i != j) parameters += k[i] * base[i].angle;
      }
      const std::string& name = body_of[j]->name;
      const BaseAngle body_angle{name, GiNaC::symbol(name), GiNaC::symbol("s_" + name), GiNaC::symbol("c_" + name), expand(in_coordinates)};
      // body angle = sign * x_j + parameters  =>  x_j = sign * (body angle - parameters)
      const ex sp = ring_.from_expression(sin(parameters)), cp = ring_.from_expression(cos(parameters));
      to_emitted_[base[j].s] = k[j] * (body_angle.s * cp - body_angle.c * sp);
      to_emitted_[base[j].c] = body_angle.c * cp + body_angle.s * sp;
      emitted_definitions_[name] = to_text(ring_.in_angles(body_of[j]->angle));
      emitted_ring_.add_angle(body_angle);
    }
  }

  // A ring polynomial of the derivation in the emitted base angles, monomial by monomial:
  // each distinct monomial in the sines and cosines is rewritten and reduced once, and the
  // coefficients are collected per monomial of the emitted ring (no expansion of products).
  [[nodiscard]] ex emitted(const ex& ring_value) const {
    if (to_emitted_.empty()) return ring_value;
    std::map<ex, GiNaC::exvector, GiNaC::ex_is_less> by_monomial;  // the terms of each coefficient, added once
    for (const auto& [monomial, coefficient] : split_monomials(ring_value, ring_.ring_variables())) {
      auto hit = rewritten_.find(monomial);
      if (hit == rewritten_.end()) {
        const ex rewritten = emitted_ring_.reduce(monomial.subs(to_emitted_, GiNaC::subs_options::no_pattern));
        hit = rewritten_.emplace(monomial, split_monomials(rewritten, emitted_ring_.ring_variables())).first;
      }
      for (const auto& [m, k] : hit->second) by_monomial[m].push_back(coefficient * k);
    }
    GiNaC::exvector out;
    for (const auto& [m, terms] : by_monomial) out.push_back(expand(GiNaC::add(terms) * m));
    return GiNaC::add(out);
  }

  // ---- optimised ------------------------------------------------------------
  // The angles of this model's state, each a multiple of one coordinate plus parameters.
  struct StateAngle {
    const BaseAngle* angle;
    size_t coordinate;
    ex scale, offset;
  };
  [[nodiscard]] std::vector<StateAngle> state_angles() const {
    std::vector<StateAngle> out;
    for (const BaseAngle& a : emitted_ring_.angles()) {
      if (robot_.has_parameter(a.name)) continue;  // parameter angles live in the constants
      const Coordinate* coordinate = nullptr;
      for (const Coordinate& c : k_.q)
        if (a.in_coordinates.has(c.q)) coordinate = &c;
      if (coordinate == nullptr) continue;  // an angle of coordinates outside this model
      const ex scale = a.in_coordinates.diff(coordinate->q);
      out.push_back({&a, static_cast<size_t>(coordinate - k_.q.data()), scale, expand(a.in_coordinates - scale * coordinate->q)});
    }
    return out;
  }

  int angle_node(Dag& dag, const StateAngle& a) {
    const int q = dag.leaf(fmt::format("q({})", a.coordinate));
    const int scaled = a.scale == 1 ? q : dag.mul(to_node(dag, pool_.intern(a.scale, dag)), q);
    if (a.offset.is_zero()) return scaled;
    const Signed offset = pool_.intern(a.offset, dag);
    const int magnitude = to_node(dag, {1, offset.node});
    return offset.sign < 0 ? dag.sub(scaled, magnitude) : dag.add(scaled, magnitude);
  }

  std::vector<StateVariable> state_variables(Dag& dag) {
    std::vector<StateVariable> vars;
    for (const StateAngle& a : state_angles()) {
      const int angle = angle_node(dag, a);
      vars.push_back({a.angle->s, dag.sin(angle)});
      vars.push_back({a.angle->c, dag.cos(angle)});
    }
    for (size_t i = 0; i < n(); ++i) {
      vars.push_back({k_.q[i].q, dag.leaf(fmt::format("q({})", i))});
      vars.push_back({k_.q[i].qd, dag.leaf(fmt::format("qd({})", i))});
      vars.push_back({k_.q[i].qdd, dag.leaf(fmt::format("qdd({})", i))});
    }
    return vars;
  }

  static std::string ops_comment(const OpCount& ops) {
    return fmt::format("/// Operations: {} add/sub, {} mul, {} div, {} sin/cos ({} in all).\n", ops.add, ops.mul, ops.div, ops.trig,
                       ops.total());
  }

  // body: the function's text, to mark an argument it never reads [[maybe_unused]] (e.g. limits
  // linear in q with no parameter: no warning then).
  [[nodiscard]] std::string signature(const FunctionSpec& f, bool with_trig = false, const std::string& body = "") const {
    const auto unused = [&](const std::string& argument) {
      const std::string name = argument.substr(argument.find_last_of(" &") + 1);
      return !body.empty() && !std::regex_search(body, std::regex("\\b" + name + "\\b"));
    };
    const auto mark = [&](const std::string& argument) { return unused(argument) ? "[[maybe_unused]] " + argument : argument; };
    std::string args = mark(first_argument()) + (with_trig ? ", const Trig<S>& tr" : "");
    // with the sines and cosines given, q may be needed for nothing else (e.g. G): no warning then
    for (const std::string& a : f.arguments) args += ", " + (with_trig && a == "const Vector<S>& q" ? "[[maybe_unused]] " + a : mark(a));
    return fmt::format("template <class S>\n{} {}({})", f.return_type.empty() ? "void" : f.return_type, f.name, args);
  }

  std::string assemble(const FunctionSpec& f, const std::vector<std::string>& lines, const OpCount& ops, bool with_trig = false) {
    const std::string doc = with_trig ? f.doc + " (The sines and cosines from trig(k, q).)" : f.doc;
    std::string body = f.local;
    for (const std::string& l : lines) body += "\n" + l;
    std::string out = "/// " + doc + "\n" + ops_comment(ops) + signature(f, with_trig, body) + " {\n" +
                      (with_trig ? std::string() : std::string("  using std::cos;\n  using std::sin;\n"));
    if (!f.local.empty()) out += "  " + f.local + "\n";
    for (const std::string& l : lines) out += "  " + l + "\n";
    if (!f.return_type.empty()) out += "  return out;\n";
    out += "}\n\n";
    return out;
  }

  // The sine and cosine nodes of the state angles, named s_<angle> and c_<angle>, and
  // where each is read from the Trig argument.
  struct TrigArguments {
    std::map<int, std::string> names;   // node -> "s_th2L"
    std::map<int, std::string> source;  // node -> "tr.s[2]"
  };
  TrigArguments trig_arguments(Dag& dag) {
    TrigArguments given;
    const std::vector<StateAngle> angles = state_angles();
    for (size_t j = 0; j < angles.size(); ++j) {
      const int angle = angle_node(dag, angles[j]);  // hash-consed: the nodes the function uses
      const std::string& name = angles[j].angle->name;
      given.names[dag.sin(angle)] = "s_" + name;
      given.names[dag.cos(angle)] = "c_" + name;
      given.source[dag.sin(angle)] = fmt::format("tr.s[{}]", j);
      given.source[dag.cos(angle)] = fmt::format("tr.c[{}]", j);
    }
    return given;
  }

  // The body's statements after one `const S s_th2L = tr.s[2];` per sine or cosine it reads.
  static std::vector<std::string> with_named_trig(const EmittedBody& body, const TrigArguments& given) {
    std::vector<int> used = body.given_used;
    std::sort(used.begin(), used.end());  // node order: the angles' order, sine before cosine
    std::vector<std::string> lines;
    lines.reserve(used.size() + body.lines.size());
    for (const int node : used) lines.push_back("const S " + given.names.at(node) + " = " + given.source.at(node) + ";");
    lines.insert(lines.end(), body.lines.begin(), body.lines.end());
    return lines;
  }

  struct OptimisedFunction {
    std::string original, with_trig;  // the second takes the sines and cosines as a Trig argument
  };

  // One way of writing a function's outputs as DAG nodes.
  struct Form {
    Dag dag;
    std::vector<Output> outputs;
    EmittedBody body;
  };

  // As ring polynomials: products of one sine or cosine per angle, each output by Horner.
  // The outputs of a function in the emitted angles, computed once for both forms.
  struct EmittedValues {
    std::vector<ex> outputs;
    std::vector<std::pair<ex, ex>> fractions;
  };
  EmittedValues emitted_values(const FunctionSpec& f) const {
    EmittedValues v;
    for (const auto& output : f.outputs) v.outputs.push_back(emitted(output.second));
    for (const auto& fraction : f.fractions) v.fractions.emplace_back(emitted(fraction.second.first), emitted(fraction.second.second));
    return v;
  }

  Form ring_form(const FunctionSpec& f, const EmittedValues& v) {
    Form form;
    Dag& dag = form.dag;
    PolynomialEmitter emitter(dag, pool_, state_variables(dag));
    for (size_t i = 0; i < f.outputs.size(); ++i) form.outputs.push_back({f.outputs[i].first, emitter.emit(v.outputs[i])});
    for (size_t i = 0; i < f.fractions.size(); ++i) {
      const auto& [top, bottom] = v.fractions[i];
      form.outputs.push_back({f.fractions[i].first, dag.div(emitter.emit(top), emitter.emit(bottom))});
    }
    form.body = emit_body(dag, form.outputs, "S");
    return form;
  }

  // As harmonics: sums of a_k cos(k.x) + b_k sin(k.x) over integer combinations k of the
  // state angles (the paper's form: cos(beta + th1L - th2L)), each sine and cosine of a
  // combination formed once from those of the angles by the angle-sum identities and
  // shared by every output; the coefficients (in q', q'') by Horner.
  Form harmonic_form(const FunctionSpec& f, const EmittedValues& v) {
    Form form;
    Dag& dag = form.dag;
    const std::vector<StateAngle> angles = state_angles();
    const TrigRing& state_ring = state_angle_ring();
    std::vector<std::pair<int, int>> base;  // sin and cos nodes of each state angle
    for (const StateAngle& a : angles) {
      const int angle = angle_node(dag, a);
      base.emplace_back(dag.sin(angle), dag.cos(angle));
    }
    struct HarmonicVariables {
      GiNaC::symbol s, c;
    };
    std::map<std::vector<int>, HarmonicVariables> harmonics;
    std::vector<GiNaC::ex> values;  // every output in harmonic variables
    const auto to_harmonic = [&](const ex& ring_value) {
      struct Replace : GiNaC::map_function {
        const TrigRing& ring;
        std::map<std::vector<int>, HarmonicVariables>& harmonics;
        Replace(const TrigRing& r, std::map<std::vector<int>, HarmonicVariables>& h) : ring(r), harmonics(h) {}
        ex operator()(const ex& e) override {
          const bool is_sin = is_ex_the_function(e, GiNaC::sin), is_cos = is_ex_the_function(e, GiNaC::cos);
          if (!is_sin && !is_cos) return e.map(*this);
          const std::vector<int> k = ring.combination(e.op(0));
          auto hit = harmonics.find(k);
          if (hit == harmonics.end()) hit = harmonics.emplace(k, HarmonicVariables{GiNaC::symbol("h_s"), GiNaC::symbol("h_c")}).first;
          return is_sin ? hit->second.s : hit->second.c;
        }
      } replace(state_ring, harmonics);
      auto hit = harmonic_values_.find(ring_value);  // an output of several functions (H in H, dynamics) is converted once
      if (hit == harmonic_values_.end()) hit = harmonic_values_.emplace(ring_value, state_ring.to_harmonic(ring_value)).first;
      return replace(hit->second);
    };
    for (const ex& value : v.outputs) values.push_back(to_harmonic(value));
    for (const auto& [top, bottom] : v.fractions) {
      values.push_back(to_harmonic(top));
      values.push_back(to_harmonic(bottom));
    }
    // the variables: the harmonics (in frequency order), then q, q', q''
    std::vector<StateVariable> variables;
    for (const auto& [k, v] : harmonics) {
      const auto [s, c] = harmonic_nodes(dag, k, base);
      variables.push_back({v.s, s});
      variables.push_back({v.c, c});
    }
    for (size_t i = 0; i < n(); ++i) {
      variables.push_back({k_.q[i].q, dag.leaf(fmt::format("q({})", i))});
      variables.push_back({k_.q[i].qd, dag.leaf(fmt::format("qd({})", i))});
      variables.push_back({k_.q[i].qdd, dag.leaf(fmt::format("qdd({})", i))});
    }
    PolynomialEmitter emitter(dag, pool_, variables);
    size_t next = 0;
    for (const auto& [target, value] : f.outputs) form.outputs.push_back({target, emitter.emit(values[next++])});
    for (const auto& [target, fraction] : f.fractions) {
      const int top = emitter.emit(values[next++]);
      form.outputs.push_back({target, dag.div(top, emitter.emit(values[next++]))});
    }
    form.body = emit_body(dag, form.outputs, "S");
    return form;
  }

  // The state angles alone, as a ring: the sines and cosines of parameter angles stay in the
  // coefficients. One for every function, so that each monomial's harmonics are found once.
  const TrigRing& state_angle_ring() {
    if (!state_ring_) {
      state_ring_.emplace();
      for (const StateAngle& a : state_angles()) state_ring_->add_angle(*a.angle);
    }
    return *state_ring_;
  }

  // sin(k.x) and cos(k.x) from the angles' (k's first non-zero entry is positive), one
  // angle at a time: sin(A + x) = sA cx + cA sx, cos(A + x) = cA cx - sA sx (and A - x).
  static std::pair<int, int> harmonic_nodes(Dag& dag, const std::vector<int>& k, const std::vector<std::pair<int, int>>& base) {
    int s = -1, c = -1;  // -1: the empty sum, sin 0 and cos 1
    for (size_t j = 0; j < k.size(); ++j) {
      const int steps = k[j] < 0 ? -k[j] : k[j];
      const auto [sx, cx] = base[j];
      for (int n = 0; n < steps; ++n) {
        if (s < 0) {
          if (k[j] < 0) throw std::logic_error("a harmonic must start with a positive multiple");
          s = sx;
          c = cx;
        } else if (k[j] > 0) {
          const int s_next = dag.add(dag.mul(s, cx), dag.mul(c, sx));
          c = dag.sub(dag.mul(c, cx), dag.mul(s, sx));
          s = s_next;
        } else {
          const int s_next = dag.sub(dag.mul(s, cx), dag.mul(c, sx));
          c = dag.add(dag.mul(c, cx), dag.mul(s, sx));
          s = s_next;
        }
      }
    }
    if (s < 0) throw std::logic_error("the constant harmonic has no sine or cosine node");
    return {s, c};
  }

  // Code generation decides per function: the harmonic form where it takes fewer operations.
  OptimisedFunction optimised_function(const FunctionSpec& f) {
    const EmittedValues values = emitted_values(f);
    const ConstantPool before = pool_;
    Form ring = ring_form(f, values);
    const ConstantPool with_ring = pool_;
    pool_ = before;
    Form harmonic = harmonic_form(f, values);
    const bool use_harmonic = harmonic.body.ops.total() < ring.body.ops.total();
    if (!use_harmonic) pool_ = with_ring;
    const Form& form = use_harmonic ? harmonic : ring;
    Dag dag = form.dag;  // trig_arguments adds nothing new: the angle nodes exist
    const TrigArguments trig = trig_arguments(dag);
    const EmittedBody given = emit_body(dag, form.outputs, "S", trig.names);
    return {assemble(f, form.body.lines, form.body.ops), assemble(f, with_named_trig(given, trig), given.ops, true)};
  }

  // Trig: sin and cos of each state angle, computed once by trig(k, q), and an overload of
  // every function above that takes it, so that several functions at one state (a Newton
  // step's position and Jacobian, the torques' dynamics and accelerations) share them.
  std::string trig_section() {
    const std::vector<StateAngle> angles = state_angles();
    std::string names, definitions;
    for (const StateAngle& a : angles) {
      names += (names.empty() ? "" : ", ") + ("\"" + a.angle->name + "\"");
      const auto hit = emitted_definitions_.find(a.angle->name);
      if (hit != emitted_definitions_.end())
        definitions += fmt::format("{}{} = {}", definitions.empty() ? "" : ", ", hit->first, hit->second);
    }
    const std::string note = definitions.empty() ? "" : "/// The absolute angles of bodies among them: " + definitions + ".\n";
    Dag dag;
    std::vector<Output> outputs;
    for (size_t j = 0; j < angles.size(); ++j) {
      const int angle = angle_node(dag, angles[j]);
      outputs.push_back({fmt::format("out.s[{}]", j), dag.sin(angle)});
      outputs.push_back({fmt::format("out.c[{}]", j), dag.cos(angle)});
    }
    const EmittedBody body = emit_body(dag, outputs, "S");
    std::string out = fmt::format(
        "/// The angles whose sines and cosines the functions take.\n{}"
        "inline constexpr int kAngles = {};\n"
        "inline constexpr const char* kAngleNames[kAngles] = {{{}}};\n\n"
        "/// Sine and cosine of each angle of the state (kAngleNames order).\n"
        "template <class S>\nstruct Trig {{\n  S s[kAngles], c[kAngles];\n}};\n\n"
        "/// The state's sines and cosines, once.\n{}template <class S>\nTrig<S> trig(const Constants<S>& k, const Vector<S>& q) {{\n"
        "  using std::cos;\n  using std::sin;\n  Trig<S> out;\n",
        note, angles.size(), names, ops_comment(body.ops));
    for (const std::string& l : body.lines) out += "  " + l + "\n";
    return out + "  return out;\n}\n\n";
  }

  std::string plain_function(const FunctionSpec& f) {
    const SymbolNames names = state_names();
    OpCount ops;
    std::vector<std::string> lines;
    const auto plain = [&](const ex& ring_value) { return to_plain_cpp(ring_.to_trig(ring_value), names, ops); };
    for (const auto& [target, value] : f.outputs) lines.push_back(target + " = " + plain(value) + ";");
    for (const auto& [target, fraction] : f.fractions) {
      lines.push_back(target + " = " + plain(fraction.first) + " / " + plain(fraction.second) + ";");
      ++ops.div;
    }
    return assemble(f, lines, ops);
  }

  // ---- constants ------------------------------------------------------------
  [[nodiscard]] std::string constants_struct() const {
    std::string members;
    for (const NamedConstant& c : pool_.constants()) members += fmt::format("  S {};  // {}\n", c.name, to_text(c.value));
    return "/// Parameter-only subexpressions of every function below, computed once per geometry.\n"
           "template <class S>\nstruct Constants {\n" +
           members + "};\n\n";
  }

  [[nodiscard]] std::string constants_function() const {
    Dag dag;
    const SymbolNames names = parameter_names();
    std::vector<Output> outputs;
    for (const NamedConstant& c : pool_.constants()) outputs.push_back({"k." + c.name, to_dag(c.value, dag, names)});
    const EmittedBody body = emit_body(dag, outputs, "S");
    std::string out =
        "/// The constants for one set of parameters.\n" + ops_comment(body.ops) +
        "template <class S>\nConstants<S> constants(const Params<S>& p) {\n  using std::cos;\n  using std::sin;\n  Constants<S> k;\n";
    for (const BaseAngle& a : ring_.angles()) {
      if (!robot_.has_parameter(a.name)) continue;
      // only what some constant reads (the emitted angles may have removed them)
      const auto reads = [&](const GiNaC::symbol& v) {
        return std::any_of(pool_.constants().begin(), pool_.constants().end(), [&](const NamedConstant& c) { return c.value.has(v); });
      };
      if (reads(a.s)) out += fmt::format("  const S s_{0} = sin(p.{0});\n", a.name);
      if (reads(a.c)) out += fmt::format("  const S c_{0} = cos(p.{0});\n", a.name);
    }
    for (const std::string& l : body.lines) out += "  " + l + "\n";
    return out + "  return k;\n}\n\n";
  }

  [[nodiscard]] std::string body_masses() const {
    const SymbolNames names = parameter_names();
    OpCount ops;
    std::string lines;
    for (size_t b = 0; b < k_.bodies.size(); ++b) {
      lines += fmt::format("  out({}) = {};  // {}\n", b, to_plain_cpp(k_.bodies[b].mass, names, ops), k_.bodies[b].name);
    }
    return "/// Masses of the bodies, in kBodyNames order.\ntemplate <class S>\nEigen::Matrix<S, 1, kBodies> body_masses(const Params<S>& "
           "p) {\n"
           "  Eigen::Matrix<S, 1, kBodies> out;\n" +
           lines + "  return out;\n}\n\n";
  }

  [[nodiscard]] std::string wrappers() const {
    std::string out = fill_template(templates::dynamics_wrappers, {{"first", first_argument()}, {"pass", pass_argument()}});
    if (!options_.plain) out += templates::trig_dynamics_wrappers;
    return out;
  }

  const RobotDescription& robot_;
  const Mechanics& m_;
  const ModelKinematics& k_;
  const TrigRing& ring_;
  HeaderOptions options_;
  std::string robot_ns_;
  ModelFunctions catalogue_;
  std::optional<MjcfTree> mjcf_tree_;
  std::string mjcf_problem_;
  ConstantPool pool_;
  TrigRing emitted_ring_;                                           // the base angles of the emitted code
  GiNaC::exmap to_emitted_;                                         // s_th1L -> s_shankL c_beta - c_shankL s_beta, ...
  std::map<std::string, std::string> emitted_definitions_;          // shankL -> "beta + th1L"
  mutable std::map<ex, MonomialMap, GiNaC::ex_is_less> rewritten_;  // a monomial of the derivation in the emitted angles
  std::optional<TrigRing> state_ring_;                              // state_angle_ring()
  ExHashMap<ex> harmonic_values_;                                   // a value in the emitted angles -> its harmonic form
};

}  // namespace

std::string model_header(const RobotDescription& robot, const Mechanics& mechanics, const HeaderOptions& options) {
  return HeaderWriter(robot, mechanics, options).write();
}

namespace {
// The model file's parameter constraints: each value must be >= 0 for a parameter file to be accepted.
std::string parameter_constraints(const RobotDescription& robot) {
  const std::vector<Inequality>& constraints = robot.parameter_constraints;
  const std::string names = quoted_names(constraints, [](const Inequality& c) { return c.name; });
  const std::string texts = quoted_names(constraints, [](const Inequality& c) { return c.text; });
  const std::string docs = quoted_names(constraints, [](const Inequality& c) { return c.doc; });
  SymbolNames symbols;
  for (const Parameter& p : robot.parameters) symbols[p.name] = "p." + p.name;
  OpCount ops;
  std::string lines;
  for (size_t i = 0; i < constraints.size(); ++i) {
    lines += fmt::format("  out[{}] = {};  // {}\n", i, to_plain_cpp(constraints[i].value, symbols, ops), constraints[i].text);
  }
  return fmt::format(
      "/// The parameter constraints of the model file: parameter_constraint_values(p)[i] >= 0 must hold.\n"
      "inline constexpr int kParameterConstraints = {0};\n"
      "inline constexpr std::array<const char*, kParameterConstraints> kParameterConstraintNames = {{{1}}};\n"
      "inline constexpr std::array<const char*, kParameterConstraints> kParameterConstraintTexts = {{{2}}};\n"
      "inline constexpr std::array<const char*, kParameterConstraints> kParameterConstraintDocs = {{{3}}};\n\n"
      "template <class S>\nstd::array<S, kParameterConstraints> parameter_constraint_values([[maybe_unused]] const Params<S>& p) {{\n"
      "  std::array<S, kParameterConstraints> out{{}};\n{4}  return out;\n}}\n\n",
      robot.parameter_constraints.size(), names, texts, docs, lines);
}
}  // namespace

std::string parameters_header(const RobotDescription& robot, const std::string& model_file_name) {
  const std::string ns = robot_namespace(model_file_name);
  std::string params, names, kinds, setters;
  for (const Parameter& p : robot.parameters) {
    params += fmt::format("  S {}{{}};  // {}: {}\n", p.name, to_string(p.kind), p.doc);
    names += (names.empty() ? "" : ", ") + ("\"" + p.name + "\"");
    kinds += (kinds.empty() ? "" : ", ") + ("\"" + std::string(to_string(p.kind)) + "\"");
    setters += fmt::format("  p.{0} = value_of(\"{0}\");\n", p.name);
  }
  return fill_template(templates::file_banner, {{"file", "parameters.hpp"},
                                                {"version", generator_version()},
                                                {"model_file", model_file_name},
                                                {"doc", "The robot's parameters, shared by every model of " + model_file_name + "."}}) +
         fmt::format(
             "#include <array>\n\n"
             "namespace bipedgen::{0} {{\n\n"
             "/// The robot's parameters, the paper's symbols (SI units, radians).\n"
             "template <class S>\nstruct Params {{\n{1}}};\n\n"
             "inline constexpr int kParameters = {2};\n"
             "inline constexpr const char* kParameterNames[kParameters] = {{{3}}};\n"
             "/// mass, inertia, length and acceleration must be positive; angles are free.\n"
             "inline constexpr const char* kParameterKinds[kParameters] = {{{4}}};\n\n"
             "/// Params from a lookup by name, e.g. a parameter file: value_of(\"m1\").\n"
             "template <class S, class Lookup>\nParams<S> make_params(Lookup&& value_of) {{\n  Params<S> p;\n{5}  return p;\n}}\n\n"
             "{6}"
             "}}  // namespace bipedgen::{0}\n",
             ns, params, robot.parameters.size(), names, kinds, setters, parameter_constraints(robot));
}

std::string models_header(const std::vector<std::string>& models, const std::string& model_file_name) {
  const std::string ns = robot_namespace(model_file_name);
  std::string includes, traits;
  for (const std::string& m : models) {
    includes += fmt::format("#include \"bipedgen/{}/{}\"\n", ns, header_file_name(m, false));
    traits += (traits.empty() ? "" : ", ") + m + "::Traits";
  }
  return fill_template(templates::file_banner, {{"file", "models.hpp"},
                                                {"version", generator_version()},
                                                {"model_file", model_file_name},
                                                {"doc", "Every model of " + model_file_name + ", and their Traits as one type list."}}) +
         "#include <tuple>\n\n" + includes + "\nnamespace bipedgen::" + ns + " {\n\n" +
         "/// The Traits of every model, in the model file's order.\nusing Models = std::tuple<" + traits + ">;\n\n" +
         "}  // namespace bipedgen::" + ns + "\n";
}

}  // namespace bipedgen::codegen
