#pragma once
// The MuJoCo body tree of one model view, recovered from how the model file builds its points
// and bodies (docs/generated_code.md#the-mjcf):
//   - a point `along` an absolute angle from another sits in a body at that point, turned by a
//     hinge whose value is the difference of the two absolute angles, and slid along its own z
//     where the length moves with a coordinate;
//   - an `at` or an `offset` point sits in a body turned back to the ground's orientation and slid
//     along x and z where the offset moves with a coordinate;
//   - where nothing moves (a constant turn and length), the point stays in its base's body.
// The paper's plane x-y is MuJoCo's x-z; hinges turn about +y, so a positive MuJoCo angle tilts
// +z towards +x, as the model file's absolute angles do. Every body of the model file is a child
// body (no joint) at its centre of mass. MuJoCo's joints then relate to the view's coordinates
// by qpos = A q + b (qvel = A q'), and the rows that depend on others are MuJoCo equalities (a
// joint equality where one joint suffices, a fixed tendon held at its length otherwise).
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "bipedgen/kinematics.hpp"
#include "bipedgen/robot_description.hpp"

namespace bipedgen {

struct MjcfJoint {
  enum class Type { hinge, slide_x, slide_z };
  std::string name;
  Type type = Type::hinge;
  GiNaC::ex value;  // qpos, linear in the view's coordinates
};

struct MjcfMass {  // a body of the model file, at its centre of mass
  std::string name;
  Vec2 pos;
  GiNaC::ex mass, inertia;
};

struct MjcfGeom {  // a contact's sole (flat, rolling) or ball (point), its surface at pos
  std::string contact;
  ContactShape shape = ContactShape::point;
  Vec2 pos;
  GiNaC::ex length;
};

struct MjcfBody {
  std::string name;
  int parent = -1;                // index into MjcfTree::bodies, -1 for the world
  Vec2 pos;                       // origin in the parent's frame (x, z), parameters only
  std::vector<MjcfJoint> joints;  // applied in order
  std::vector<MjcfMass> masses;
  std::vector<MjcfGeom> geoms;
  GiNaC::ex angle;  // absolute orientation, from the vertical
};

// qpos(joint) = constant + sum weight * qpos(pivot).
struct MjcfEquality {
  std::string joint;
  std::vector<std::pair<std::string, GiNaC::ex>> pivots;
  GiNaC::ex constant;
};

struct MjcfTree {
  std::string robot, model;
  GiNaC::ex gravity;
  std::vector<MjcfBody> bodies;         // parents before children, in the XML's order
  std::vector<MjcfGeom> world_geoms;    // contacts fixed to the view's ground
  std::vector<std::string> qpos_names;  // every joint, in MuJoCo's qpos order
  GiNaC::matrix A;                      // qpos x dof, parameters only
  std::vector<GiNaC::ex> b;
  std::vector<MjcfEquality> equalities;
  // A floating view stands on a floor (the model file's ground, y = 0: MuJoCo's plane "floor"),
  // and its contacts' geoms collide with it, and with nothing else.
  bool floor = false;
};

// An InputError naming the model file and the point or body the tree cannot hold (a position
// not linear in the coordinates, a ground point in a view with a moving origin).
MjcfTree mjcf_tree(const RobotDescription& robot, const ModelKinematics& k);

// The MJCF text of a tree as a sequence of literal text and parameter expressions (numbers);
// rendered by the generator (bipedgen mjcf) and emitted as C++ (the header's mjcf()).
struct MjcfPiece {
  std::string text;  // literal, when !is_number
  GiNaC::ex number;  // parameters only
  bool is_number = false;
};
std::vector<MjcfPiece> mjcf_document(const MjcfTree& tree);

}  // namespace bipedgen
