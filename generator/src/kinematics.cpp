#include "bipedgen/kinematics.hpp"

#include <algorithm>

namespace bipedgen {
using GiNaC::ex;

ex ModelKinematics::time_derivative(const ex& e) const {
  std::vector<std::pair<GiNaC::symbol, ex>> along;
  for (const Coordinate& c : q) {
    along.emplace_back(c.q, c.qd);
    along.emplace_back(c.qd, c.qdd);
  }
  return ring->derivative(e, along);
}

std::vector<ex> ModelKinematics::partials(const ex& e) const {
  std::vector<TrigRing::Direction> directions;
  for (const Coordinate& c : q) directions.push_back({{c.q, 1}});
  return ring->gradient(e, directions);
}

std::vector<ex> ModelKinematics::state_partials(const ex& e) const {
  std::vector<TrigRing::Direction> directions;
  for (const Coordinate& c : q) directions.push_back({{c.q, 1}});
  for (const Coordinate& c : q) directions.push_back({{c.qd, 1}});
  for (const Coordinate& c : q) directions.push_back({{c.qdd, 1}});
  return ring->gradient(e, directions);
}

namespace {
Vec2 relative(const TrigRing& ring, const Vec2& p, const Vec2& origin) {
  return {ring.from_expression(p[0] - origin[0]), ring.from_expression(p[1] - origin[1])};
}

// True when e depends on a coordinate that is not one of the view's.
bool depends_outside(const RobotDescription& robot, const ModelView& view, const GiNaC::ex& e) {
  return std::any_of(robot.coordinates.begin(), robot.coordinates.end(), [&](const Coordinate& c) {
    return e.has(c.q) && std::find(view.coordinates.begin(), view.coordinates.end(), c.name) == view.coordinates.end();
  });
}

// The ground frame of a view: the identity, or a floating view's free base, which carries the
// model file's ground frame by (base_x, base_y) and turns it by base_pitch about the base point.
struct Frame {
  Vec2 base{GiNaC::ex(0), 0};  // the base point in the model file's frame
  Vec2 shift{GiNaC::ex(0), 0};
  GiNaC::ex pitch = 0;

  [[nodiscard]] Vec2 place(const Vec2& p) const {
    if (pitch.is_zero() && shift[0].is_zero() && shift[1].is_zero()) return p;
    const GiNaC::ex u = p[0] - base[0], w = p[1] - base[1];
    return {base[0] + shift[0] + u * GiNaC::cos(pitch) + w * GiNaC::sin(pitch),
            base[1] + shift[1] - u * GiNaC::sin(pitch) + w * GiNaC::cos(pitch)};
  }
};

Frame view_frame(const RobotDescription& robot, const ModelView& view) {
  if (view.base.empty()) return {};
  const std::vector<Coordinate>& b = robot.base_coordinates;
  return {robot.base_point(view), {b[0].q, b[1].q}, view.base_pitch ? GiNaC::ex(b[2].q) : GiNaC::ex(0)};
}
}  // namespace

ModelKinematics build_kinematics(const RobotDescription& robot, const std::string& model, const TrigRing& ring) {
  const ModelView& view = robot.model(model);
  ModelKinematics k;
  k.model = model;
  k.ring = &ring;
  k.gravity = robot.parameter(robot.gravity).symbol;
  k.origin = view.origin;
  k.balance = view.balance;
  if (!view.base.empty()) k.q = robot.base_coordinates;
  if (!view.base.empty() && !view.base_pitch) k.q.pop_back();  // base_x, base_y only
  for (const std::string& name : view.coordinates) k.q.push_back(robot.coordinate(name));
  const Frame frame = view_frame(robot, view);
  const Vec2 origin = view.origin.empty() ? Vec2{0, 0} : robot.point(view.origin).position;

  for (const std::string& name : view.bodies) {
    const Body& b = robot.body(name);
    // on a free base a body with inertia turns with the base even where the model file gives it no angle
    const bool rotates = b.rotates || (!frame.pitch.is_zero() && !b.inertia.is_zero());
    BodyKinematics body{b.name, b.mass, b.inertia, rotates, relative(ring, frame.place(b.com), origin), {}, {}, 0, 0};
    for (int a = 0; a < 2; ++a) {
      body.velocity[a] = k.time_derivative(body.position[a]);
      body.acceleration[a] = k.time_derivative(body.velocity[a]);
    }
    if (rotates) {
      body.omega = k.time_derivative(ring.from_expression(b.angle + frame.pitch));
      body.omega_dot = k.time_derivative(body.omega);
    }
    k.bodies.push_back(body);
  }
  for (const NamedPoint& p : robot.points) {
    const Vec2 raw{(p.position[0] - origin[0]).expand(), (p.position[1] - origin[1]).expand()};
    if (!depends_outside(robot, view, raw[0]) && !depends_outside(robot, view, raw[1])) {
      k.points.push_back({p.name, relative(ring, frame.place(p.position), origin)});
    }
  }
  for (const Contact& c : robot.contacts) {
    for (const PointKinematics& p : k.points) {
      if (p.name == c.point) k.contacts.push_back({c.name, p.position});
    }
  }
  for (const Inequality& limit : robot.limits) {
    if (!depends_outside(robot, view, limit.value)) k.limits.emplace_back(limit.name, ring.from_expression(limit.value));
  }
  for (const std::string& name : view.constraints) {
    k.constraints.push_back({name, relative(ring, frame.place(robot.point(name).position), origin)});
  }
  return k;
}

}  // namespace bipedgen
