#include "bipedgen/mjcf_tree.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <map>

#include "bipedgen/common/input_error.hpp"
#include "bipedgen/common/number_format.hpp"
#include "bipedgen/common/yaml_reader.hpp"
#include "bipedgen/expression_text.hpp"

namespace bipedgen {
namespace {
using GiNaC::ex;

struct Location {
  int body = -1;  // -1: the world (the view's ground frame, at its origin)
  Vec2 local{ex(0), 0};
};

bool same(const ex& a, const ex& b) { return (a - b).expand().normal().is_zero(); }

class TreeBuilder {
 public:
  TreeBuilder(const RobotDescription& robot, const ModelKinematics& k) : robot_(robot), k_(k), view_(robot.model(k.model)) {}

  MjcfTree build() {
    tree_.robot = robot_.name;
    tree_.model = k_.model;
    tree_.gravity = robot_.parameter(robot_.gravity).symbol;
    if (!view_.base.empty()) add_free_base();
    tree_.floor = !view_.base.empty();
    for (const std::string& name : view_.bodies) place_mass(robot_.body(name));
    for (const PointKinematics& c : k_.contacts) place_contact(robot_.contact(c.name));
    depth_first_order();
    joint_map();
    equalities();
    return tree_;
  }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw InputError(robot_.file, key, 0, "model '" + k_.model + "' has no MuJoCo tree: " + problem);
  }

  [[nodiscard]] bool moves(const ex& e) const {
    return std::any_of(k_.q.begin(), k_.q.end(), [&](const Coordinate& c) { return e.has(c.q); });
  }
  // e with every coordinate at zero.
  [[nodiscard]] ex at_zero(const ex& e) const {
    ex constant = e.expand();
    for (const Coordinate& c : k_.q) constant = constant.subs(c.q == 0);
    return constant.expand();
  }
  // The part of e that moves with the coordinates, which must be linear in them.
  [[nodiscard]] ex moving_part(const ex& e, const std::string& key) const {
    const ex moving = (e - at_zero(e)).expand();
    for (const Coordinate& c : k_.q) {
      if (moves(moving.diff(c.q))) fail(key, "'" + to_text(e) + "' is not linear in the coordinates (MuJoCo's joints are)");
    }
    return moving;
  }
  [[nodiscard]] ex angle_of(int body) const { return body < 0 ? ex(0) : tree_.bodies[static_cast<size_t>(body)].angle; }

  // The vector (u, w) of a frame turned by `turn` (constant) in its base's frame.
  static Vec2 turned(const Vec2& v, const ex& turn) {
    if (turn.is_zero()) return v;
    return {v[0] * GiNaC::cos(turn) + v[1] * GiNaC::sin(turn), -v[0] * GiNaC::sin(turn) + v[1] * GiNaC::cos(turn)};
  }

  // Where `after` (in a frame turned by `turn` and slid by (slide_x, slide_z) from base) lies: in
  // base's body when nothing moves, else in a body of its own (shared with an equal one).
  Location child(const Location& base, const ex& turn, const ex& slide_x, const ex& slide_z, const Vec2& after, const std::string& name) {
    if (!moves(turn) && slide_x.is_zero() && slide_z.is_zero()) {
      const Vec2 v = turned(after, turn);
      return {base.body, {base.local[0] + v[0], base.local[1] + v[1]}};
    }
    if (!moves(turn) && !turn.is_zero()) fail(name, "a sliding link at a fixed angle to its base");
    MjcfBody body{name, base.body, base.local, {}, {}, {}, (angle_of(base.body) + turn).expand()};
    if (moves(turn)) body.joints.push_back({"", MjcfJoint::Type::hinge, turn});
    if (!slide_x.is_zero()) body.joints.push_back({"", MjcfJoint::Type::slide_x, slide_x});
    if (!slide_z.is_zero()) body.joints.push_back({"", MjcfJoint::Type::slide_z, slide_z});
    for (size_t i = 0; i < tree_.bodies.size(); ++i) {
      const MjcfBody& b = tree_.bodies[i];
      const bool equal = b.parent == body.parent && same(b.pos[0], body.pos[0]) && same(b.pos[1], body.pos[1]) &&
                         b.joints.size() == body.joints.size() &&
                         std::equal(b.joints.begin(), b.joints.end(), body.joints.begin(),
                                    [](const MjcfJoint& x, const MjcfJoint& y) { return x.type == y.type && same(x.value, y.value); });
      if (equal) return {static_cast<int>(i), after};
    }
    tree_.bodies.push_back(body);
    return {static_cast<int>(tree_.bodies.size() - 1), after};
  }

  // A floating view's ground frame is the body "base" at the base contact's point: slid along x
  // and z, then turned, by the base coordinates; the chain hangs from it as from the ground.
  void add_free_base() {
    const auto named_base = [](const auto& item) { return item.name == "base" || item.name + "_link" == "base"; };
    if (std::ranges::any_of(robot_.points, named_base) || std::ranges::any_of(robot_.bodies, named_base))
      fail(YamlReader::join(YamlReader::join("models", k_.model), "base"),
           "the free base's MuJoCo body is 'base', a name the model file uses");
    if (std::ranges::any_of(robot_.contacts, [](const auto& c) { return c.name == "floor"; }))
      fail(YamlReader::join(YamlReader::join("models", k_.model), "base"),
           "a floating view stands on MuJoCo's geom 'floor', a contact's name in the model file");
    const Vec2& at = robot_.base_point(view_);
    const std::vector<Coordinate>& q = robot_.base_coordinates;
    std::vector<MjcfJoint> joints{{"", MjcfJoint::Type::slide_x, q[0].q}, {"", MjcfJoint::Type::slide_z, q[1].q}};
    if (view_.base_pitch) joints.push_back({"", MjcfJoint::Type::hinge, q[2].q});
    tree_.bodies.push_back({"base", -1, at, joints, {}, {}, 0});
    ground_ = {0, {-at[0], -at[1]}};
  }

  Location locate_point(const std::string& name) {
    if (name == view_.origin) return {};
    if (const auto it = located_.find(name); it != located_.end()) return it->second;
    const Location at = locate(robot_.point(name).spec, YamlReader::join("points", name), name);
    located_[name] = at;
    return at;
  }

  Location locate(const PointSpec& spec, const std::string& key, const std::string& name) {
    switch (spec.kind) {
      case PointSpec::Kind::same:
        return locate_point(spec.from);
      case PointSpec::Kind::at:
        if (!view_.origin.empty()) fail(key, "a point 'at' ground coordinates in a view whose origin '" + view_.origin + "' moves");
        return ground_aligned(ground_, spec.offset, key, name);
      case PointSpec::Kind::offset:
        return ground_aligned(locate_point(spec.from), spec.offset, key, name);
      case PointSpec::Kind::along: {
        const Location base = locate_point(spec.from);
        const ex slide = moving_part(spec.length, key);
        return child(base, (spec.angle - angle_of(base.body)).expand(), 0, slide, {ex(0), (spec.length - slide).expand()}, name);
      }
    }
    return {};
  }

  Location ground_aligned(const Location& base, const Vec2& offset, const std::string& key, const std::string& name) {
    const ex dx = moving_part(offset[0], key), dz = moving_part(offset[1], key);
    return child(base, (-angle_of(base.body)).expand(), dx, dz, {(offset[0] - dx).expand(), (offset[1] - dz).expand()}, name);
  }

  void place_mass(const Body& b) {
    const std::string key = YamlReader::join("bodies", b.name);
    Location at = locate(b.com_spec, YamlReader::join(key, "com"), b.name + "_link");
    const ex turn = (b.angle - angle_of(at.body)).expand();
    if (b.rotates && !b.inertia.is_zero() && moves(turn)) {
      at = child(at, turn, 0, 0, {ex(0), 0}, b.name + "_link");  // e.g. a wheel turning on its axle
    }
    if (at.body < 0) fail(key, "body '" + b.name + "' does not move");
    tree_.bodies[static_cast<size_t>(at.body)].masses.push_back({b.name, at.local, b.mass, b.inertia});
  }

  void place_contact(const Contact& c) {
    const Location at = locate_point(c.point);
    const Vec2 pos{(at.local[0] + c.offset).expand(), at.local[1]};
    const MjcfGeom geom{c.name, c.shape, pos, c.length};
    if (at.body < 0) {
      tree_.world_geoms.push_back(geom);
    } else {
      tree_.bodies[static_cast<size_t>(at.body)].geoms.push_back(geom);
    }
  }

  // MuJoCo numbers bodies and joints in the XML's order: depth first.
  void depth_first_order() {
    std::vector<MjcfBody> ordered;
    std::vector<int> new_index(tree_.bodies.size(), -1);
    const std::function<void(int)> visit = [&](int parent) {
      for (size_t i = 0; i < tree_.bodies.size(); ++i) {
        if (tree_.bodies[i].parent != parent) continue;
        new_index[i] = static_cast<int>(ordered.size());
        ordered.push_back(tree_.bodies[i]);
        ordered.back().parent = parent < 0 ? -1 : new_index[static_cast<size_t>(parent)];
        visit(static_cast<int>(i));
      }
    };
    visit(-1);
    tree_.bodies = ordered;
    for (MjcfBody& b : tree_.bodies) {
      for (MjcfJoint& j : b.joints) {
        j.name = b.name + (j.type == MjcfJoint::Type::hinge ? "_hinge" : j.type == MjcfJoint::Type::slide_x ? "_x" : "_z");
      }
    }
  }

  void joint_map() {
    std::vector<const MjcfJoint*> joints;
    for (const MjcfBody& b : tree_.bodies)
      for (const MjcfJoint& j : b.joints) joints.push_back(&j);
    tree_.A = GiNaC::matrix(static_cast<unsigned>(joints.size()), static_cast<unsigned>(k_.q.size()));
    for (size_t r = 0; r < joints.size(); ++r) {
      tree_.qpos_names.push_back(joints[r]->name);
      for (size_t i = 0; i < k_.q.size(); ++i) {
        tree_.A(static_cast<unsigned>(r), static_cast<unsigned>(i)) = joints[r]->value.diff(k_.q[i].q).normal();
      }
      tree_.b.push_back(at_zero(joints[r]->value));
    }
  }

  // The rows of A beyond its rank depend on the others: pivots are taken among the rows that
  // move with the fewest coordinates first (a rolling foot's slide and hinge, one coordinate
  // each, then tie by a joint equality), each later row expressed through them.
  void equalities() {
    const auto rows = static_cast<unsigned>(tree_.qpos_names.size()), n = static_cast<unsigned>(k_.q.size());
    std::vector<unsigned> order(rows);
    std::vector<unsigned> coordinates(rows, 0);
    for (unsigned r = 0; r < rows; ++r) {
      order[r] = r;
      for (unsigned i = 0; i < n; ++i) coordinates[r] += tree_.A(r, i).is_zero() ? 0 : 1;
    }
    std::stable_sort(order.begin(), order.end(), [&](unsigned a, unsigned b) { return coordinates[a] < coordinates[b]; });
    std::vector<unsigned> pivots;
    for (const unsigned r : order) {
      GiNaC::matrix P(static_cast<unsigned>(pivots.size()) + 1, n);
      for (unsigned p = 0; p < pivots.size(); ++p)
        for (unsigned i = 0; i < n; ++i) P(p, i) = tree_.A(pivots[p], i);
      for (unsigned i = 0; i < n; ++i) P(static_cast<unsigned>(pivots.size()), i) = tree_.A(r, i);
      if (P.rank() > pivots.size()) {
        pivots.push_back(r);
        continue;
      }
      // A_r = w^T A_pivots: solve A_pivots^T w = A_r^T
      GiNaC::matrix M(n, static_cast<unsigned>(pivots.size())), rhs(n, 1), w(static_cast<unsigned>(pivots.size()), 1);
      std::vector<GiNaC::symbol> unknowns(pivots.size());
      for (unsigned p = 0; p < pivots.size(); ++p) {
        w(p, 0) = unknowns[p];
        for (unsigned i = 0; i < n; ++i) M(i, p) = tree_.A(pivots[p], i);
      }
      for (unsigned i = 0; i < n; ++i) rhs(i, 0) = tree_.A(r, i);
      const GiNaC::matrix weights = M.solve(w, rhs);
      MjcfEquality e{tree_.qpos_names[r], {}, tree_.b[r]};
      for (unsigned p = 0; p < pivots.size(); ++p) {
        const ex weight = weights(p, 0).normal();
        if (weight.is_zero()) continue;
        e.pivots.emplace_back(tree_.qpos_names[pivots[p]], weight);
        e.constant -= weight * tree_.b[pivots[p]];
      }
      e.constant = e.constant.expand().normal();
      tree_.equalities.push_back(e);
    }
  }

  const RobotDescription& robot_;
  const ModelKinematics& k_;
  const ModelView& view_;
  MjcfTree tree_;
  std::map<std::string, Location> located_;
  Location ground_;  // the model file's ground frame: the world, or a floating view's base
};

// ---- the document --------------------------------------------------------------------------

class DocumentWriter {
 public:
  explicit DocumentWriter(const MjcfTree& tree) : tree_(tree) {}

  std::vector<MjcfPiece> write() {
    text("<mujoco model=\"" + tree_.robot + "." + tree_.model + "\">\n");
    // massless frames (a rolling foot's slide) and point masses: MuJoCo's bound, far below any
    // real mass or inertia, instead of a mass of our own
    text("  <compiler angle=\"radian\" inertiafromgeom=\"false\" boundmass=\"1e-15\" boundinertia=\"1e-15\"/>\n");
    text("  <option gravity=\"0 0 ");
    number(-tree_.gravity);
    text("\" timestep=\"0.0005\"/>\n");
    text("  <default><geom contype=\"0\" conaffinity=\"0\" rgba=\"0.3 0.5 0.8 1\"/></default>\n");
    text("  <worldbody>\n");
    if (tree_.floor) text("    <geom name=\"floor\" type=\"plane\" size=\"100 1 0.1\" conaffinity=\"1\"/>\n");
    for (const MjcfGeom& g : tree_.world_geoms) geom(g, 2);
    for (size_t i = 0; i < tree_.bodies.size(); ++i) {
      if (tree_.bodies[i].parent < 0) body(i, 2);
    }
    text("  </worldbody>\n");
    equalities();
    text("</mujoco>\n");
    return pieces_;
  }

 private:
  void text(const std::string& t) {
    if (!pieces_.empty() && !pieces_.back().is_number) {
      pieces_.back().text += t;
    } else {
      pieces_.push_back({t, 0, false});
    }
  }
  // A constant is text already (as the generator renders it); a parameter expression a number.
  void number(const ex& e) {
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
      text(round_trip(GiNaC::ex_to<GiNaC::numeric>(e).to_double()));
    } else {
      pieces_.push_back({"", e, true});
    }
  }
  void numbers(std::initializer_list<ex> values) {
    bool first = true;
    for (const ex& v : values) {
      if (!first) text(" ");
      number(v);
      first = false;
    }
  }
  static std::string indent(int depth) { return std::string(static_cast<size_t>(2 * depth), ' '); }

  void body(size_t i, int depth) {
    const MjcfBody& b = tree_.bodies[i];
    text(indent(depth) + "<body name=\"" + b.name + "\" pos=\"");
    numbers({b.pos[0], 0, b.pos[1]});
    text("\">\n");
    for (const MjcfJoint& j : b.joints) {
      const char* axis = j.type == MjcfJoint::Type::slide_z ? "0 0 1" : j.type == MjcfJoint::Type::slide_x ? "1 0 0" : "0 1 0";
      text(indent(depth + 1) + "<joint name=\"" + j.name + "\" type=\"" + (j.type == MjcfJoint::Type::hinge ? "hinge" : "slide") +
           "\" axis=\"" + axis + "\"/>\n");
    }
    // a contact's geom sits in the body of the masses at its point, if any (MuJoCo weighs a contact by its geom's body)
    const auto at_mass = [&](const MjcfGeom& g, const MjcfMass& m) {
      return (g.pos[0] - m.pos[0]).expand().is_zero() && (g.pos[1] - m.pos[1]).expand().is_zero();
    };
    for (const MjcfGeom& g : b.geoms)
      if (std::none_of(b.masses.begin(), b.masses.end(), [&](const MjcfMass& m) { return at_mass(g, m); })) geom(g, depth + 1);
    for (const MjcfMass& m : b.masses) {
      text(indent(depth + 1) + "<body name=\"" + m.name + "\" pos=\"");
      numbers({m.pos[0], 0, m.pos[1]});
      text("\"><inertial pos=\"0 0 0\" mass=\"");
      number(m.mass);
      text("\" diaginertia=\"");
      numbers({m.inertia, m.inertia, m.inertia});  // only I_yy acts in the plane
      text("\"/>");
      for (const MjcfGeom& g : b.geoms)
        if (at_mass(g, m)) {
          MjcfGeom local = g;
          local.pos = {ex(0), ex(0)};
          text("\n");
          geom(local, depth + 2);
          text(indent(depth + 1));
        }
      text("</body>\n");
    }
    for (size_t c = 0; c < tree_.bodies.size(); ++c) {
      if (tree_.bodies[c].parent == static_cast<int>(i)) body(c, depth + 1);
    }
    text(indent(depth) + "</body>\n");
  }

  // A sole: a box 2 cm thick whose lower face holds the contact point; a point contact: a 1 cm ball.
  // On a floor, contacts touch the floor only (contype 1, conaffinity 0: the soles pass each other).
  void geom(const MjcfGeom& g, int depth) {
    const std::string touches = tree_.floor ? " contype=\"1\"" : "";
    if (g.shape == ContactShape::point) {
      text(indent(depth) + "<geom name=\"" + g.contact + "\" type=\"sphere\" size=\"0.01\"" + touches + " pos=\"");
      numbers({g.pos[0], 0, g.pos[1] + ex(1) / 100});
    } else {
      text(indent(depth) + "<geom name=\"" + g.contact + "\" type=\"box\"" + touches + " size=\"");
      numbers({g.length / 2, ex(5) / 100, ex(1) / 100});
      text("\" pos=\"");
      numbers({g.pos[0], 0, g.pos[1] + ex(1) / 100});
    }
    text("\"/>\n");
  }

  void equalities() {
    std::vector<const MjcfEquality*> tendons;
    for (const MjcfEquality& e : tree_.equalities) {
      if (e.pivots.size() > 1) tendons.push_back(&e);
    }
    if (!tendons.empty()) {
      text("  <tendon>\n");
      for (const MjcfEquality* e : tendons) {
        text("    <fixed name=\"" + e->joint + "_tie\">\n      <joint joint=\"" + e->joint + "\" coef=\"1\"/>\n");
        for (const auto& [pivot, weight] : e->pivots) {
          text("      <joint joint=\"" + pivot + "\" coef=\"");
          number(-weight);
          text("\"/>\n");
        }
        text("    </fixed>\n");
      }
      text("  </tendon>\n");
    }
    if (tree_.equalities.empty()) return;
    text("  <equality>\n");
    for (const MjcfEquality& e : tree_.equalities) {
      if (e.pivots.size() == 1) {
        text("    <joint joint1=\"" + e.joint + "\" joint2=\"" + e.pivots[0].first + "\" polycoef=\"");
        numbers({e.constant, e.pivots[0].second, 0, 0, 0});
      } else {
        text("    <tendon tendon1=\"" + e.joint + "_tie\" polycoef=\"");
        numbers({e.constant, 0, 0, 0, 0});
      }
      text("\" solref=\"0.001 1\"/>\n");
    }
    text("  </equality>\n");
  }

  const MjcfTree& tree_;
  std::vector<MjcfPiece> pieces_;
};

}  // namespace

MjcfTree mjcf_tree(const RobotDescription& robot, const ModelKinematics& k) { return TreeBuilder(robot, k).build(); }

std::vector<MjcfPiece> mjcf_document(const MjcfTree& tree) { return DocumentWriter(tree).write(); }

}  // namespace bipedgen
