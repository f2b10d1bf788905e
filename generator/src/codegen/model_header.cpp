#include "bipedgen/codegen/model_header.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <map>

#include "bipedgen/codegen/constant_pool.hpp"
#include "bipedgen/codegen/cpp_expression.hpp"
#include "bipedgen/codegen/expression_dag.hpp"
#include "bipedgen/codegen/function_catalogue.hpp"
#include "bipedgen/codegen/header_templates.hpp"
#include "bipedgen/codegen/polynomial_emitter.hpp"
#include "bipedgen/common/input_error.hpp"
#include "bipedgen/expression_text.hpp"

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

class HeaderWriter {
 public:
  HeaderWriter(const RobotDescription& robot, const Mechanics& m, const HeaderOptions& o)
      : robot_(robot),
        m_(m),
        k_(m.kinematics),
        ring_(*m.kinematics.ring),
        options_(o),
        robot_ns_(robot_namespace(o.model_file_name)),
        catalogue_(model_functions(m)) {}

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
    std::string out = banner() + includes() + "namespace bipedgen::" + ns() + " {\n\n" + declarations() + zmp_split_declarations();
    if (!options_.plain) out += constants_struct() + constants_function();
    out += bodies + body_masses() + wrappers() + traits() + "}  // namespace bipedgen::" + ns() + "\n";
    return out;
  }

 private:
  [[nodiscard]] std::string model_name() const { return k_.model + (options_.plain ? "_plain" : ""); }
  [[nodiscard]] std::string ns() const { return robot_ns_ + "::" + model_name(); }
  [[nodiscard]] size_t n() const { return m_.dof(); }
  [[nodiscard]] std::string first_argument() const { return options_.plain ? "const Params<S>& p" : "const Constants<S>& k"; }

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
    return "#include <Eigen/Cholesky>\n#include <Eigen/Core>\n#include <array>\n#include <cmath>\n\n#include \"bipedgen/" + robot_ns_ +
           "/parameters.hpp\"\n\n";
  }

  template <class Items, class Name>
  static std::string quoted_names(const Items& items, Name&& name) {
    std::string out;
    for (const auto& item : items) out += (out.empty() ? "\"" : ", \"") + name(item) + "\"";
    return out;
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
        index_enum("point", "point's column in kPointNames order", k_.points, point));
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
        "  static constexpr const char* const* body_names = kBodyNames;\n"
        "  static constexpr const char* const* point_names = kPointNames;\n"
        "  /// x_zmp, zmp_moment and zmp_vertical_force (the model's origin is fixed to the ground).\n"
        "  static constexpr bool has_zmp = {2};\n"
        "  /// zmp_split on a balance coordinate.\n"
        "  static constexpr bool has_zmp_split = {3};\n"
        "  /// Points held on the ground in double support: <name>_position, _jacobian, _jacobian_dot_qd.\n"
        "  static constexpr int constraints = {4};\n"
        "  static constexpr std::array<const char*, constraints> constraint_names = {{{6}}};\n"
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
                          "  template <class S> static Constants<S> constants(const Params<S>& p) {{ return {0}::constants(p); }}\n",
                          model_name()));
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

  // ---- optimised ------------------------------------------------------------
  // The angles of this model's state, each a multiple of one coordinate.
  struct StateAngle {
    const BaseAngle* angle;
    size_t coordinate;
    ex scale;
  };
  [[nodiscard]] std::vector<StateAngle> state_angles() const {
    std::vector<StateAngle> out;
    for (const BaseAngle& a : ring_.angles()) {
      if (robot_.has_parameter(a.name)) continue;  // parameter angles live in the constants
      const Coordinate* coordinate = nullptr;
      for (const Coordinate& c : k_.q)
        if (a.in_coordinates.has(c.q)) coordinate = &c;
      if (coordinate == nullptr) continue;  // an angle of coordinates outside this model
      out.push_back({&a, static_cast<size_t>(coordinate - k_.q.data()), a.in_coordinates.diff(coordinate->q)});
    }
    return out;
  }

  int angle_node(Dag& dag, const StateAngle& a) {
    const int q = dag.leaf(fmt::format("q({})", a.coordinate));
    return a.scale == 1 ? q : dag.mul(to_node(dag, pool_.intern(a.scale, dag)), q);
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

  [[nodiscard]] std::string signature(const FunctionSpec& f, bool with_trig = false) const {
    std::string args = first_argument() + (with_trig ? ", const Trig<S>& tr" : "");
    // with the sines and cosines given, q may be needed for nothing else (e.g. G): no warning then
    for (const std::string& a : f.arguments) args += ", " + (with_trig && a == "const Vector<S>& q" ? "[[maybe_unused]] " + a : a);
    return fmt::format("template <class S>\n{} {}({})", f.return_type.empty() ? "void" : f.return_type, f.name, args);
  }

  std::string assemble(const FunctionSpec& f, const std::vector<std::string>& lines, const OpCount& ops, bool with_trig = false) {
    const std::string doc = with_trig ? f.doc + " (The sines and cosines from trig(k, q).)" : f.doc;
    std::string out = "/// " + doc + "\n" + ops_comment(ops) + signature(f, with_trig) + " {\n" +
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

  OptimisedFunction optimised_function(const FunctionSpec& f) {
    Dag dag;
    PolynomialEmitter emitter(dag, pool_, state_variables(dag));
    std::vector<Output> outputs;
    for (const auto& [target, value] : f.outputs) outputs.push_back({target, emitter.emit(value)});
    for (const auto& [target, fraction] : f.fractions) {
      outputs.push_back({target, dag.div(emitter.emit(fraction.first), emitter.emit(fraction.second))});
    }
    const EmittedBody body = emit_body(dag, outputs, "S");
    const TrigArguments trig = trig_arguments(dag);
    const EmittedBody given = emit_body(dag, outputs, "S", trig.names);
    return {assemble(f, body.lines, body.ops), assemble(f, with_named_trig(given, trig), given.ops, true)};
  }

  // Trig: sin and cos of each state angle, computed once by trig(k, q), and an overload of
  // every function above that takes it, so that several functions at one state (a Newton
  // step's position and Jacobian, the torques' dynamics and accelerations) share them.
  std::string trig_section() {
    const std::vector<StateAngle> angles = state_angles();
    std::string names;
    for (const StateAngle& a : angles) names += (names.empty() ? "" : ", ") + ("\"" + a.angle->name + "\"");
    Dag dag;
    std::vector<Output> outputs;
    for (size_t j = 0; j < angles.size(); ++j) {
      const int angle = angle_node(dag, angles[j]);
      outputs.push_back({fmt::format("out.s[{}]", j), dag.sin(angle)});
      outputs.push_back({fmt::format("out.c[{}]", j), dag.cos(angle)});
    }
    const EmittedBody body = emit_body(dag, outputs, "S");
    std::string out = fmt::format(
        "inline constexpr int kAngles = {};\n"
        "inline constexpr const char* kAngleNames[kAngles] = {{{}}};\n\n"
        "/// Sine and cosine of each angle of the state (kAngleNames order).\n"
        "template <class S>\nstruct Trig {{\n  S s[kAngles], c[kAngles];\n}};\n\n"
        "/// The state's sines and cosines, once.\n{}template <class S>\nTrig<S> trig(const Constants<S>& k, const Vector<S>& q) {{\n"
        "  using std::cos;\n  using std::sin;\n  Trig<S> out;\n",
        angles.size(), names, ops_comment(body.ops));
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
      if (robot_.has_parameter(a.name)) out += fmt::format("  const S s_{0} = sin(p.{0});\n  const S c_{0} = cos(p.{0});\n", a.name);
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
    std::string out = fill_template(templates::dynamics_wrappers, {{"first", first_argument()}, {"pass", options_.plain ? "p" : "k"}});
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
  ConstantPool pool_;
};

}  // namespace

std::string model_header(const RobotDescription& robot, const Mechanics& mechanics, const HeaderOptions& options) {
  return HeaderWriter(robot, mechanics, options).write();
}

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
             "namespace bipedgen::{0} {{\n\n"
             "/// The robot's parameters, the paper's symbols (SI units, radians).\n"
             "template <class S>\nstruct Params {{\n{1}}};\n\n"
             "inline constexpr int kParameters = {2};\n"
             "inline constexpr const char* kParameterNames[kParameters] = {{{3}}};\n"
             "/// mass, inertia, length and acceleration must be positive; angles are free.\n"
             "inline constexpr const char* kParameterKinds[kParameters] = {{{4}}};\n\n"
             "/// Params from a lookup by name, e.g. a parameter file: value_of(\"m1\").\n"
             "template <class S, class Lookup>\nParams<S> make_params(Lookup&& value_of) {{\n  Params<S> p;\n{5}  return p;\n}}\n\n"
             "}}  // namespace bipedgen::{0}\n",
             ns, params, robot.parameters.size(), names, kinds, setters);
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
