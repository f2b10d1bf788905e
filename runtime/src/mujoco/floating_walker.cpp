#include "biped/mujoco/floating_walker.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <string>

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
// the rotational inertia of a plate of the sole's length, m L^2 / 12: it acts only when a sole
// tips (its pitch is the base's, and the plan keeps the base level).
void give_soles_inertia(mjModel* m, const std::array<int, Floating::contacts>& geoms) {
  for (const int g : geoms) {
    if (m->geom_type[g] != mjGEOM_BOX) continue;
    const int sole = m->geom_bodyid[g];
    const double length = 2 * m->geom_size[3 * g], x = m->geom_pos[3 * g], z = m->geom_pos[3 * g + 2] - m->geom_size[3 * g + 2];
    for (int b = 1; b < m->nbody; ++b) {
      const bool at_point = std::abs(m->body_pos[3 * b] - x) < 1e-12 && std::abs(m->body_pos[3 * b + 2] - z) < 1e-12;
      if ((b == sole || m->body_parentid[b] == sole) && m->body_jntnum[b] == 0 && at_point)
        for (int i = 0; i < 3; ++i) m->body_inertia[3 * b + i] = m->body_mass[b] * length * length / 12;
    }
  }
  const DataHandle d = make_data(m);
  mj_setConst(m, d.get());  // the constraint weights again, from the regular mass matrix
}

}  // namespace

FloatingWalker::FloatingWalker(const ParameterSet& robot, const WalkerContact& contact) {
  const fl::Params<double> p = params_of(robot);
  model_ = load_mjcf(std::string(Floating::name) + ".xml", Floating::mjcf(p));
  tune(model_.get(), contact);
  Floating::qpos_map(p, A_, b_);
  const Eigen::LDLT<Floating::Matrix<double>> normal(A_.transpose() * A_);
  left_inverse_ = normal.solve(A_.transpose());
  actuation_ = A_ * normal.solve(fl::actuation_matrix<double>());
  const mjModel* m = model_.get();
  if (m->nq != Floating::qpos || m->nv != Floating::qpos)
    throw bipedgen::InternalError("the generated floating MJCF does not have the qpos its map names");
  floor_ = geom_id(m, "floor");
  for (int c = 0; c < Floating::contacts; ++c) geoms_[static_cast<size_t>(c)] = geom_id(m, fl::kContactNames[static_cast<size_t>(c)]);
  give_soles_inertia(model_.get(), geoms_);
}

FloatingState FloatingWalker::state(const mjData* d) const {
  const Eigen::Map<const QposVector> qpos(d->qpos), qvel(d->qvel);
  return {left_inverse_ * (qpos - b_), left_inverse_ * qvel};
}

void FloatingWalker::set_state(mjData* d, const FloatingState& s) const {
  Eigen::Map<QposVector>(d->qpos) = A_ * s.q + b_;
  Eigen::Map<QposVector>(d->qvel) = A_ * s.qd;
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
    if (m->eq_type[e] != mjEQ_JOINT || m->eq_obj2id[e] < 0) continue;
    const int j1 = m->eq_obj1id[e], j2 = m->eq_obj2id[e];
    const bool hinge_slide = m->jnt_type[j1] == mjJNT_HINGE && m->jnt_type[j2] == mjJNT_SLIDE;
    const bool slide_hinge = m->jnt_type[j1] == mjJNT_SLIDE && m->jnt_type[j2] == mjJNT_HINGE;
    if (!hinge_slide && !slide_hinge) continue;
    const mjtNum* poly = m->eq_data + mjNEQDATA * e;  // joint1 = poly[0] + poly[1] joint2 (linear maps only)
    const double residual = d->qpos[m->jnt_qposadr[j1]] - poly[0] - poly[1] * d->qpos[m->jnt_qposadr[j2]];
    worst = std::max(worst, std::abs(hinge_slide ? residual / poly[1] : residual));
  }
  return worst;
}

}  // namespace biped
