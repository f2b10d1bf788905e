#pragma once
// The robot as data: parameters, coordinates, derived angles, points, bodies
// and the model views (which bodies and coordinates each dynamic model uses).
// Geometry is defined once; stance_torso, swing and full_ss are views of it.
#include <ginac/ginac.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "bipedgen/trig_ring.hpp"

namespace bipedgen {

using Vec2 = std::array<GiNaC::ex, 2>;

enum class ParameterKind { mass, inertia, length, angle, acceleration };
const char* to_string(ParameterKind kind);
// Masses, inertias, lengths and gravity must be positive; angles are free.
bool must_be_positive(ParameterKind kind);

struct Parameter {
  std::string name;
  ParameterKind kind;
  GiNaC::symbol symbol;
  std::string doc;
};

struct Coordinate {
  std::string name;
  bool is_angle;
  GiNaC::symbol q, qd, qdd;  // q, q', q'' (named name, name_dot, name_ddot)
  std::string doc;
};

struct DerivedAngle {  // e.g. th1L = d1L / R, the rolling constraint (1)
  std::string name;
  GiNaC::symbol angle;
  GiNaC::ex definition;  // in coordinates and parameters
  std::string coordinate;
};

// How a point was defined (the chain's structure, which the MJCF writer turns into bodies and
// joints): at [x, y] in the ground frame, from a point by a length along an absolute angle, from a
// point by a ground-aligned offset, or another point itself.
struct PointSpec {
  enum class Kind { at, along, offset, same };
  Kind kind = Kind::at;
  std::string from;              // the base point (along, offset, same)
  GiNaC::ex length, angle;       // along: from + length (sin angle, cos angle)
  Vec2 offset{GiNaC::ex(0), 0};  // at, offset: the ground-aligned vector
};

struct NamedPoint {
  std::string name;
  Vec2 position;  // functions of coordinates (sin/cos allowed)
  PointSpec spec;
};

struct Body {
  std::string name;
  GiNaC::ex mass;
  GiNaC::ex inertia;  // 0 for a point mass
  bool rotates;       // has an absolute angle (and so rotational energy)
  Vec2 com;
  GiNaC::ex angle;  // absolute angle from the vertical (0 if !rotates)
  PointSpec com_spec;
};

// A named point that touches the ground, and its shape.
enum class ContactShape { point, flat, rolling };
const char* to_string(ContactShape shape);
struct Contact {
  std::string name;
  std::string point;  // the named point on the ground (a flat or rolling sole's reference point)
  ContactShape shape = ContactShape::point;
  GiNaC::ex length = 0;    // flat, rolling: the sole's length (parameters only)
  GiNaC::ex offset = 0;    // flat: the sole centre's x offset from the point
  GiNaC::ex radius = 0;    // rolling: d = radius * theta
  std::string coordinate;  // rolling: the coordinate d that rolls
};

// One coordinate of the next step's start, from the state at touch-down: sign * source + offset.
struct SwapEntry {
  std::string target, source;
  int sign = 1;
  GiNaC::ex offset = 0;  // parameters only
};

// The stance/swing pairing of two contacts and the leg-swap map (one entry per coordinate, in
// coordinate order; the sources a permutation of the coordinates).
struct Legs {
  std::string stance, swing;
  std::vector<SwapEntry> swap;
};

// value >= 0 must hold: a joint limit (in coordinates and parameters) or a parameter constraint.
struct Inequality {
  std::string name;
  GiNaC::ex value;
  std::string text;  // as written, e.g. "beta + th1L - th2L >= 0"
  std::string doc;
};

struct ModelView {
  std::string name;
  std::string doc;
  std::vector<std::string> coordinates;
  std::vector<std::string> bodies;
  std::string origin;                    // point held fixed (positions relative to it), or ""
  std::vector<std::string> constraints;  // points that must stay on the ground (double support)
  std::string balance;                   // coordinate that balances the ZMP (the torso), or ""
  // The floating view's free base: a contact whose point is held by base_x, base_y, base_pitch
  // (RobotDescription::base_coordinates, before the view's own), or "" for a view on the ground.
  std::string base;
  // false (the model file's `base_pitch: false`): the free base only slides (base_x, base_y), for a
  // point foot whose leg's absolute angle already turns the robot about it (the compass gait).
  bool base_pitch = true;
};

struct RobotDescription {
  std::string file;
  std::string name;
  std::string gravity;  // name of the gravity parameter
  std::vector<Parameter> parameters;
  std::vector<Coordinate> coordinates;
  std::vector<DerivedAngle> derived_angles;
  std::vector<NamedPoint> points;
  std::vector<Body> bodies;
  std::vector<ModelView> models;
  // walking roles (all optional)
  std::vector<Contact> contacts;
  std::optional<Legs> legs;
  std::vector<std::string> actuated;  // coordinates with a motor, in coordinate order
  std::vector<Inequality> limits;
  std::vector<Inequality> parameter_constraints;
  // base_x, base_y, base_pitch: the free base of the floating views (empty when there is none);
  // no model file expression names them.
  std::vector<Coordinate> base_coordinates;

  [[nodiscard]] const Parameter& parameter(const std::string& name) const;
  [[nodiscard]] const Coordinate& coordinate(const std::string& name) const;
  [[nodiscard]] const Body& body(const std::string& name) const;
  [[nodiscard]] const NamedPoint& point(const std::string& name) const;
  [[nodiscard]] const ModelView& model(const std::string& name) const;
  [[nodiscard]] bool has_parameter(const std::string& name) const;
  [[nodiscard]] bool has_coordinate(const std::string& name) const;
  [[nodiscard]] bool has_point(const std::string& name) const;
  [[nodiscard]] const Contact& contact(const std::string& name) const;
  // A floating view's base point: its base contact's point, in the model file's frame.
  [[nodiscard]] const Vec2& base_point(const ModelView& view) const;

  // Name -> expression: parameters, coordinates with _dot/_ddot, and derived
  // angles (th1L -> d1L/R), for parsing expressions against this robot.
  [[nodiscard]] GiNaC::symtab symbols() const;
  // The trigonometric ring of this robot: base angles are the derived angles,
  // the angle coordinates and the angle parameters, in file order.
  [[nodiscard]] TrigRing ring() const;
};

}  // namespace bipedgen
