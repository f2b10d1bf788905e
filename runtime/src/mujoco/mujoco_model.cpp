#include "biped/mujoco/mujoco_model.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <vector>

#include "bipedgen/common/number_format.hpp"

namespace biped {
namespace {

std::string num(double v) { return bipedgen::round_trip(v); }

// A body's inertia for planar motion: only I_yy acts; the other two are set
// equal to it (positive, as MuJoCo requires).
std::string inertial(double z, double mass, double iyy) {
  return fmt::format(R"(<inertial pos="0 0 {}" mass="{}" diaginertia="{} {} {}"/>)", num(z), num(mass), num(iyy), num(iyy), num(iyy));
}

std::string hinge(const std::string& name) { return fmt::format(R"(<joint name="{}" type="hinge" axis="0 1 0"/>)", name); }
std::string slide(const std::string& name) { return fmt::format(R"(<joint name="{}" type="slide" axis="1 0 0"/>)", name); }

// The stance thigh carrying the hip point mass: one rigid body.
std::string stance_thigh_inertial(const ParameterSet& p) {
  const double mass = p("m2") + p("m");
  const double z = (p("m2") * p("b2") + p("m") * p("l2")) / mass;
  const double iyy = p("I2") + p("m2") * (p("b2") - z) * (p("b2") - z) + p("m") * (p("l2") - z) * (p("l2") - z);
  return inertial(z, mass, iyy);
}

// The swing leg below a hip: thigh, shank, and the foot kept horizontal.
std::string swing_leg(const ParameterSet& p, double hip_z) {
  return fmt::format(R"(<body name="thighR" pos="0 0 {}">{}{})"
                     R"(<body name="shankR" pos="0 0 {}">{}{})"
                     R"(<body name="footR" pos="0 0 {}">{}{}{}</body></body></body>)",
                     num(hip_z), hinge("thighR"), inertial(-(p("l2") - p("b2")), p("m2"), p("I2")), num(-p("l2")), hinge("shankR"),
                     inertial(-(p("l1") - p("b1")), p("m1"), p("I1")), num(-p("l1")), hinge("footR_level"), slide("footR_rack"),
                     inertial(-p("R"), p("m0"), 1e-3));
}

std::string document(const std::string& name, const ParameterSet& p, const std::string& bodies) {
  return fmt::format(R"(<mujoco model="{}"><compiler angle="radian" inertiafromgeom="false"/>)"
                     R"(<option gravity="0 0 {}" timestep="0.0005"/><worldbody>{}</worldbody></mujoco>)",
                     name, num(-p("g")), bodies);
}

// The swing leg's rows of the map: thighR = th2R - (parent's angle), shankR =
// beta + d1R/R - th2R, footR_level = -(beta + d1R/R) (kept flat), footR_rack = -d1R.
void swing_rows(MujocoModel& out, int row, int d1, int th2, int parent, double r, double beta) {
  out.J(row, th2) = 1;
  if (parent >= 0) out.J(row, parent) = -1;
  out.J(row + 1, d1) = r;
  out.J(row + 1, th2) = -1;
  out.J(row + 2, d1) = -r;
  out.J(row + 3, d1) = -1;
  out.q0(row + 1) = beta;
  out.q0(row + 2) = -beta;
}

}  // namespace

MujocoModel mujoco_model(const ParameterSet& p, const std::string& model, double rolling_sign) {
  const double r = rolling_sign / p("R"), beta = p("beta");
  MujocoModel out{model, "", {}, {}};
  if (model == "stance_torso" || model == "full_ss") {
    const bool full = model == "full_ss";
    const std::string torso =
        fmt::format(R"(<body name="torso" pos="0 0 {}">{}{}</body>)", num(p("l2")), hinge("torso"), inertial(p("b3"), p("m3"), p("I3")));
    const std::string swing = full ? swing_leg(p, p("l2")) : "";
    const std::string bodies = fmt::format(R"(<body name="shankL" pos="0 0 {}">{}{}{})"
                                           R"(<body name="thighL" pos="0 0 {}">{}{}{}{}</body></body>)",
                                           num(p("R")), slide("rackL"), hinge("shankL"), inertial(p("b1"), p("m1"), p("I1")), num(p("l1")),
                                           hinge("thighL"), stance_thigh_inertial(p), torso, swing);
    out.xml = document(model, p, bodies);
    const int n = full ? 5 : 3, nv = full ? 8 : 4;
    out.J = Eigen::MatrixXd::Zero(nv, n);
    out.q0 = Eigen::VectorXd::Zero(nv);
    // qpos: [rackL = d1L, shankL = beta + d1L/R, thighL = th2L - shankL, torso = th3 - th2L, (swing)]
    out.J(0, 0) = 1;
    out.J(1, 0) = r;
    out.J(2, 0) = -r;
    out.J(2, 1) = 1;
    out.J(3, 1) = -1;
    out.J(3, 2) = 1;
    out.q0(1) = beta;
    out.q0(2) = -beta;
    if (full) swing_rows(out, 4, 3, 4, 1, r, beta);  // the swing thigh hangs from the stance thigh
    return out;
  }
  if (model == "swing") {
    out.xml = document(model, p, swing_leg(p, 0));
    out.J = Eigen::MatrixXd::Zero(4, 2);
    out.q0 = Eigen::VectorXd::Zero(4);
    swing_rows(out, 0, 0, 1, -1, r, beta);  // from the fixed hip
    return out;
  }
  throw std::invalid_argument("no MuJoCo model for '" + model + "'");
}

}  // namespace biped
