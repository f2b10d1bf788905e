#include "biped/mujoco/replay_metrics.hpp"
#include "biped/planning/support_polygon.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace biped {
namespace {

// Row `id` of one of MuJoCo's per-object arrays of `width` numbers (xpos: 3, xmat: 9), the offset in ptrdiff_t.
const mjtNum* row_of(const mjtNum* array, int id, int width) { return array + static_cast<ptrdiff_t>(width) * id; }

// Centre of pressure and total normal force of the soles' contacts with the floor.
std::pair<double, double> centre_of_pressure(const mjModel* m, const mjData* d, int floor) {
  double fz = 0, moment = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 != floor && con.geom2 != floor) continue;
    std::array<mjtNum, 6> f{};
    mj_contactForce(m, d, c, f.data());
    const double normal = std::abs(f[0] * con.frame[2]);  // world z of the normal force
    fz += normal;
    moment += normal * con.pos[0];
  }
  return {fz > 1e-6 ? moment / fz : std::nan(""), fz};
}

// The normal force of each sole's contacts with the floor (left, right).
std::array<double, 2> sole_normal_forces(const mjModel* m, const mjData* d, int floor, const std::array<int, 2>& foot) {
  std::array<double, 2> fz{};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 != floor && con.geom2 != floor) continue;
    const int body = m->geom_bodyid[con.geom1 == floor ? con.geom2 : con.geom1];
    std::array<mjtNum, 6> f{};
    mj_contactForce(m, d, c, f.data());
    for (int side = 0; side < 2; ++side)
      if (body == foot[side]) fz[static_cast<size_t>(side)] += std::abs(f[0] * con.frame[2]);
  }
  return fz;
}

}  // namespace

StickFrame stick_frame(const mjModel* m, const mjData* d, double b3, double radius) {
  StickFrame f{d->time, {}};
  const auto body = [&](const char* name) { return mj_name2id(m, mjOBJ_BODY, name); };
  const auto xz = [](const mjtNum* v) { return std::array<double, 2>{v[0], v[2]}; };
  const int torso = body("torso");
  const double pitch = d->qpos[root_pitch];
  const mjtNum* torso_x = row_of(d->xpos, torso, 3);
  f.points[0] = {torso_x[0] + 2 * b3 * std::sin(pitch), torso_x[2] + 2 * b3 * std::cos(pitch)};
  f.points[1] = xz(torso_x);
  constexpr std::array<const char*, 2> shanks = {"shankL", "shankR"};
  constexpr std::array<const char*, 2> feet = {"footL", "footR"};
  constexpr std::array<int, 2> racks = {rackL, rackR};
  for (size_t side = 0; side < 2; ++side) {
    const int shank = body(shanks[side]), foot = body(feet[side]);
    const mjtNum* x = row_of(d->xpos, foot, 3);
    const mjtNum* R = row_of(d->xmat, foot, 9);  // row-major: column 0 is the foot's x axis, column 2 its z axis
    const double rack = d->qpos[racks[side]];
    f.points[2 + 3 * side] = xz(row_of(d->xpos, shank, 3));
    f.points[3 + 3 * side] = {x[0] - rack * R[0], x[2] - rack * R[6]};
    const std::array<double, 3> sole = sole_centre(d, foot, radius);
    f.points[4 + 3 * side] = {sole[0], sole[2]};
  }
  return f;
}

ReplayMetrics::ReplayMetrics(const mjModel* m, const ParameterSet& robot, GaitSpec gait, size_t timesteps) : m_(m), gait_(std::move(gait)) {
  const robot_model::Params<double> p = params_of(robot);
  R_ = p.R, beta_ = p.beta, b3_ = p.b3, leg_ = p.l1 + p.l2 + p.R;
  result_.samples.reserve(timesteps);
  double mass = 0;
  for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
  weight_ = mass * p.g;
  floor_ = mj_name2id(m, mjOBJ_GEOM, "floor");
  foot_[0] = mj_name2id(m, mjOBJ_BODY, "footL");
  foot_[1] = mj_name2id(m, mjOBJ_BODY, "footR");
  if (floor_ < 0 || foot_[0] < 0 || foot_[1] < 0)
    throw std::invalid_argument("ReplayMetrics: the model is not the walker (no floor or feet)");
  stick_every_ = std::max(1, static_cast<int>(std::lround(0.2 / m->opt.timestep)));
  result_.cop_margin_min = result_.planned_zmp_margin_min = 1e9;
}

void ReplayMetrics::record(const mjData* d, const PlanState& plan, const WalkSample& s, double planned_zmp) {
  record_cop(d, plan, s, planned_zmp);
  record_stance_slip(d, plan, s);
  for (int side = 0; side < 2; ++side) {
    const bool carrying = plan.double_support || (side == 0) == plan.left_stance;
    const mjtNum* R = row_of(d->xmat, foot_[side], 9);
    const double pitch = std::atan2(R[2], R[0]);  // the sole z axis's tilt towards +x
    if (carrying) result_.sole_tilt_max = std::max(result_.sole_tilt_max, std::abs(pitch));
  }
  for (const auto& [level, rack] : {std::pair{levelL, rackL}, std::pair{levelR, rackR}})
    result_.rolling_violation_max = std::max(result_.rolling_violation_max, std::abs(d->qpos[rack] - R_ * (d->qpos[level] + beta_)));
  record_fall(d);
  record_touchdowns(d);
  if (timesteps_++ % stick_every_ == 0) result_.stick_frames.push_back(stick_frame(m_, d, b3_, R_));
}

void ReplayMetrics::record_cop(const mjData* d, const PlanState& plan, const WalkSample& s, double planned_zmp) {
  const auto [cop, fz] = centre_of_pressure(m_, d, floor_);
  result_.samples.push_back({d->time, cop, planned_zmp, d->qpos[root_pitch], plan.q(th3), d->qpos[root_z], fz});
  const SupportPolygon polygon = support_polygon(gait_, s.stance_x, plan.double_support);
  const double planned_margin = polygon.margin(planned_zmp);
  if (planned_margin < 0 && result_.planned_zmp_margin_min >= 0) result_.planned_zmp_outside_at = d->time;
  result_.planned_zmp_margin_min = std::min(result_.planned_zmp_margin_min, planned_margin);
  if (fz < 0.05 * weight_) return;  // in the air: no centre of pressure
  const double e = cop - planned_zmp;
  err2_ += e * e;
  ++contact_samples_;
  result_.cop_error_max = std::max(result_.cop_error_max, std::abs(e));
  result_.cop_margin_min = std::min(result_.cop_margin_min, polygon.margin(cop));
}

// the stance sole's drift from where it was when its single support began
void ReplayMetrics::record_stance_slip(const mjData* d, const PlanState& plan, const WalkSample& s) {
  const int body = foot_[plan.left_stance ? 0 : 1];
  if (s.step != last_stance_step_ && !plan.double_support) {
    stance_sole_start_ = row_of(d->xpos, body, 3)[0];
    last_stance_step_ = s.step;
  }
  if (s.step == last_stance_step_)
    result_.foot_slip_max = std::max(result_.foot_slip_max, std::abs(row_of(d->xpos, body, 3)[0] - stance_sole_start_));
}

// A step is completed when a swung sole lands: it rose above half the swing clearance, and its
// floor contact carries again (normal force above 5 % of the weight) at least half a step ahead
// of where it last carried. Height and progress keep a rolling or tipping sole's contact
// chatter from counting as steps (the ablation's soles tip while it falls).
void ReplayMetrics::record_touchdowns(const mjData* d) {
  if (result_.fell) return;
  const std::array<double, 2> fz = sole_normal_forces(m_, d, floor_, foot_);
  for (size_t side = 0; side < 2; ++side) {
    const std::array<double, 3> sole = sole_centre(d, foot_[side], R_);
    if (sole[2] > 0.5 * gait_.swing_clearance) swung_[side] = true;
    if (fz[side] <= 0.05 * weight_) continue;
    if (swung_[side] && sole[0] - carried_at_[side] > 0.5 * gait_.step_length) ++result_.steps_completed;
    swung_[side] = false;
    carried_at_[side] = sole[0];
  }
}

void ReplayMetrics::record_fall(const mjData* d) {
  if (d->qpos[root_z] < 0.6 * leg_ || std::abs(d->qpos[root_pitch]) > 1.0) {
    result_.fell = true;
    result_.fell_at = d->time;
  }
}

void ReplayMetrics::record_instability(const mjData* /*d*/) {
  result_.fell = true;
  result_.fell_at = result_.samples.empty() ? 0 : result_.samples.back().t;
}

SimulationResult ReplayMetrics::finish() {
  result_.cop_error_rms = contact_samples_ > 0 ? std::sqrt(err2_ / contact_samples_) : 0;
  return std::move(result_);
}

}  // namespace biped
