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

// The largest model the generator takes on (the derivation's cost grows steeply with the
// coordinates: full_ss, 5 of them, takes 70 ms): checked while reading, before any algebra.
constexpr size_t kMaxParameters = 64, kMaxCoordinates = 16, kMaxModelCoordinates = 8, kMaxPoints = 64, kMaxBodies = 32, kMaxModels = 16,
                 kMaxExpressionLength = 400, kMaxExpressionDepth = 12;

void check_size(const YamlReader& in, const YAML::Node& n, const std::string& key, size_t limit, const char* what) {
  if (n.size() > limit) in.fail(key, n, fmt::format("{} {} asked for; the limit is {}", n.size(), what, limit));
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
    const int line = n.Mark().line + 1;
    const auto text = n.as<std::string>();
    if (text.size() > kMaxExpressionLength) {
      fail(key, n, fmt::format("an expression of {} characters; the limit is {}", text.size(), kMaxExpressionLength));
    }
    if (nesting(text) > kMaxExpressionDepth) {
      fail(key, n, fmt::format("parentheses nested {} deep; the limit is {}", nesting(text), kMaxExpressionDepth));
    }
    return parse_expression(text, table_, {file(), key, line});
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

  Vec2 point_spec(const YAML::Node& n, const std::string& key) {
    if (!n.IsMap()) fail(key, n, "expected {at: [x, y]}, {from: P, length: l, angle: a}, {from: P, offset: [dx, dy]} or {point: P}");
    if (n["point"]) return known_point(n["point"], join(key, "point"));
    if (n["at"]) return pair(n["at"], join(key, "at"));
    if (!n["from"]) fail(key, n, "a point needs 'at', 'point' or 'from'");
    const Vec2 base = known_point(n["from"], join(key, "from"));
    if (n["offset"]) {
      const Vec2 d = pair(n["offset"], join(key, "offset"));
      return {base[0] + d[0], base[1] + d[1]};
    }
    const GiNaC::ex l = expression(required(n, "length", key), join(key, "length"));
    const GiNaC::ex a = expression(required(n, "angle", key), join(key, "angle"));
    return {base[0] + l * GiNaC::sin(a), base[1] + l * GiNaC::cos(a)};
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
      robot_.points.push_back({name, point_spec(kv.second, key)});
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
      Body body{name,  expression(required(b, "mass", key), join(key, "mass")), 0,
                false, point_spec(required(b, "com", key), join(key, "com")),   0};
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
  void check_positive_constant(const GiNaC::ex& e, const std::string& key, const YAML::Node& n) {
    if (GiNaC::is_a<GiNaC::numeric>(e) && !(GiNaC::ex_to<GiNaC::numeric>(e) > 0)) {
      fail(key, n, "a mass must be positive, got " + to_text(e));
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
      if (!m.IsMap()) fail(key, m, "expected {coordinates, bodies, [origin, constraints, doc]}");
      check_size(*this, required(m, "coordinates", key), join(key, "coordinates"), kMaxModelCoordinates, "coordinates in one model");
      ModelView view{name,
                     m["doc"] ? m["doc"].as<std::string>() : "",
                     name_list(required(m, "coordinates", key), join(key, "coordinates")),
                     name_list(required(m, "bodies", key), join(key, "bodies")),
                     "",
                     {},
                     ""};
      for (size_t i = 0; i < view.coordinates.size(); ++i) {
        if (!table_.contains(view.coordinates[i]) || !is_coordinate(view.coordinates[i])) {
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
      robot_.models.push_back(view);
      check_view_dependencies(robot_.models.back(), key, m);
    }
  }

  [[nodiscard]] bool is_coordinate(const std::string& name) const {
    return std::ranges::any_of(robot_.coordinates, [&](const Coordinate& c) { return c.name == name; });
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
      if (!moves) {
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
