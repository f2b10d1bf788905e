#include "biped/mujoco/replay_metrics.hpp"
#include "biped/mujoco/walker_pose.hpp"
#include "biped/planning/support_polygon.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include <utility>
#include "bipedgen/common/input_error.hpp"

namespace biped {
namespace {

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
std::array<double, 2> sole_normal_forces(const FloatingWalker& w, const mjData* d) {
  const int floor = w.floor_geom();
  std::array<double, 2> fz{};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 != floor && con.geom2 != floor) continue;
    const int geom = con.geom1 == floor ? con.geom2 : con.geom1;
    std::array<mjtNum, 6> f{};
    mj_contactForce(w.model(), d, c, f.data());
    for (int side = 0; side < 2; ++side)
      if (geom == w.contact_geom(side)) fz[static_cast<size_t>(side)] += std::abs(f[0] * con.frame[2]);
  }
  return fz;
}

int point_index(const char* name) {
  namespace fl = bipedgen::paper_biped::floating;
  for (int i = 0; i < fl::kPoints; ++i)
    if (std::string_view(fl::kPointNames[i]) == name) return i;
  throw bipedgen::InternalError(std::string("the floating view has no point '") + name + "'");
}

double torso_pitch(const FloatingQ& q) { return q(2) + q(kBaseCoordinates + th3); }  // the base's, then relative to it

}  // namespace

StickFrame stick_frame(const FloatingWalker& walker, const FloatingConstants& k, double b3, const mjData* d) {
  // torso tip, hip, then per leg (left, right) knee, circle centre a, sole centre
  static const std::array<int, 7> kPoints = {point_index("hip"),   point_index("kneeL"), point_index("aL"),   point_index("soleL"),
                                             point_index("kneeR"), point_index("aR"),    point_index("soleR")};
  const FloatingQ q = walker.state(d).floating_q();
  const bipedgen::paper_biped::floating::Points<double> p = bipedgen::paper_biped::floating::point_positions(k, q);
  const double pitch = torso_pitch(q);
  StickFrame f{d->time, {}};
  f.points[0] = {p(0, kPoints[0]) + 2 * b3 * std::sin(pitch), p(1, kPoints[0]) + 2 * b3 * std::cos(pitch)};
  for (size_t i = 0; i < kPoints.size(); ++i) f.points[i + 1] = {p(0, kPoints[i]), p(1, kPoints[i])};
  return f;
}

ReplayMetrics::ReplayMetrics(const FloatingWalker& walker, const ParameterSet& robot, GaitSpec gait, size_t timesteps)
    : walker_(walker), k_(Floating::constants(params_of(robot))), gait_(std::move(gait)) {
  const robot_model::Params<double> p = params_of(robot);
  b3_ = p.b3, leg_ = p.l1 + p.l2 + p.R;
  result_.samples.reserve(timesteps);
  const mjModel* m = walker.model();
  double mass = 0;
  for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
  weight_ = mass * p.g;
  stick_every_ = std::max(1, static_cast<int>(std::lround(0.2 / m->opt.timestep)));
  result_.cop_margin_min = result_.planned_zmp_margin_min = 1e9;
}

void ReplayMetrics::record(const mjData* d, const PlanState& plan, const WalkSample& s, double planned_zmp) {
  static const int hip = point_index("hip");
  const FloatingQ q = walker_.state(d).floating_q();
  const double pitch = torso_pitch(q), hip_height = bipedgen::paper_biped::floating::point_positions(k_, q)(1, hip);
  record_cop(d, plan, s, planned_zmp, pitch, hip_height);
  record_stance_slip(d, plan, s);
  for (int side = 0; side < 2; ++side) {
    const bool carrying = plan.double_support || (side == 0) == plan.left_stance;
    if (carrying) result_.sole_tilt_max = std::max(result_.sole_tilt_max, std::abs(walker_.contact_pitch(d, side)));
  }
  result_.rolling_violation_max = std::max(result_.rolling_violation_max, walker_.rolling_violation(d));
  record_fall(d->time, hip_height, pitch);
  record_touchdowns(d);
  if (timesteps_++ % stick_every_ == 0) result_.stick_frames.push_back(stick_frame(walker_, k_, b3_, d));
}

void ReplayMetrics::record_cop(const mjData* d, const PlanState& plan, const WalkSample& s, double planned_zmp, double torso_pitch,
                               double hip_height) {
  const auto [cop, fz] = centre_of_pressure(walker_.model(), d, walker_.floor_geom());
  result_.samples.push_back({d->time, cop, planned_zmp, torso_pitch, plan.q(th3), hip_height, fz});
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
  const double x = walker_.contact_point(d, stance_contact(plan.left_stance)).x();
  if (s.step != last_stance_step_ && !plan.double_support) {
    stance_sole_start_ = x;
    last_stance_step_ = s.step;
  }
  if (s.step == last_stance_step_) result_.foot_slip_max = std::max(result_.foot_slip_max, std::abs(x - stance_sole_start_));
}

// A step is completed when a swung sole lands: it rose above half the swing clearance, and its
// floor contact carries again (normal force above 5 % of the weight) at least half a step ahead
// of where it last carried. Height and progress keep a rolling or tipping sole's contact
// chatter from counting as steps (the ablation's soles tip while it falls).
void ReplayMetrics::record_touchdowns(const mjData* d) {
  if (result_.fell) return;
  const std::array<double, 2> fz = sole_normal_forces(walker_, d);
  for (size_t side = 0; side < 2; ++side) {
    const Eigen::Vector2d sole = walker_.contact_point(d, static_cast<int>(side));
    if (sole.y() > 0.5 * gait_.swing_clearance) swung_[side] = true;
    if (fz[side] <= 0.05 * weight_) continue;
    if (swung_[side] && sole.x() - carried_at_[side] > 0.5 * gait_.step_length) ++result_.steps_completed;
    swung_[side] = false;
    carried_at_[side] = sole.x();
  }
}

void ReplayMetrics::record_fall(double time, double hip_height, double torso_pitch) {
  if (hip_height < 0.6 * leg_ || std::abs(torso_pitch) > 1.0) {
    result_.fell = true;
    result_.fell_at = time;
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
