#include "bipedgen/model_file.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <set>

#include "bipedgen/common/input_error.hpp"
#include "bipedgen/common/yaml_reader.hpp"
#include "bipedgen/expression_parser.hpp"
#include "bipedgen/expression_text.hpp"

namespace bipedgen {
namespace {

// The largest model the generator takes on, checked while reading, before any algebra: a
// 20-link chain (20 coordinates, 4 parameters a link) within the time docs/model_file.md states.
constexpr size_t kMaxParameters = 256, kMaxCoordinates = 32, kMaxModelCoordinates = 20, kMaxPoints = 128, kMaxBodies = 64, kMaxModels = 16,
                 kMaxExpressionLength = 400, kMaxExpressionDepth = 12;

void check_size(const YamlReader& in, const YAML::Node& n, const std::string& key, size_t limit, const char* what) {
  if (n.size() > limit) in.fail(key, n, fmt::format("{} {} asked for; the limit is {}", n.size(), what, limit));
}

// Decimal literals as exact fractions ("0.2" -> "(2/10)", "1.5e-3" -> "(15/10000)"), so that the
// derivation stays exact and the emitted code holds rationals; names with digits (m1) untouched.
std::string exact_decimals(const std::string& text) {
  std::string out;
  size_t i = 0;
  const auto digit = [&](size_t at) { return at < text.size() && std::isdigit(static_cast<unsigned char>(text[at])) != 0; };
  while (i < text.size()) {
    const bool starts =
        (digit(i) || (text[i] == '.' && digit(i + 1))) &&
        (i == 0 || (std::isalnum(static_cast<unsigned char>(text[i - 1])) == 0 && text[i - 1] != '_' && text[i - 1] != '.'));
    if (!starts) {
      out += text[i++];
      continue;
    }
    std::string mantissa;
    long long scale = 0;
    while (digit(i)) mantissa += text[i++];
    if (i < text.size() && text[i] == '.') {
      ++i;
      while (digit(i)) {
        mantissa += text[i++];
        --scale;
      }
    }
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E') &&
        (digit(i + 1) || ((text[i + 1] == '-' || text[i + 1] == '+') && digit(i + 2)))) {
      ++i;
      const bool negative = text[i] == '-';
      if (text[i] == '-' || text[i] == '+') ++i;
      long long exponent = 0;
      while (digit(i) && exponent < 1000) exponent = 10 * exponent + (text[i++] - '0');
      while (digit(i)) ++i;
      scale += negative ? -exponent : exponent;
    }
    if (scale == 0) {
      out += mantissa;
    } else if (scale > 0 && scale < 400) {
      out += "(" + mantissa + std::string(static_cast<size_t>(scale), '0') + ")";
    } else if (scale < 0 && scale > -400) {
      out += "(" + mantissa + "/1" + std::string(static_cast<size_t>(-scale), '0') + ")";
    } else {
      out += mantissa + "e" + std::to_string(scale);  // left to the parser, which refuses what it cannot hold
    }
  }
  return out;
}

// Parenthesis nesting of an expression's text.
size_t nesting(const std::string& text) {
  size_t depth = 0, deepest = 0;
  for (const char c : text) {
    if (c == '(') deepest = std::max(deepest, ++depth);
    if (c == ')' && depth > 0) --depth;
  }
  return deepest;
}

// Reads one model file; keeps the file name and the symbol table so that
// every message can name the file, the key path and the line.
class ModelReader : YamlReader {
 public:
  explicit ModelReader(std::string file) : YamlReader(std::move(file)) {}

  RobotDescription read(const YAML::Node& root) {
    if (!root.IsMap()) fail("", root, "the model file must be a YAML mapping");
    only_keys(root, {"name", "gravity", "parameters", "coordinates", "derived_angles", "points", "bodies", "models", "contacts", "legs",
                     "actuated", "limits", "parameter_constraints"});
    robot_.file = file();
    robot_.name = scalar(root, "name", "");
    read_parameters(required(root, "parameters", ""));
    robot_.gravity = scalar(root, "gravity", "");
    check_gravity(root["gravity"]);
    read_coordinates(required(root, "coordinates", ""));
    if (root["derived_angles"]) read_derived_angles(root["derived_angles"]);
    read_points(required(root, "points", ""));
    read_bodies(required(root, "bodies", ""));
    read_models(required(root, "models", ""));
    if (root["contacts"]) read_contacts(root["contacts"]);
    check_floating_bases(root["models"]);
    if (root["legs"]) read_legs(root["legs"]);
    if (root["actuated"]) read_actuated(root["actuated"]);
    if (root["limits"]) robot_.limits = inequalities(root["limits"], "limits", true);
    if (root["parameter_constraints"])
      robot_.parameter_constraints = inequalities(root["parameter_constraints"], "parameter_constraints", false);
    return robot_;
  }

 private:
  std::vector<std::string> name_list(const YAML::Node& n, const std::string& key) {
    if (!n.IsSequence()) fail(key, n, "expected a list of names");
    std::vector<std::string> names;
    for (const YAML::Node& item : n) {
      if (!item.IsScalar()) fail(key, item, "expected a name");
      names.push_back(item.as<std::string>());
    }
    return names;
  }

  GiNaC::ex expression(const YAML::Node& n, const std::string& key) {
    if (!n.IsScalar()) fail(key, n, "expected an expression");
    return expression_text(n.as<std::string>(), key, n);
  }

  // An expression's text (a whole node's, or one side of an inequality), bounded before parsing.
  GiNaC::ex expression_text(const std::string& text, const std::string& key, const YAML::Node& n) {
    if (text.size() > kMaxExpressionLength) {
      fail(key, n, fmt::format("an expression of {} characters; the limit is {}", text.size(), kMaxExpressionLength));
    }
    if (nesting(text) > kMaxExpressionDepth) {
      fail(key, n, fmt::format("parentheses nested {} deep; the limit is {}", nesting(text), kMaxExpressionDepth));
    }
    return parse_expression(exact_decimals(text), table_, {file(), key, n.Mark().line + 1});
  }

  // Every name becomes a C++ identifier in the emitted headers (a Params member, an index
  // constant, a namespace): letters, digits and '_', not starting with a digit or '_'.
  void check_identifier(const std::string& name, const std::string& key, const YAML::Node& n) const {
    const bool ok =
        !name.empty() && std::isalpha(static_cast<unsigned char>(name[0])) != 0 &&
        std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; });
    if (!ok) fail(key, n, "the name '" + name + "' must be an identifier (letters, digits, '_'; a letter first): it names C++ code");
  }

  void check_unique(const std::string& name, const std::string& key, const YAML::Node& n) {
    check_identifier(name, key, n);
    if (!names_.insert(name).second) fail(key, n, "the name '" + name + "' is already defined");
  }

  void check_gravity(const YAML::Node& n) {
    if (!robot_.has_parameter(robot_.gravity)) {
      fail("gravity", n, "'" + robot_.gravity + "' is not a parameter");
    }
  }

  void read_parameters(const YAML::Node& n) {
    if (!n.IsMap() || n.size() == 0) fail("parameters", n, "expected a non-empty mapping of parameters");
    check_size(*this, n, "parameters", kMaxParameters, "parameters");
    for (const auto& kv : n) {
      const auto name = kv.first.as<std::string>();
      const std::string key = join("parameters", name);
      check_unique(name, key, kv.first);
      const ParameterKind k = parameter_kind(kv.second, key);
      const std::string doc = kv.second["doc"] ? kv.second["doc"].as<std::string>() : "";
      robot_.parameters.push_back({name, k, GiNaC::symbol(name), doc});
      table_[name] = robot_.parameters.back().symbol;
    }
  }

  void read_coordinates(const YAML::Node& n) {
    if (!n.IsMap() || n.size() == 0) fail("coordinates", n, "expected a non-empty mapping of coordinates");
    check_size(*this, n, "coordinates", kMaxCoordinates, "coordinates");
    for (const auto& kv : n) {
      const auto name = kv.first.as<std::string>();
      const std::string key = join("coordinates", name);
      check_unique(name, key, kv.first);
      const std::string kind = scalar(kv.second, "kind", key);
      if (kind != "angle" && kind != "length") {
        fail(join(key, "kind"), kv.second["kind"], "a coordinate is an 'angle' or a 'length', not '" + kind + "'");
      }
      const std::string doc = kv.second["doc"] ? kv.second["doc"].as<std::string>() : "";
      robot_.coordinates.push_back(
          {name, kind == "angle", GiNaC::symbol(name), GiNaC::symbol(name + "_dot"), GiNaC::symbol(name + "_ddot"), doc});
      const Coordinate& c = robot_.coordinates.back();
      table_[name] = c.q;
    }
  }

  void read_derived_angles(const YAML::Node& n) {
    if (!n.IsMap()) fail("derived_angles", n, "expected a mapping name: expression");
    for (const auto& kv : n) {
      const auto name = kv.first.as<std::string>();
      const std::string key = join("derived_angles", name);
      check_unique(name, key, kv.first);
      const GiNaC::ex def = expression(kv.second, key);
      // must be k * coordinate, k a parameter-only factor
      std::string coordinate;
      for (const Coordinate& c : robot_.coordinates) {
        if (!def.has(c.q)) continue;
        if (!coordinate.empty()) fail(key, kv.second, "a derived angle may depend on one coordinate only");
        coordinate = c.name;
      }
      if (coordinate.empty()) fail(key, kv.second, "a derived angle must depend on a coordinate");
      const GiNaC::symbol& q = robot_.coordinate(coordinate).q;
      if (!(def - def.diff(q) * q).expand().is_zero() || def.diff(q).has(q)) {
        fail(key, kv.second, "a derived angle must be a constant multiple of its coordinate");
      }
      robot_.derived_angles.push_back({name, GiNaC::symbol(name), def, coordinate});
      table_[name] = def;
    }
  }

  // A point's definition: its position and how it was built (for the MJCF writer).
  std::pair<Vec2, PointSpec> point_spec(const YAML::Node& n, const std::string& key) {
    if (!n.IsMap()) fail(key, n, "expected {at: [x, y]}, {from: P, length: l, angle: a}, {from: P, offset: [dx, dy]} or {point: P}");
    PointSpec spec;
    if (n["point"]) {
      spec.kind = PointSpec::Kind::same;
      spec.from = n["point"].IsScalar() ? n["point"].as<std::string>() : "";
      return {known_point(n["point"], join(key, "point")), spec};
    }
    if (n["at"]) {
      spec.offset = pair(n["at"], join(key, "at"));
      return {spec.offset, spec};
    }
    if (!n["from"]) fail(key, n, "a point needs 'at', 'point' or 'from'");
    const Vec2 base = known_point(n["from"], join(key, "from"));
    spec.from = n["from"].as<std::string>();
    if (n["offset"]) {
      spec.kind = PointSpec::Kind::offset;
      spec.offset = pair(n["offset"], join(key, "offset"));
      return {{base[0] + spec.offset[0], base[1] + spec.offset[1]}, spec};
    }
    spec.kind = PointSpec::Kind::along;
    spec.length = expression(required(n, "length", key), join(key, "length"));
    spec.angle = expression(required(n, "angle", key), join(key, "angle"));
    return {{base[0] + spec.length * GiNaC::sin(spec.angle), base[1] + spec.length * GiNaC::cos(spec.angle)}, spec};
  }

  Vec2 known_point(const YAML::Node& n, const std::string& key) {
    if (!n.IsScalar()) fail(key, n, "expected a point name");
    const auto name = n.as<std::string>();
    for (const NamedPoint& p : robot_.points) {
      if (p.name == name) return p.position;
    }
    fail(key, n, "unknown point '" + name + "' (points must be defined before use)");
  }

  Vec2 pair(const YAML::Node& n, const std::string& key) {
    if (!n.IsSequence() || n.size() != 2) fail(key, n, "expected two expressions [x, y]");
    return {expression(n[0], key + "[0]"), expression(n[1], key + "[1]")};
  }

  void read_points(const YAML::Node& n) {
    if (!n.IsMap()) fail("points", n, "expected a mapping of points");
    check_size(*this, n, "points", kMaxPoints, "points");
    for (const auto& kv : n) {
      const auto name = kv.first.as<std::string>();
      const std::string key = join("points", name);
      check_unique(name, key, kv.first);
      auto [position, spec] = point_spec(kv.second, key);
      robot_.points.push_back({name, position, spec});
    }
  }

  void read_bodies(const YAML::Node& n) {
    if (!n.IsMap() || n.size() == 0) fail("bodies", n, "expected a non-empty mapping of bodies");
    check_size(*this, n, "bodies", kMaxBodies, "bodies");
    for (const auto& kv : n) {
      const auto name = kv.first.as<std::string>();
      const std::string key = join("bodies", name);
      check_unique(name, key, kv.first);
      const YAML::Node& b = kv.second;
      if (!b.IsMap()) fail(key, b, "expected {mass, com, [inertia, angle]}");
      auto [com, com_spec] = point_spec(required(b, "com", key), join(key, "com"));
      Body body{name, expression(required(b, "mass", key), join(key, "mass")), 0, false, com, 0, com_spec};
      if (b["inertia"]) {
        body.inertia = expression(b["inertia"], join(key, "inertia"));
        body.angle = expression(required(b, "angle", key), join(key, "angle"));
        body.rotates = true;
      } else if (b["angle"]) {
        body.angle = expression(b["angle"], join(key, "angle"));
        body.rotates = true;
      }
      check_positive_constant(body.mass, join(key, "mass"), b["mass"]);
      robot_.bodies.push_back(body);
    }
  }

  // A literal number given as a mass must be positive (symbols are checked
  // when a parameter file gives them values).
  void check_positive_constant(const GiNaC::ex& e, const std::string& key, const YAML::Node& n, const std::string& what = "a mass") {
    if (GiNaC::is_a<GiNaC::numeric>(e) && !(GiNaC::ex_to<GiNaC::numeric>(e) > 0)) {
      fail(key, n, what + " must be positive, got " + to_text(e));
    }
  }

  void read_models(const YAML::Node& n) {
    if (!n.IsMap() || n.size() == 0) fail("models", n, "expected a non-empty mapping of models");
    check_size(*this, n, "models", kMaxModels, "models");
    for (const auto& kv : n) {
      const auto name = kv.first.as<std::string>();
      const std::string key = join("models", name);
      check_identifier(name, key, kv.first);
      const YAML::Node& m = kv.second;
      if (!m.IsMap()) fail(key, m, "expected {coordinates, bodies, [origin, constraints, balance, base, base_pitch, doc]}");
      only_keys(m, {"doc", "coordinates", "bodies", "origin", "constraints", "balance", "base", "base_pitch"}, key);
      check_size(*this, required(m, "coordinates", key), join(key, "coordinates"), kMaxModelCoordinates, "coordinates in one model");
      ModelView view{name,
                     m["doc"] ? m["doc"].as<std::string>() : "",
                     name_list(required(m, "coordinates", key), join(key, "coordinates")),
                     name_list(required(m, "bodies", key), join(key, "bodies")),
                     "",
                     {},
                     "",
                     ""};
      for (size_t i = 0; i < view.coordinates.size(); ++i) {
        if (!table_.contains(view.coordinates[i]) || !robot_.has_coordinate(view.coordinates[i])) {
          fail(join(key, "coordinates"), m["coordinates"][i], "unknown coordinate '" + view.coordinates[i] + "'");
        }
      }
      for (size_t i = 0; i < view.bodies.size(); ++i) {
        if (!is_body(view.bodies[i])) fail(join(key, "bodies"), m["bodies"][i], "unknown body '" + view.bodies[i] + "'");
      }
      if (m["origin"]) {
        view.origin = m["origin"].as<std::string>();
        known_point(m["origin"], join(key, "origin"));
      }
      if (m["constraints"]) {
        view.constraints = name_list(m["constraints"], join(key, "constraints"));
        for (size_t i = 0; i < view.constraints.size(); ++i) {
          known_point(m["constraints"][i], join(key, "constraints"));
        }
      }
      if (m["balance"]) {
        view.balance = m["balance"].as<std::string>();
        if (std::find(view.coordinates.begin(), view.coordinates.end(), view.balance) == view.coordinates.end() ||
            !robot_.coordinate(view.balance).is_angle) {
          fail(join(key, "balance"), m["balance"], "'" + view.balance + "' is not an angle coordinate of model '" + name + "'");
        }
      }
      if (m["base"]) {
        if (m["origin"]) fail(join(key, "base"), m["base"], "a floating view ('base') has no fixed 'origin'");
        view.base = scalar(m, "base", key);
        add_base_coordinates(m["base"], join(key, "base"));
      }
      if (m["base_pitch"]) {
        if (!m["base"]) fail(join(key, "base_pitch"), m["base_pitch"], "'base_pitch' belongs to a floating view ('base')");
        bool pitch = true;
        if (!m["base_pitch"].IsScalar() || !YAML::convert<bool>::decode(m["base_pitch"], pitch)) {
          fail(join(key, "base_pitch"), m["base_pitch"], "expected true or false");
        }
        view.base_pitch = pitch;
      }
      robot_.models.push_back(view);
      check_view_dependencies(robot_.models.back(), key, m);
    }
  }

  // base_x, base_y, base_pitch: one set shared by every floating view, named nowhere else.
  void add_base_coordinates(const YAML::Node& n, const std::string& key) {
    if (!robot_.base_coordinates.empty()) return;
    for (const char* name : {"base_x", "base_y", "base_pitch"}) {
      if (names_.contains(name))
        fail(key, n, std::string("'") + name + "' is already defined: a floating view's base coordinates are base_x, base_y, base_pitch");
      const std::string s = name;
      robot_.base_coordinates.push_back({s, s == "base_pitch", GiNaC::symbol(s), GiNaC::symbol(s + "_dot"), GiNaC::symbol(s + "_ddot"),
                                         s == "base_pitch" ? "pitch of the free base" : "position of the free base"});
    }
  }

  // A floating view's base is a contact (read after the models) whose point does not move in the
  // model file's ground frame: the free base turns about it.
  void check_floating_bases(const YAML::Node& models) {
    for (const ModelView& view : robot_.models) {
      if (view.base.empty()) continue;
      const YAML::Node n = models[view.name]["base"];
      const std::string key = join(join("models", view.name), "base");
      const auto contact = std::ranges::find_if(robot_.contacts, [&](const Contact& c) { return c.name == view.base; });
      if (contact == robot_.contacts.end()) fail(key, n, "'" + view.base + "' is not a contact");
      const Vec2& at = robot_.point(contact->point).position;
      if (!parameters_only(at[0]) || !parameters_only(at[1])) {
        fail(key, n, "the base contact's point '" + contact->point + "' moves with the coordinates: a free base needs a fixed one");
      }
    }
  }

  // ---- walking roles ---------------------------------------------------------
  // True when e holds no coordinate (a parameter expression or a number); rates and
  // accelerations are no names in a model file, so its parser refuses them already.
  [[nodiscard]] bool parameters_only(const GiNaC::ex& e) const {
    return std::ranges::none_of(robot_.coordinates, [&](const Coordinate& c) { return e.has(c.q); });
  }

  GiNaC::ex parameter_expression(const YAML::Node& n, const std::string& key) {
    const GiNaC::ex e = expression(n, key);
    if (!parameters_only(e)) fail(key, n, "expected an expression in the parameters only, got " + to_text(e));
    return e;
  }

  // contacts: {name: {point: P, shape: point} | {point: P, flat: {length, offset}} | {point: P, rolling: {radius, coordinate, length}}}
  void read_contacts(const YAML::Node& n) {
    if (!n.IsMap() || n.size() == 0) fail("contacts", n, "expected a mapping of contacts");
    for (const auto& kv : n) {
      const auto name = kv.first.as<std::string>();
      const std::string key = join("contacts", name);
      check_identifier(name, key, kv.first);  // contacts have names of their own (often their point's)
      const YAML::Node& c = kv.second;
      if (!c.IsMap()) fail(key, c, "expected {point: P, shape: point}, {point: P, flat: {...}} or {point: P, rolling: {...}}");
      only_keys(c, {"point", "shape", "flat", "rolling", "doc"}, key);
      Contact contact;
      contact.name = name;
      contact.point = scalar(c, "point", key);
      if (!robot_.has_point(contact.point)) fail(join(key, "point"), c["point"], "unknown point '" + contact.point + "'");
      const int shapes = (c["shape"] ? 1 : 0) + (c["flat"] ? 1 : 0) + (c["rolling"] ? 1 : 0);
      if (shapes != 1)
        fail(key, c, "a contact has one shape: 'shape: point', 'flat: {length, offset}' or 'rolling: {radius, coordinate, length}'");
      if (c["shape"] && scalar(c, "shape", key) != "point") {
        fail(join(key, "shape"), c["shape"], "'shape' names a point contact ('shape: point'); a sole is 'flat: {...}' or 'rolling: {...}'");
      }
      if (c["flat"]) read_flat(c["flat"], join(key, "flat"), contact);
      if (c["rolling"]) read_rolling(c["rolling"], join(key, "rolling"), contact);
      robot_.contacts.push_back(contact);
    }
  }

  void read_flat(const YAML::Node& n, const std::string& key, Contact& contact) {
    if (!n.IsMap()) fail(key, n, "expected {length: L, offset: o}");
    only_keys(n, {"length", "offset"}, key);
    contact.shape = ContactShape::flat;
    contact.length = parameter_expression(required(n, "length", key), join(key, "length"));
    check_positive_constant(contact.length, join(key, "length"), n["length"], "a sole's length");
    if (n["offset"]) contact.offset = parameter_expression(n["offset"], join(key, "offset"));
  }

  // The rolling foot (d = R theta): the coordinate d must have a derived angle d / radius.
  void read_rolling(const YAML::Node& n, const std::string& key, Contact& contact) {
    if (!n.IsMap()) fail(key, n, "expected {radius: R, coordinate: d, length: L}");
    only_keys(n, {"radius", "coordinate", "length"}, key);
    contact.shape = ContactShape::rolling;
    contact.radius = parameter_expression(required(n, "radius", key), join(key, "radius"));
    contact.length = parameter_expression(required(n, "length", key), join(key, "length"));
    check_positive_constant(contact.length, join(key, "length"), n["length"], "a sole's length");
    contact.coordinate = scalar(n, "coordinate", key);
    if (!robot_.has_coordinate(contact.coordinate) || robot_.coordinate(contact.coordinate).is_angle) {
      fail(join(key, "coordinate"), n["coordinate"], "'" + contact.coordinate + "' is not a length coordinate");
    }
    const GiNaC::symbol& d = robot_.coordinate(contact.coordinate).q;
    const bool rolls = std::ranges::any_of(robot_.derived_angles, [&](const DerivedAngle& a) {
      return a.coordinate == contact.coordinate && (a.definition * contact.radius - d).normal().is_zero();
    });
    if (!rolls) {
      fail(join(key, "coordinate"), n["coordinate"],
           "no derived angle is " + contact.coordinate + "/(" + to_text(contact.radius) + "): rolling needs d = radius * theta");
    }
  }

  // legs: {stance: C, swing: C, swap: {coordinate: +-coordinate + offset, ...}}
  void read_legs(const YAML::Node& n) {
    if (!n.IsMap()) fail("legs", n, "expected {stance, swing, swap}");
    only_keys(n, {"stance", "swing", "swap"}, "legs");
    Legs legs{scalar(n, "stance", "legs"), scalar(n, "swing", "legs"), {}};
    for (const char* role : {"stance", "swing"}) {
      const std::string name = n[role].as<std::string>();
      if (std::ranges::none_of(robot_.contacts, [&](const Contact& c) { return c.name == name; })) {
        fail(join("legs", role), n[role], "'" + name + "' is not a contact");
      }
    }
    if (legs.stance == legs.swing) fail("legs.swing", n["swing"], "the swing contact must differ from the stance contact");
    const YAML::Node swap = required(n, "swap", "legs");
    if (!swap.IsMap()) fail("legs.swap", swap, "expected a mapping coordinate: expression, one per coordinate");
    std::set<std::string> sources;
    for (const Coordinate& target : robot_.coordinates) {
      const std::string key = join("legs.swap", target.name);
      if (!swap[target.name]) fail("legs.swap", swap, "no entry for coordinate '" + target.name + "' (the swap maps every coordinate)");
      legs.swap.push_back(swap_entry(swap[target.name], key, target.name));
      if (!sources.insert(legs.swap.back().source).second) {
        fail(key, swap[target.name],
             "'" + legs.swap.back().source + "' is already the source of another coordinate: the swap is a permutation");
      }
    }
    if (swap.size() != robot_.coordinates.size()) fail("legs.swap", swap, "an entry for something that is not a coordinate");
    robot_.legs = legs;
  }

  SwapEntry swap_entry(const YAML::Node& n, const std::string& key, const std::string& target) {
    const GiNaC::ex e = expression(n, key);
    SwapEntry entry{target, "", 1, 0};
    for (const Coordinate& c : robot_.coordinates) {
      const GiNaC::ex k = e.diff(c.q);
      if (k.is_zero()) continue;
      if (!entry.source.empty() || !(k == 1 || k == -1)) {
        fail(key, n, "expected +-coordinate + offset (a permutation with signs or offsets), got " + to_text(e));
      }
      entry.source = c.name;
      entry.sign = k == 1 ? 1 : -1;
    }
    if (entry.source.empty()) fail(key, n, "names no coordinate: expected +-coordinate + offset");
    entry.offset = (e - entry.sign * robot_.coordinate(entry.source).q).expand();
    if (!parameters_only(entry.offset)) fail(key, n, "the offset must be an expression in the parameters, got " + to_text(entry.offset));
    return entry;
  }

  void read_actuated(const YAML::Node& n) {
    const std::vector<std::string> names = name_list(n, "actuated");
    for (size_t i = 0; i < names.size(); ++i) {
      if (!robot_.has_coordinate(names[i])) fail("actuated", n[i], "unknown coordinate '" + names[i] + "'");
      if (std::count(names.begin(), names.end(), names[i]) > 1) fail("actuated", n[i], "'" + names[i] + "' is listed twice");
    }
    for (const Coordinate& c : robot_.coordinates) {
      if (std::ranges::find(names, c.name) != names.end()) robot_.actuated.push_back(c.name);
    }
  }

  // {name: "a >= b"} or {name: {holds: "a <= b", doc: ...}}: value = a - b (or b - a) >= 0.
  std::vector<Inequality> inequalities(const YAML::Node& n, const std::string& section, bool coordinates_allowed) {
    if (!n.IsMap()) fail(section, n, "expected a mapping name: \"expression >= expression\"");
    std::vector<Inequality> out;
    for (const auto& kv : n) {
      const auto name = kv.first.as<std::string>();
      const std::string key = join(section, name);
      check_identifier(name, key, kv.first);
      const YAML::Node text_node = kv.second.IsMap() ? required(kv.second, "holds", key) : kv.second;
      if (kv.second.IsMap()) only_keys(kv.second, {"holds", "doc"}, key);
      if (!text_node.IsScalar()) fail(key, text_node, "expected \"expression >= expression\" or \"expression <= expression\"");
      const auto text = text_node.as<std::string>();
      const size_t ge = text.find(">="), le = text.find("<=");
      if ((ge == std::string::npos) == (le == std::string::npos) ||
          text.find(ge != std::string::npos ? ">=" : "<=", std::min(ge, le) + 2) != std::string::npos) {
        fail(key, text_node, "expected one '>=' or '<=' between two expressions, got '" + text + "'");
      }
      const size_t at = std::min(ge, le);
      const GiNaC::ex lhs = expression_text(text.substr(0, at), key, text_node), rhs = expression_text(text.substr(at + 2), key, text_node);
      const GiNaC::ex value = (ge != std::string::npos ? lhs - rhs : rhs - lhs);
      if (!coordinates_allowed && !parameters_only(value)) fail(key, text_node, "a parameter constraint names parameters only");
      if (coordinates_allowed && parameters_only(value))
        fail(key, text_node, "a limit names a coordinate (a parameter-only one belongs in parameter_constraints)");
      const std::string doc = kv.second.IsMap() && kv.second["doc"] ? kv.second["doc"].as<std::string>() : "";
      out.push_back({name, value, text, doc});
    }
    return out;
  }

  [[nodiscard]] bool is_body(const std::string& name) const {
    return std::ranges::any_of(robot_.bodies, [&](const Body& b) { return b.name == name; });
  }

  [[nodiscard]] ParameterKind parameter_kind(const YAML::Node& parameter, const std::string& key) const {
    const std::string kind = scalar(parameter, "kind", key);
    if (kind == "mass") return ParameterKind::mass;
    if (kind == "inertia") return ParameterKind::inertia;
    if (kind == "length") return ParameterKind::length;
    if (kind == "angle") return ParameterKind::angle;
    if (kind == "acceleration") return ParameterKind::acceleration;
    fail(join(key, "kind"), parameter["kind"], "unknown kind '" + kind + "' (mass, inertia, length, angle, acceleration)");
  }

  // Each body of a view must move with the view's coordinates and with
  // nothing else (after the origin point is subtracted).
  void check_view_dependencies(const ModelView& view, const std::string& key, const YAML::Node& m) {
    const Vec2 origin = view.origin.empty() ? Vec2{0, 0} : robot_.point(view.origin).position;
    for (size_t i = 0; i < view.bodies.size(); ++i) {
      const Body& b = robot_.body(view.bodies[i]);
      const GiNaC::ex x = (b.com[0] - origin[0]).expand();
      const GiNaC::ex y = (b.com[1] - origin[1]).expand();
      bool moves = false;
      for (const Coordinate& c : robot_.coordinates) {
        const bool in_view = std::find(view.coordinates.begin(), view.coordinates.end(), c.name) != view.coordinates.end();
        const bool depends = x.has(c.q) || y.has(c.q) || b.angle.has(c.q);
        if (depends && !in_view) {
          fail(join(key, "bodies"), m["bodies"][i],
               "body '" + b.name + "' depends on coordinate '" + c.name + "', which is not a coordinate of model '" + view.name + "'");
        }
        moves = moves || depends;
      }
      if (!moves && view.base.empty()) {  // on a free base, every body moves
        fail(join(key, "bodies"), m["bodies"][i], "body '" + b.name + "' depends on no coordinate of model '" + view.name + "'");
      }
    }
  }

  RobotDescription robot_;
  GiNaC::symtab table_;
  std::set<std::string> names_;
};

}  // namespace

RobotDescription parse_robot(const std::string& yaml_text, const std::string& name) {
  return read_yaml(yaml_text, name, [&](const YAML::Node& root) { return ModelReader(name).read(root); });
}

RobotDescription load_robot(const std::string& path) { return parse_robot(read_text_file(path, "model file"), path); }

}  // namespace bipedgen
