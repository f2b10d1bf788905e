#include "biped/mujoco/floating_walker.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bipedgen/common/input_error.hpp"

namespace biped {
namespace fl = bipedgen::paper_biped::floating;

namespace {

int geom_id(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_GEOM, name);
  if (id < 0) throw bipedgen::InternalError(std::string("the generated floating MJCF has no geom '") + name + "'");
  return id;
}

// Stiff contacts (solref 2 timesteps at the least: 0.04 mm of compression under the robot's
// weight at 1 ms; at 5 ms, 0.2 mm, the swing heel grazes the floor before touch-down) and
// stiff equalities (d = R theta held to micrometres; a solref below 2 timesteps is clamped by
// MuJoCo). No noslip pass: with torque-controlled legs it produced contact-force spikes of
// 10^4 N, and the soles do not creep without it (slip is measured).
void tune(mjModel* m, const WalkerContact& c) {
  m->opt.timestep = c.timestep;
  for (int g = 0; g < m->ngeom; ++g) {
    m->geom_solref[mjNREF * g] = std::max(c.contact_timeconst, 2 * c.timestep);
    m->geom_solref[mjNREF * g + 1] = 1;
  }
  for (int e = 0; e < m->neq; ++e) {
    m->eq_solref[mjNREF * e] = 2 * c.timestep;
    m->eq_solref[mjNREF * e + 1] = 1;
    m->eq_solimp[mjNIMP * e] = 0.999;
    m->eq_solimp[mjNIMP * e + 1] = 0.9999;
    m->eq_solimp[mjNIMP * e + 2] = 0.001;
  }
}

// A point mass on a sole, on the sole's hinge and slide, makes MuJoCo's unconstrained mass
// matrix singular (the two move it alike), and with it the constraint weights MuJoCo derives
// from it at compile time (the equalities then hardly hold). The masses at a sole's point get
// the rotational inertia of a plate of the sole's length, m L^2 / 12 (as a real foot has one).
std::array<double, Floating::contacts> give_soles_inertia(mjModel* m, const std::array<int, Floating::contacts>& geoms) {
  std::array<double, Floating::contacts> inertia{};
  for (size_t c = 0; c < geoms.size(); ++c) {
    const int g = geoms[c];
    if (m->geom_type[g] != mjGEOM_BOX) continue;
    const int sole = m->geom_bodyid[g];
    const double length = 2 * m->geom_size[3 * g], x = m->geom_pos[3 * g], z = m->geom_pos[3 * g + 2] - m->geom_size[3 * g + 2];
    for (int b = 1; b < m->nbody; ++b) {
      const double bx = b == sole ? 0 : m->body_pos[3 * b], bz = b == sole ? 0 : m->body_pos[3 * b + 2];  // in the sole's body
      const bool at_point = std::abs(bx - x) < 1e-12 && std::abs(bz - z) < 1e-12;
      if ((b != sole && m->body_parentid[b] != sole) || m->body_jntnum[b] != 0 || !at_point) continue;
      const double plate = m->body_mass[b] * length * length / 12;
      for (int i = 0; i < 3; ++i) m->body_inertia[3 * b + i] = plate;
      inertia[c] += plate;
    }
  }
  const DataHandle d = make_data(m);
  mj_setConst(m, d.get());  // the constraint weights again, from the regular mass matrix
  return inertia;
}

bool rolling_pair(const mjModel* m, int e) {
  if (m->eq_type[e] != mjEQ_JOINT || m->eq_obj2id[e] < 0) return false;
  const int t1 = m->jnt_type[m->eq_obj1id[e]], t2 = m->jnt_type[m->eq_obj2id[e]];
  return (t1 == mjJNT_HINGE && t2 == mjJNT_SLIDE) || (t1 == mjJNT_SLIDE && t2 == mjJNT_HINGE);
}

constexpr int kBaseDofs = 3;  // base_x, base_z, base_hinge: the first joints of the generated tree
static_assert(Floating::actuated + kTies == kWalkerDof - kBaseDofs, "every coordinate but the base's is driven");

int depth(const mjModel* m, int body) {
  int n = 0;
  for (; body > 0; body = m->body_parentid[body]) ++n;
  return n;
}

// The ties' directions in qpos: each turns the body deepest in the tree of those its tie names
// on that body's own joints, keeping the rolling equalities (J_eq E = [0; I] on those columns:
// the paper's tie rolls the right sole on its gear); then the ties are switched off (motors
// hold them instead).
Eigen::Matrix<double, Floating::qpos, kTies> untie(mjModel* m, const QposVector& on_manifold) {
  const DataHandle data = make_data(m);
  mjData* d = data.get();
  Eigen::Map<QposVector>(d->qpos) = on_manifold;
  mj_forward(m, d);
  Eigen::Matrix<double, Eigen::Dynamic, Floating::qpos> J =
      Eigen::Matrix<double, Eigen::Dynamic, Floating::qpos>::Zero(m->neq, Floating::qpos);
  for (int r = 0; r < d->nefc; ++r)
    if (d->efc_type[r] == mjCNSTR_EQUALITY)
      for (int c = 0; c < Floating::qpos; ++c) J(d->efc_id[r], c) = d->efc_J[static_cast<ptrdiff_t>(r) * m->nv + c];
  Eigen::Matrix<double, Floating::qpos, kTies> E = Eigen::Matrix<double, Floating::qpos, kTies>::Zero();
  int ties = 0;
  for (int e = 0; e < m->neq; ++e) {
    if (rolling_pair(m, e)) continue;
    if (ties == kTies) throw bipedgen::InternalError("the generated floating MJCF has more ties than the walker drives");
    int body = -1;
    for (int c = 0; c < Floating::qpos; ++c)
      if (J(e, c) != 0 && (body < 0 || depth(m, m->dof_bodyid[c]) > depth(m, body))) body = m->dof_bodyid[c];
    std::vector<int> own;
    for (int c = 0; c < Floating::qpos; ++c)
      if (m->dof_bodyid[c] == body) own.push_back(c);
    Eigen::MatrixXd Jown(m->neq, static_cast<Eigen::Index>(own.size()));
    for (size_t i = 0; i < own.size(); ++i) Jown.col(static_cast<Eigen::Index>(i)) = J.col(own[i]);
    Eigen::VectorXd unit = Eigen::VectorXd::Zero(m->neq);
    unit(e) = 1;
    const Eigen::VectorXd turn = Jown.colPivHouseholderQr().solve(unit);
    if ((Jown * turn - unit).cwiseAbs().maxCoeff() > 1e-12)
      throw bipedgen::InternalError("a tie of the generated floating MJCF cannot turn its last body alone");
    for (size_t i = 0; i < own.size(); ++i) E(own[i], ties) = turn(static_cast<Eigen::Index>(i));
    m->eq_active[e] = 0;
    ++ties;
  }
  if (ties != kTies) throw bipedgen::InternalError("the generated floating MJCF has fewer ties than the walker drives");
  return E;
}

// The motors: the hinges off the base (hips, knees, the shanks' and the soles' gears); the slides
// that a rolling equality ties to a hinge (the racks) follow it, as in the robot. Driving a rack
// instead makes the light foot a fast unstable mode of the torque-controlled stance leg (the soft
// equality then carries the whole ankle torque). The motor torques tau_m do the work of the
// generalized forces f on every motion: W_m^T tau_m = S f, W_m the motors' rows of the map.
Eigen::Matrix<double, Floating::qpos, Floating::actuated + kTies> motor_forces(const mjModel* m, const WalkerMap& W) {
  constexpr int kForces = Floating::actuated + kTies;
  std::vector<int> motors;
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_type[j] == mjJNT_HINGE && m->jnt_dofadr[j] >= kBaseDofs) motors.push_back(m->jnt_dofadr[j]);
  if (static_cast<int>(motors.size()) != kForces)
    throw bipedgen::InternalError("the generated floating MJCF does not have one hinge off the base per actuated coordinate and tie");
  Eigen::Matrix<double, kForces, kForces> Wm;
  for (int i = 0; i < kForces; ++i) Wm.row(i) = W.row(motors[static_cast<size_t>(i)]).tail<kForces>();
  const Eigen::FullPivLU<Eigen::Matrix<double, kForces, kForces>> lu(Wm.transpose());
  if (!lu.isInvertible()) throw bipedgen::InternalError("the walker's motors cannot do the actuated coordinates' work");
  const Eigen::Matrix<double, kForces, kForces> to_motors = lu.inverse();
  Eigen::Matrix<double, Floating::qpos, kForces> B = Eigen::Matrix<double, Floating::qpos, kForces>::Zero();
  for (int i = 0; i < kForces; ++i) B.row(motors[static_cast<size_t>(i)]) = to_motors.row(i);
  return B;
}

}  // namespace

FloatingWalker::FloatingWalker(const ParameterSet& robot, const WalkerContact& contact) {
  const fl::Params<double> p = params_of(robot);
  model_ = load_mjcf(std::string(Floating::name) + ".xml", Floating::mjcf(p));
  mjModel* m = model_.get();
  if (m->nq != Floating::qpos || m->nv != Floating::qpos)
    throw bipedgen::InternalError("the generated floating MJCF does not have the qpos its map names");
  tune(m, contact);
  floor_ = geom_id(m, "floor");
  for (int c = 0; c < Floating::contacts; ++c) geoms_[static_cast<size_t>(c)] = geom_id(m, fl::kContactNames[static_cast<size_t>(c)]);
  sole_inertia_ = give_soles_inertia(m, geoms_);
  Eigen::Matrix<double, Floating::qpos, Floating::dof> A;
  Floating::qpos_map(p, A, b_);
  map_ << A, untie(m, b_);
  const Eigen::LDLT<Eigen::Matrix<double, kWalkerDof, kWalkerDof>> normal(map_.transpose() * map_);
  left_inverse_ = normal.solve(map_.transpose());
  actuation_ = motor_forces(m, map_);
}

Eigen::Matrix<double, kWalkerDof, Floating::actuated + kTies> FloatingWalker::selection() {
  Eigen::Matrix<double, kWalkerDof, Floating::actuated + kTies> S = Eigen::Matrix<double, kWalkerDof, Floating::actuated + kTies>::Zero();
  S.topLeftCorner<Floating::dof, Floating::actuated>() = fl::actuation_matrix<double>();
  S.bottomRightCorner<kTies, kTies>().setIdentity();
  return S;
}

WalkerState FloatingWalker::state(const mjData* d) const {
  const Eigen::Map<const QposVector> qpos(d->qpos), qvel(d->qvel);
  return {left_inverse_ * (qpos - b_), left_inverse_ * qvel};
}

void FloatingWalker::set_state(mjData* d, const WalkerState& s) const {
  Eigen::Map<QposVector>(d->qpos) = map_ * s.q + b_;
  Eigen::Map<QposVector>(d->qvel) = map_ * s.qd;
}

Eigen::Vector2d FloatingWalker::contact_point(const mjData* d, int contact) const {
  const int g = contact_geom(contact);
  const mjModel* m = model_.get();
  const double half_height = m->geom_type[g] == mjGEOM_BOX ? m->geom_size[3 * g + 2] : m->geom_size[3 * g];
  const mjtNum* centre = d->geom_xpos + 3 * g;
  const mjtNum* axes = d->geom_xmat + 9 * g;  // row-major: column 2 is the geom's z axis
  return {centre[0] - half_height * axes[2], centre[2] - half_height * axes[8]};
}

double FloatingWalker::contact_pitch(const mjData* d, int contact) const {
  const mjtNum* axes = d->geom_xmat + 9 * contact_geom(contact);
  return std::atan2(axes[2], axes[0]);
}

double FloatingWalker::rolling_violation(const mjData* d) const {
  const mjModel* m = model_.get();
  double worst = 0;
  for (int e = 0; e < m->neq; ++e) {
    if (!rolling_pair(m, e)) continue;
    const int j1 = m->eq_obj1id[e], j2 = m->eq_obj2id[e];
    const bool hinge_slide = m->jnt_type[j1] == mjJNT_HINGE;
    const mjtNum* poly = m->eq_data + mjNEQDATA * e;  // joint1 = poly[0] + poly[1] joint2 (linear maps only)
    const double residual = d->qpos[m->jnt_qposadr[j1]] - poly[0] - poly[1] * d->qpos[m->jnt_qposadr[j2]];
    worst = std::max(worst, std::abs(hinge_slide ? residual / poly[1] : residual));
  }
  return worst;
}

}  // namespace biped
