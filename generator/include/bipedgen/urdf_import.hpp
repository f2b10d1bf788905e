#pragma once
// `bipedgen import-urdf`: a planar URDF (read by urdfdom) as a model file and a parameter file
// (docs/urdf.md). The chain hangs from a root link held fixed and upright (the URDF's root, or
// --root); every revolute or continuous joint below it is a coordinate, its relative angle; the
// links' masses, centres of mass and rotational inertias about the joints' common axis, and the
// lengths and fixed angles between frames, are parameters with the URDF's values. Refused, with
// the joint or link named: axes that are not parallel, a frame or centre of mass off the plane
// of the root, joints turning about the vertical, prismatic, planar or floating joints below the
// root.
#include <array>
#include <string>
#include <vector>

namespace bipedgen {

// --contact LINK:SHAPE[@X,Y,Z]: a point fixed in a link (its frame's origin, or X, Y, Z in the
// link's frame) that touches the ground; SHAPE is `point` or `flat:LENGTH` (a sole centred there).
struct UrdfContact {
  std::string link;
  bool flat = false;
  double length = 0;           // flat only
  std::array<double, 3> at{};  // in the link's frame
};

// Parses the option's text; an InputError naming --contact and what is wrong.
UrdfContact parse_urdf_contact(const std::string& text);

struct UrdfImportOptions {
  std::string root;  // "" : the URDF's root link
  std::vector<UrdfContact> contacts;
  std::string name;  // the model's name (the model file's stem)
};

struct UrdfImport {
  std::string model_file;      // YAML text
  std::string parameter_file;  // YAML text: the URDF's values
  std::string parameter_file_name;
};

// parameter_file_name: what the model file's header comment calls the parameter file.
UrdfImport import_urdf(const std::string& urdf_path, const UrdfImportOptions& options, const std::string& parameter_file_name);

}  // namespace bipedgen
