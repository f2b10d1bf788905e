#include "bipedgen/urdf_import.hpp"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "bipedgen/common/input_error.hpp"
#include "bipedgen/common/number_format.hpp"

namespace bipedgen {
namespace {

constexpr double kTolerance = 1e-9;  // m or rad: what counts as on the plane, parallel, zero

using Vec3 = Eigen::Vector3d;
using Rot3 = Eigen::Matrix3d;

Vec3 vec(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }
Rot3 rot(const urdf::Rotation& r) { return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix(); }

// A C++ identifier from a URDF name: every other character becomes '_'.
std::string identifier(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "_" + out;
  return out;
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// A link's frame at the zero configuration, in the root's frame, and its absolute angle in the
// model's plane as a sum of coordinates.
struct Frame {
  Vec3 origin = Vec3::Zero();
  Rot3 rotation = Rot3::Identity();
  std::string angle;  // "" : fixed to the root
};

struct ParameterLine {
  std::string name, kind, doc;
  double value;
};

class Importer {
 public:
  Importer(std::string path, const urdf::ModelInterface& urdf, const UrdfImportOptions& options)
      : path_(std::move(path)), urdf_(urdf), options_(options) {}

  UrdfImport run(const std::string& parameter_file_name) {
    const urdf::LinkConstSharedPtr root = options_.root.empty() ? urdf_.getRoot() : urdf_.getLink(options_.root);
    if (!root) throw InputError(path_, "--root", 0, "the URDF has no link '" + options_.root + "'");
    root_ = root->name;
    find_plane(*root);
    frames_[root->name] = Frame{};
    point_of_[root->name] = add_point_name(identifier(root->name));
    points_ << "  " << point_of_[root->name] << ": {at: [0, 0]}   # the root link " << root->name << "'s frame, held fixed\n";
    walk(*root);
    for (const UrdfContact& c : options_.contacts) add_contact(c);
    if (view_bodies_.empty()) throw InputError(path_, "robot", 0, "no link with mass moves below the root link '" + root_ + "'");
    parameters_.push_back({"g", "acceleration", "gravity (the URDF has none; MuJoCo's default)", 9.81});
    return {model_text(parameter_file_name), parameter_text(), parameter_file_name};
  }

 private:
  // The common axis of the revolute joints below the root (in the root's frame) and the plane's
  // forward and up directions: up is the root's z on the plane, forward = axis x up, so that a
  // positive turn about the axis tilts up towards forward, as the model file's angles do.
  void find_plane(const urdf::Link& root) {
    std::vector<std::pair<std::string, Vec3>> axes;
    collect_axes(root, Rot3::Identity(), axes);
    if (axes.empty()) throw InputError(path_, "robot", 0, "no revolute or continuous joint below the root link '" + root.name + "'");
    axis_ = axes.front().second.normalized();
    axis_joint_ = axes.front().first;
    for (const auto& [joint, a] : axes) {
      if (a.normalized().cross(axis_).norm() > kTolerance)
        throw InputError(
            path_, "joint " + joint, 0,
            "its axis is not parallel to joint " + axis_joint_ + "'s: the robot is not planar (bipedgen models planar robots)");
    }
    up_ = Vec3::UnitZ() - Vec3::UnitZ().dot(axis_) * axis_;
    if (up_.norm() < kTolerance)
      throw InputError(path_, "joint " + axis_joint_, 0,
                       "the joints turn about the root's z axis: the robot does not walk in a vertical plane");
    up_.normalize();
    forward_ = axis_.cross(up_);
  }

  void collect_axes(const urdf::Link& link, const Rot3& rotation, std::vector<std::pair<std::string, Vec3>>& axes) const {
    for (const urdf::JointSharedPtr& j : sorted(link.child_joints)) {
      const Rot3 r = rotation * rot(j->parent_to_joint_origin_transform.rotation);
      if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) axes.emplace_back(j->name, r * vec(j->axis));
      collect_axes(*urdf_.getLink(j->child_link_name), r, axes);
    }
  }

  static std::vector<urdf::JointSharedPtr> sorted(std::vector<urdf::JointSharedPtr> joints) {
    std::sort(joints.begin(), joints.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
    return joints;
  }

  // In-plane coordinates (forward, up) of a vector in the root's frame; off the plane is refused.
  Eigen::Vector2d in_plane(const Vec3& v, const std::string& what) const {
    if (std::abs(v.dot(axis_)) > kTolerance)
      throw InputError(
          path_, what, 0,
          "lies " + round_trip(v.dot(axis_)) + " m off the plane of the root link '" + root_ + "' (normal to the joints' axis)");
    return {v.dot(forward_), v.dot(up_)};
  }

  void walk(const urdf::Link& parent) {
    const Frame& pf = frames_.at(parent.name);
    add_body(parent, pf);
    for (const urdf::JointSharedPtr& j : sorted(parent.child_joints)) {
      const urdf::Link& child = *urdf_.getLink(j->child_link_name);
      Frame f;
      f.rotation = pf.rotation * rot(j->parent_to_joint_origin_transform.rotation);
      f.origin = pf.origin + pf.rotation * vec(j->parent_to_joint_origin_transform.position);
      f.angle = pf.angle;
      switch (j->type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: {
          const std::string q = add_coordinate(*j);
          const bool along = (f.rotation * vec(j->axis)).dot(axis_) > 0;
          f.angle = (f.angle.empty() ? (along ? "" : "-") : f.angle + (along ? " + " : " - ")) + q;
          break;
        }
        case urdf::Joint::FIXED:
          break;
        default:
          throw InputError(path_, "joint " + j->name, 0,
                           "a prismatic, planar or floating joint below the root is not imported (revolute, continuous and fixed are)");
      }
      frames_[child.name] = f;
      point_of_[child.name] = vector_point(identifier(child.name), point_of_.at(parent.name),
                                           in_plane(f.origin - pf.origin, "joint " + j->name), pf.angle, "l_" + identifier(child.name),
                                           "a_" + identifier(child.name), "link " + child.name + "'s frame from " + parent.name + "'s");
      walk(child);
    }
  }

  std::string add_coordinate(const urdf::Joint& j) {
    const std::string q = identifier(j.name);
    claim(q, "joint " + j.name);
    coordinates_ << "  " << q << ": {kind: angle, doc: " << quoted("URDF joint " + j.name + ", the child's angle to its parent's") << "}\n";
    coordinate_names_.push_back(q);
    if (j.type == urdf::Joint::REVOLUTE && j.limits && j.limits->lower < j.limits->upper) {
      limits_ << "  " << q << "_lower: " << quoted(q + " >= " + round_trip(j.limits->lower)) << "\n";
      limits_ << "  " << q << "_upper: " << quoted(q + " <= " + round_trip(j.limits->upper)) << "\n";
    }
    return q;
  }

  std::string add_point_name(const std::string& name) {
    claim(name, "point " + name);
    return name;
  }

  // A point d (in the plane) from `from`, fixed in a link whose absolute angle is `angle`: the
  // direction's fixed part is an angle parameter unless it is 0 or pi (a negative length).
  // Returns the point's name (`from` itself where d is zero).
  std::string vector_point(const std::string& name, const std::string& from, const Eigen::Vector2d& d, const std::string& angle,
                           const std::string& length_param, const std::string& angle_param, const std::string& doc) {
    if (d.norm() < kTolerance) return from;
    add_point_name(name);
    points_ << "  " << name << ": " << vector_spec(from, d, angle, length_param, angle_param, doc) << "\n";
    return name;
  }

  std::string vector_spec(const std::string& from, const Eigen::Vector2d& d, const std::string& angle, const std::string& length_param,
                          const std::string& angle_param, const std::string& doc) {
    add_parameter(length_param, "length", doc, d.norm());
    const double fixed = std::atan2(d.x(), d.y());  // from the up direction, towards forward
    std::string length = length_param, direction = angle;
    if (std::abs(std::abs(fixed) - std::numbers::pi) < kTolerance) {
      length = "-" + length_param;
    } else if (std::abs(fixed) > kTolerance) {
      add_parameter(angle_param, "angle", doc + ": its fixed direction", fixed);
      direction = angle.empty() ? angle_param : angle + " + " + angle_param;
    }
    return "{from: " + from + ", length: " + quoted(length) + ", angle: " + quoted(direction.empty() ? "0" : direction) + "}";
  }

  void add_body(const urdf::Link& link, const Frame& f) {
    if (!link.inertial || link.inertial->mass <= 0) return;
    const urdf::Inertial& in = *link.inertial;
    const std::string id = identifier(link.name), body = id + "_body";
    claim(body, "link " + link.name);
    add_parameter("m_" + id, "mass", "link " + link.name, in.mass);
    Rot3 tensor;
    tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Rot3 r = f.rotation * rot(in.origin.rotation);
    const double about_axis = axis_.dot(r * tensor * r.transpose() * axis_);  // about the centre of mass
    const Eigen::Vector2d com = in_plane(f.rotation * vec(in.origin.position), "link " + link.name + "'s centre of mass");
    std::string spec = "{mass: m_" + id;
    if (about_axis > kTolerance * kTolerance) {
      add_parameter("I_" + id, "inertia", "link " + link.name + ", about its centre of mass and the joints' axis", about_axis);
      spec += ", inertia: I_" + id + ", angle: " + quoted(f.angle.empty() ? "0" : f.angle);
    }
    const std::string& at = point_of_.at(link.name);
    spec += ", com: " + (com.norm() < kTolerance
                             ? "{point: " + at + "}"
                             : vector_spec(at, com, f.angle, "c_" + id, "ca_" + id, "link " + link.name + "'s centre of mass"));
    bodies_ << "  " << body << ": " << spec << "}\n";
    if (!f.angle.empty()) view_bodies_.push_back(body);
  }

  void add_contact(const UrdfContact& c) {
    const urdf::LinkConstSharedPtr link = urdf_.getLink(c.link);
    if (!link || !frames_.count(c.link))
      throw InputError("--contact", c.link, 0, "no link '" + c.link + "' below the root link '" + root_ + "'");
    const Frame& f = frames_.at(c.link);
    const std::string id = identifier(c.link), name = id + "_contact";
    add_point_name(name);
    const Eigen::Vector2d d = in_plane(f.rotation * Vec3(c.at[0], c.at[1], c.at[2]), "--contact " + c.link);
    if (d.norm() < kTolerance) {
      points_ << "  " << name << ": {from: " << point_of_.at(c.link) << ", offset: [0, 0]}\n";
    } else {
      points_ << "  " << name << ": " << vector_spec(point_of_.at(c.link), d, f.angle, "l_" + name, "a_" + name, "contact on " + c.link)
              << "\n";
    }
    contacts_ << "  " << name << ": {point: " << name << ", ";
    if (c.flat) {
      add_parameter("L_" + name, "length", "the sole's length on " + c.link, c.length);
      contacts_ << "flat: {length: L_" << name << ", offset: 0}}\n";
    } else {
      contacts_ << "shape: point}\n";
    }
  }

  void add_parameter(const std::string& name, const std::string& kind, const std::string& doc, double value) {
    claim(name, doc);
    parameters_.push_back({name, kind, doc, value});
  }

  // One name per thing across the model file's sections (the generated code names them alike).
  void claim(const std::string& name, const std::string& what) {
    if (!names_.insert(name).second)
      throw InputError(path_, what, 0, "its name '" + name + "' (URDF names made C++ identifiers) is taken twice: rename it in the URDF");
  }

  std::string model_text(const std::string& parameter_file_name) const {
    std::ostringstream out;
    out << "# Imported from " << path_ << " by bipedgen import-urdf (docs/urdf.md); its values are in " << parameter_file_name
        << ".\n# The chain hangs from the root link " << root_ << ", held fixed and upright; each coordinate is a URDF joint's\n"
        << "# own angle. Axis of the joints: (" << round_trip(axis_.x()) << ", " << round_trip(axis_.y()) << ", " << round_trip(axis_.z())
        << ") in the root's frame; forward is (" << round_trip(forward_.x()) << ", " << round_trip(forward_.y()) << ", "
        << round_trip(forward_.z()) << "), up its z.\n";
    out << "name: " << options_.name << "\ngravity: g\n\nparameters:\n";
    for (const ParameterLine& p : parameters_) out << "  " << p.name << ": {kind: " << p.kind << ", doc: " << quoted(p.doc) << "}\n";
    out << "\ncoordinates:\n" << coordinates_.str() << "\npoints:\n" << points_.str() << "\nbodies:\n" << bodies_.str();
    out << "\nmodels:\n  fixed_" << identifier(root_) << ":\n    doc: " << quoted("the root link " + root_ + " held fixed and upright")
        << "\n    coordinates: [";
    for (size_t i = 0; i < coordinate_names_.size(); ++i) out << (i ? ", " : "") << coordinate_names_[i];
    out << "]\n    bodies: [";
    for (size_t i = 0; i < view_bodies_.size(); ++i) out << (i ? ", " : "") << view_bodies_[i];
    out << "]\n";
    if (!contacts_.str().empty()) out << "\ncontacts:\n" << contacts_.str();
    out << "\nactuated: [";
    for (size_t i = 0; i < coordinate_names_.size(); ++i) out << (i ? ", " : "") << coordinate_names_[i];
    out << "]   # every joint: drop a passive one\n";
    if (!limits_.str().empty()) out << "\nlimits:\n" << limits_.str();
    return out.str();
  }

  std::string parameter_text() const {
    std::ostringstream out;
    out << "# The values of " << path_ << " for the model file bipedgen import-urdf wrote beside this one (SI units, radians).\n";
    for (const ParameterLine& p : parameters_) out << p.name << ": " << round_trip(p.value) << "   # " << p.doc << "\n";
    return out.str();
  }

  std::string path_;
  const urdf::ModelInterface& urdf_;
  const UrdfImportOptions& options_;
  std::string root_, axis_joint_;
  Vec3 axis_, up_, forward_;
  std::map<std::string, Frame> frames_;
  std::map<std::string, std::string> point_of_;  // link -> the point at its frame's origin
  std::set<std::string> names_;
  std::vector<ParameterLine> parameters_;
  std::vector<std::string> coordinate_names_, view_bodies_;
  std::ostringstream coordinates_, points_, bodies_, contacts_, limits_;
};

double number(const std::string& text, const std::string& option) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v)) throw InputError("--contact " + option + ": '" + text + "' is not a number");
  return v;
}

}  // namespace

UrdfContact parse_urdf_contact(const std::string& text) {
  UrdfContact c;
  std::string spec = text;
  if (const size_t at = spec.find('@'); at != std::string::npos) {
    std::stringstream xyz(spec.substr(at + 1));
    std::string part;
    int i = 0;
    while (std::getline(xyz, part, ',')) {
      if (i == 3) break;
      c.at[static_cast<size_t>(i++)] = number(part, text);
    }
    if (i != 3 || xyz.rdbuf()->in_avail() > 0)
      throw InputError("--contact " + text + ": expected LINK:SHAPE@X,Y,Z (three numbers after @)");
    spec = spec.substr(0, at);
  }
  const size_t colon = spec.find(':');
  if (colon == std::string::npos || colon == 0)
    throw InputError("--contact " + text + ": expected LINK:point or LINK:flat:LENGTH (optionally @X,Y,Z)");
  c.link = spec.substr(0, colon);
  const std::string shape = spec.substr(colon + 1);
  if (shape == "point") return c;
  if (shape.rfind("flat:", 0) == 0) {
    c.flat = true;
    c.length = number(shape.substr(5), text);
    if (!(c.length > 0)) throw InputError("--contact " + text + ": a flat sole's length must be positive");
    return c;
  }
  throw InputError("--contact " + text + ": the shape must be 'point' or 'flat:LENGTH', got '" + shape + "'");
}

UrdfImport import_urdf(const std::string& urdf_path, const UrdfImportOptions& options, const std::string& parameter_file_name) {
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(urdf_path);
  if (!urdf) throw InputError(urdf_path, "", 0, "urdfdom cannot read it as a URDF (its message is above)");
  return Importer(urdf_path, *urdf, options).run(parameter_file_name);
}

}  // namespace bipedgen
