#include "biped/mujoco/walker_mjcf.hpp"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>

#include "biped/mujoco/mujoco_calls.hpp"

#include "bipedgen/common/number_format.hpp"

namespace biped {
namespace {

std::string num(double v) { return bipedgen::round_trip(v); }

// a plate of the sole's length, about its centre
double plate_inertia(double mass, double length) { return mass * length * length / 12; }

std::string leg(const robot_model::Params<double>& p, const GaitSpec& g, const WalkerContact& c, const char* side) {
  // the foot's inertia only matters when a sole tips (the plan keeps it flat): that of a plate of
  // the sole's length (sole_inertia)
  return fmt::format(R"(<body name="thigh{0}"><joint name="hip{0}" type="hinge" axis="0 1 0"/>)"
                     R"(<inertial pos="0 0 {1}" mass="{2}" diaginertia="{3} {3} {3}"/>)"
                     R"(<body name="shank{0}" pos="0 0 {4}"><joint name="knee{0}" type="hinge" axis="0 1 0"/>)"
                     R"(<inertial pos="0 0 {5}" mass="{6}" diaginertia="{7} {7} {7}"/>)"
                     R"(<body name="foot{0}" pos="0 0 {8}"><joint name="level{0}" type="hinge" axis="0 1 0"/>)"
                     R"(<joint name="rack{0}" type="slide" axis="1 0 0"/>)"
                     R"(<inertial pos="0 0 {9}" mass="{10}" diaginertia="{14} {14} {14}"/>)"
                     R"(<geom name="sole{0}" type="box" pos="0 0 {11}" size="{12} 0.05 {13}" contype="1" conaffinity="0"/>)"
                     R"(</body></body></body>)",
                     side, num(-(p.l2 - p.b2)), num(p.m2), num(p.I2), num(-p.l2), num(-(p.l1 - p.b1)), num(p.m1), num(p.I1), num(-p.l1),
                     num(-p.R), num(p.m0), num(-p.R + c.sole_thickness / 2), num(g.sole_length / 2), num(c.sole_thickness / 2),
                     num(plate_inertia(p.m0, g.sole_length)));
}

}  // namespace

double sole_inertia(const ParameterSet& robot, const GaitSpec& gait) { return plate_inertia(params_of(robot).m0, gait.sole_length); }

std::string walker_mjcf(const ParameterSet& parameters, const GaitSpec& gait, const WalkerContact& contact) {
  const robot_model::Params<double> robot = params_of(parameters);
  const double mass = robot.m3 + robot.m, z = robot.m3 * robot.b3 / mass;
  const double iyy = robot.I3 + robot.m3 * (robot.b3 - z) * (robot.b3 - z) + robot.m * z * z;
  // Stiff soles (solref 2 timesteps: 0.04 mm of compression under the robot's weight; at 0.005 s,
  // 0.2 mm, the swing heel grazes the floor before touch-down); the soles collide with the floor
  // only (they pass each other at lift-off); the stiff equality keeps d = R theta to micrometres
  // (a solref below 2 timesteps is clamped by MuJoCo). No noslip pass: with torque-controlled legs
  // it produced contact-force spikes of 10^4 N, and the soles do not creep without it (slip is measured).
  return fmt::format(
      R"(<mujoco model="walker"><compiler angle="radian" inertiafromgeom="false"/>)"
      R"(<option gravity="0 0 {0}" timestep="{1}"/>)"
      R"(<default><geom contype="0" conaffinity="0" friction="1 0.005 0.0001" solref="{10} 1"/></default>)"
      R"(<worldbody><geom name="floor" type="plane" size="100 1 0.1" contype="0" conaffinity="1"/>)"
      R"(<body name="torso"><joint name="root_x" type="slide" axis="1 0 0"/><joint name="root_z" type="slide" axis="0 0 1"/>)"
      R"(<joint name="root_pitch" type="hinge" axis="0 1 0"/><inertial pos="0 0 {2}" mass="{3}" diaginertia="{4} {4} {4}"/>)"
      R"({5}{6}</body></worldbody>)"
      R"(<equality><joint joint1="rackL" joint2="levelL" polycoef="{7} {8} 0 0 0" solref="{9} 1" solimp="0.999 0.9999 0.001"/>)"
      R"(<joint joint1="rackR" joint2="levelR" polycoef="{7} {8} 0 0 0" solref="{9} 1" solimp="0.999 0.9999 0.001"/></equality>)"
      R"(</mujoco>)",
      num(-robot.g), num(contact.timestep), num(z), num(mass), num(iyy), leg(robot, gait, contact, "L"), leg(robot, gait, contact, "R"),
      num(robot.R * robot.beta), num(robot.R), num(2 * contact.timestep), num(std::max(contact.contact_timeconst, 2 * contact.timestep)));
}

ModelHandle load_walker(const ParameterSet& robot, const GaitSpec& gait, const WalkerContact& contact) {
  return load_mjcf("walker.xml", walker_mjcf(robot, gait, contact));
}

std::array<double, 3> sole_centre(const mjData* d, int foot, double R) {
  std::array<double, 3> c{};
  for (int i = 0; i < 3; ++i) c[static_cast<size_t>(i)] = d->xpos[3 * foot + i] - R * d->xmat[9 * foot + 3 * i + 2];
  return c;
}

}  // namespace biped
