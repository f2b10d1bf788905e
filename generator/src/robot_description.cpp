#include "bipedgen/robot_description.hpp"

#include <algorithm>
#include <stdexcept>

namespace bipedgen {

const char* to_string(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::mass:
      return "mass";
    case ParameterKind::inertia:
      return "inertia";
    case ParameterKind::length:
      return "length";
    case ParameterKind::angle:
      return "angle";
    case ParameterKind::acceleration:
      return "acceleration";
  }
  return "?";
}

bool must_be_positive(ParameterKind kind) { return kind != ParameterKind::angle; }

const char* to_string(ContactShape shape) {
  switch (shape) {
    case ContactShape::point:
      return "point";
    case ContactShape::flat:
      return "flat";
    case ContactShape::rolling:
      return "rolling";
  }
  return "?";
}

namespace {
template <class T>
const T& find_named(const std::vector<T>& items, const std::string& name, const char* what) {
  auto it = std::find_if(items.begin(), items.end(), [&](const T& t) { return t.name == name; });
  if (it == items.end()) throw std::out_of_range(std::string("no ") + what + " named '" + name + "'");
  return *it;
}
}  // namespace

const Parameter& RobotDescription::parameter(const std::string& n) const { return find_named(parameters, n, "parameter"); }
const Coordinate& RobotDescription::coordinate(const std::string& n) const { return find_named(coordinates, n, "coordinate"); }
const Body& RobotDescription::body(const std::string& n) const { return find_named(bodies, n, "body"); }
const NamedPoint& RobotDescription::point(const std::string& n) const { return find_named(points, n, "point"); }
const ModelView& RobotDescription::model(const std::string& n) const { return find_named(models, n, "model"); }
const Contact& RobotDescription::contact(const std::string& n) const { return find_named(contacts, n, "contact"); }
const Vec2& RobotDescription::base_point(const ModelView& view) const { return point(contact(view.base).point).position; }

bool RobotDescription::has_parameter(const std::string& n) const {
  return std::any_of(parameters.begin(), parameters.end(), [&](const Parameter& p) { return p.name == n; });
}

bool RobotDescription::has_coordinate(const std::string& n) const {
  return std::any_of(coordinates.begin(), coordinates.end(), [&](const Coordinate& c) { return c.name == n; });
}

bool RobotDescription::has_point(const std::string& n) const {
  return std::any_of(points.begin(), points.end(), [&](const NamedPoint& p) { return p.name == n; });
}

GiNaC::symtab RobotDescription::symbols() const {
  GiNaC::symtab table;
  for (const Parameter& p : parameters) table[p.name] = p.symbol;
  for (const Coordinate& c : coordinates) {
    table[c.name] = c.q;
    table[c.name + "_dot"] = c.qd;
    table[c.name + "_ddot"] = c.qdd;
  }
  for (const DerivedAngle& a : derived_angles) table[a.name] = a.definition;
  return table;
}

TrigRing RobotDescription::ring() const {
  TrigRing ring;
  for (const DerivedAngle& a : derived_angles) {
    ring.add_angle(a.name, a.angle, a.definition, &coordinate(a.coordinate).q);
  }
  for (const Coordinate& c : coordinates) {
    if (c.is_angle) ring.add_angle(c.name, c.q, c.q);
  }
  for (const Parameter& p : parameters) {
    if (p.kind == ParameterKind::angle) ring.add_angle(p.name, p.symbol, p.symbol);
  }
  for (const Coordinate& c : base_coordinates) {
    if (c.is_angle) ring.add_angle(c.name, c.q, c.q);
  }
  return ring;
}

}  // namespace bipedgen
