#include "biped/mujoco/passive_mujoco_model.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "biped/mujoco/passive_replay.hpp"
#include "bipedgen/common/input_error.hpp"

namespace biped::passive {
namespace {

int geom_id(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_GEOM, name);
  if (id < 0) throw bipedgen::InternalError(std::string("the compass gait's generated floating MJCF has no geom '") + name + "'");
  return id;
}

// The heel strike close to plastic: damped (solref's dampratio), stiff (the time constant
// at least 2 timesteps, MuJoCo's floor), and an impedance near 1 from the first micrometre of
// penetration on.
void tune_contact(mjModel* m, std::ptrdiff_t g, const ReplayOptions& o) {
  m->geom_solref[mjNREF * g] = std::max(o.contact_timeconst, 2 * o.timestep);
  m->geom_solref[mjNREF * g + 1] = o.contact_dampratio;
  m->geom_solimp[mjNIMP * g] = 0.99;
  m->geom_solimp[mjNIMP * g + 1] = 0.999;
  m->geom_solimp[mjNIMP * g + 2] = 0.001;
  m->geom_friction[3 * g] = o.friction;
}

}  // namespace

PassiveMujocoModel passive_mujoco_model(const Params& p, double slope_rad, const ReplayOptions& o) {
  PassiveMujocoModel pm;
  pm.model = load_mjcf(std::string(impact_view::Traits::robot) + "_" + impact_view::Traits::name + ".xml", impact_view::mjcf(p));
  mjModel* m = pm.model.get();
  if (m->nq != kQpos || m->nv != kQpos) throw bipedgen::InternalError("the generated floating MJCF does not have the qpos its map names");
  m->opt.timestep = o.timestep;
  pm.floor = geom_id(m, "floor");
  // the floor turned by the slope about +y: its normal (sin, 0, cos), descending towards +x
  const std::ptrdiff_t floor = pm.floor;
  m->geom_quat[4 * floor] = std::cos(slope_rad / 2);
  m->geom_quat[4 * floor + 1] = 0;
  m->geom_quat[4 * floor + 2] = std::sin(slope_rad / 2);
  m->geom_quat[4 * floor + 3] = 0;
  m->geom_sameframe[pm.floor] = 0;  // the compiler marked it as its body's frame: MuJoCo would skip the turn
  tune_contact(m, pm.floor, o);
  for (int c = 0; c < impact_view::kContacts; ++c) {
    const std::ptrdiff_t g = geom_id(m, impact_view::kContactNames[static_cast<size_t>(c)]);
    if (m->geom_type[g] != mjGEOM_SPHERE) throw bipedgen::InternalError("a point foot of the generated MJCF is not a sphere");
    // the sphere's centre is its radius above the foot point along the leg: keep the foot point
    const double generated = m->geom_size[3 * g];
    m->geom_size[3 * g] = o.foot_radius;
    m->geom_rbound[g] = o.foot_radius;
    m->geom_pos[3 * g + 2] += o.foot_radius - generated;
    m->geom_sameframe[g] = 0;
    tune_contact(m, g, o);
    pm.feet[static_cast<size_t>(c)] = static_cast<int>(g);
    pm.contype[static_cast<size_t>(c)] = m->geom_contype[g];
  }
  pm.foot_radius = o.foot_radius;
  impact_view::qpos_map(p, pm.A, pm.b);
  const Eigen::FullPivLU<Eigen::Matrix<double, kQpos, kFloatingDof>> lu(pm.A);
  if (lu.rank() != kFloatingDof) throw bipedgen::InternalError("the compass gait's qpos map is not invertible");
  pm.A_inverse = lu.inverse();
  return pm;
}

void set_foot_contact(const PassiveMujocoModel& pm, int foot, bool on) {
  pm.model->geom_contype[pm.feet[static_cast<size_t>(foot)]] = on ? pm.contype[static_cast<size_t>(foot)] : 0;
}

Eigen::Vector2d foot_point(const PassiveMujocoModel& pm, const mjData* d, int foot) {
  const std::ptrdiff_t g = pm.feet[static_cast<size_t>(foot)];
  const mjtNum* centre = d->geom_xpos + 3 * g;
  const mjtNum* axes = d->geom_xmat + 9 * g;  // row-major: column 2 is the geom's z axis, along the leg
  return {centre[0] - pm.foot_radius * axes[2], centre[2] - pm.foot_radius * axes[8]};
}

}  // namespace biped::passive
