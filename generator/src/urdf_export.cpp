#include "bipedgen/urdf_export.hpp"

#include <algorithm>
#include <sstream>

#include "bipedgen/common/input_error.hpp"
#include "bipedgen/common/number_format.hpp"
#include "bipedgen/expression_text.hpp"

namespace bipedgen {
namespace {

class UrdfWriter {
 public:
  UrdfWriter(const MjcfTree& tree, const RobotDescription& robot, const std::map<std::string, double>& values)
      : tree_(tree), robot_(robot) {
    for (const Parameter& p : robot.parameters) values_[p.symbol] = GiNaC::numeric(values.at(p.name));
    for (const MjcfEquality& e : tree.equalities) {
      if (e.pivots.size() != 1)
        throw InputError(robot.file, "models: " + tree.model, 0,
                         "joint " + e.joint + " is tied to several others (a closed chain): URDF has no form for it");
      mimic_[e.joint] = &e;
    }
  }

  std::string write() {
    out_ << "<?xml version=\"1.0\"?>\n<!-- " << robot_.name << "'s view " << tree_.model
         << ", written by bipedgen urdf from its model file (docs/urdf.md). The plane of motion is x-z, the joints turn\n"
         << "     about +y. Gravity: " << number(tree_.gravity) << " m/s^2 along -z (URDF holds none). -->\n";
    out_ << "<robot name=\"" << robot_.name << "_" << tree_.model << "\">\n";
    // MuJoCo reads the massless frames and point masses with these bounds, as it does the MJCF (a contact's
    // geometry weighs nothing; static bodies are not fused: their zero inertias would not fuse)
    out_ << "  <mujoco><compiler boundmass=\"1e-15\" boundinertia=\"1e-15\" fusestatic=\"false\" inertiafromgeom=\"false\"/></mujoco>\n";
    out_ << "  <link name=\"world\"/>\n";
    for (const MjcfGeom& g : tree_.world_geoms) fixed_link(g.contact + "_geom", "world", g.pos, nullptr, &g);
    for (size_t i = 0; i < tree_.bodies.size(); ++i) body(tree_.bodies[i]);
    out_ << "</robot>\n";
    return out_.str();
  }

 private:
  std::string number(const GiNaC::ex& e) const {
    const GiNaC::ex v = GiNaC::evalf(e.subs(values_));
    if (!GiNaC::is_a<GiNaC::numeric>(v)) throw InternalError("urdf: a number expected, got " + to_text(v));
    return round_trip(GiNaC::ex_to<GiNaC::numeric>(v).to_double());
  }
  std::string xyz(const Vec2& p) const { return number(p[0]) + " 0 " + number(p[1]); }

  std::string parent_link(const MjcfBody& b) const { return b.parent < 0 ? "world" : tree_.bodies[static_cast<size_t>(b.parent)].name; }

  void body(const MjcfBody& b) {
    std::string parent = parent_link(b);
    if (b.joints.empty()) {
      joint(b.name + "_fixed", "fixed", parent, b.name, xyz(b.pos), "");
    } else {
      for (size_t j = 0; j < b.joints.size(); ++j) {
        const MjcfJoint& jt = b.joints[j];
        const bool last = j + 1 == b.joints.size();
        const std::string child = last ? b.name : jt.name + "_frame";
        const bool hinge = jt.type == MjcfJoint::Type::hinge;
        std::string extra = hinge ? "" : "    <limit lower=\"-1000\" upper=\"1000\" effort=\"0\" velocity=\"0\"/>\n";
        if (const auto m = mimic_.find(jt.name); m != mimic_.end()) {
          extra += "    <mimic joint=\"" + m->second->pivots[0].first + "\" multiplier=\"" + number(m->second->pivots[0].second) +
                   "\" offset=\"" + number(m->second->constant) + "\"/>\n";
        }
        joint(jt.name, hinge ? "continuous" : "prismatic", parent, child, j == 0 ? xyz(b.pos) : "0 0 0",
              hinge                                 ? "0 1 0"
              : jt.type == MjcfJoint::Type::slide_x ? "1 0 0"
                                                    : "0 0 1",
              extra);
        if (!last) out_ << "  <link name=\"" << child << "\"/>\n";
        parent = child;
      }
    }
    out_ << "  <link name=\"" << b.name << "\"/>\n";
    const auto same = [](const Vec2& a, const Vec2& c) { return (a[0] - c[0]).expand().is_zero() && (a[1] - c[1]).expand().is_zero(); };
    for (const MjcfMass& m : b.masses) {
      const MjcfGeom* at = nullptr;
      for (const MjcfGeom& g : b.geoms)
        if (same(g.pos, m.pos)) at = &g;
      fixed_link(m.name, b.name, m.pos, &m, at);
    }
    for (const MjcfGeom& g : b.geoms)
      if (std::none_of(b.masses.begin(), b.masses.end(), [&](const MjcfMass& m) { return same(g.pos, m.pos); }))
        fixed_link(g.contact + "_geom", b.name, g.pos, nullptr, &g);
  }

  void joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child,
             const std::string& origin, const std::string& axis, const std::string& extra = "") {
    out_ << "  <joint name=\"" << name << "\" type=\"" << type << "\">\n    <parent link=\"" << parent << "\"/>\n    <child link=\""
         << child << "\"/>\n    <origin xyz=\"" << origin << "\" rpy=\"0 0 0\"/>\n";
    if (!axis.empty()) out_ << "    <axis xyz=\"" << axis << "\"/>\n";
    out_ << extra << "  </joint>\n";
  }

  // A link fixed at pos in its parent: a model file's body (mass and inertia about y, at its centre
  // of mass) and/or a contact's collision geometry (a 2 cm sole whose lower face holds the point, a
  // 1 cm ball on it).
  void fixed_link(const std::string& name, const std::string& parent, const Vec2& pos, const MjcfMass* mass, const MjcfGeom* geom) {
    joint(name + "_fixed", "fixed", parent, name, xyz(pos), "");
    out_ << "  <link name=\"" << name << "\">\n";
    if (mass) {
      const std::string inertia = number(mass->inertia);
      out_ << "    <inertial>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <mass value=\"" << number(mass->mass) << "\"/>\n"
           << "      <inertia ixx=\"" << inertia << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << inertia << "\" iyz=\"0\" izz=\"" << inertia
           << "\"/>\n"
           << "    </inertial>\n";
    }
    if (geom) {
      out_ << "    <collision name=\"" << geom->contact << "\">\n      <origin xyz=\"0 0 0.01\" rpy=\"0 0 0\"/>\n      <geometry>";
      if (geom->shape == ContactShape::point) {
        out_ << "<sphere radius=\"0.01\"/>";
      } else {
        out_ << "<box size=\"" << number(geom->length) << " 0.1 0.02\"/>";
      }
      out_ << "</geometry>\n    </collision>\n";
    }
    out_ << "  </link>\n";
  }

  const MjcfTree& tree_;
  const RobotDescription& robot_;
  GiNaC::exmap values_;
  std::map<std::string, const MjcfEquality*> mimic_;
  std::ostringstream out_;
};

}  // namespace

std::string urdf_text(const MjcfTree& tree, const RobotDescription& robot, const std::map<std::string, double>& values) {
  return UrdfWriter(tree, robot, values).write();
}

}  // namespace bipedgen
