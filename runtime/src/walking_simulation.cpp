#include "biped/walking_simulation.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>

#include "biped/floating_inverse_dynamics.hpp"
#include "biped/models.hpp"

namespace biped {
namespace {

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// The plan at time t (linear between its samples), the torso held at its start for the ablation.
PlanState plan_at(const Walk& walk, double t, bool torso_fixed, const WalkSample** sample) {
  const double dt = walk.gait.sample_period;
  const size_t last = walk.samples.size() - 1;
  const size_t i = std::min(last - 1, static_cast<size_t>(std::max(0.0, t / dt)));
  const WalkSample &a = walk.samples[i], &b = walk.samples[i + 1];
  const double f = std::clamp((t - a.t) / dt, 0.0, 1.0);
  const bool same_step = a.step == b.step && a.phase == b.phase;  // do not blend across a phase switch
  const double w = same_step ? f : 0.0;
  *sample = &a;
  PlanState s{(1 - w) * a.q + w * b.q, (1 - w) * a.qd + w * b.qd, (1 - w) * a.qdd + w * b.qdd, a.phase == Phase::double_support,
              a.step % 2 == 0};
  if (torso_fixed) {
    s.q(th3) = walk.samples.front().q(th3);
    s.qd(th3) = s.qdd(th3) = 0;
  }
  return s;
}

WalkerCoordinates plan_coordinates(const Q& q) {
  WalkerCoordinates c;
  c.q = q;
  return c;
}

// Centre of pressure and total normal force of the soles' contacts with the floor.
std::pair<double, double> centre_of_pressure(const mjModel* m, mjData* d, int floor) {
  double fz = 0, moment = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 != floor && con.geom2 != floor) continue;
    mjtNum f[6];
    mj_contactForce(m, d, c, f);
    const double normal = std::abs(f[0] * con.frame[2]);  // world z of the normal force
    fz += normal;
    moment += normal * con.pos[0];
  }
  return {fz > 1e-6 ? moment / fz : std::nan(""), fz};
}

StickFrame stick_frame(const mjModel* m, const mjData* d, double b3, double radius) {
  StickFrame f{d->time, {}};
  const auto body = [&](const char* name) { return mj_name2id(m, mjOBJ_BODY, name); };
  const auto xz = [](const mjtNum* v) { return std::array<double, 2>{v[0], v[2]}; };
  const int torso = body("torso");
  const double pitch = d->qpos[root_pitch];
  f.points[0] = {d->xpos[3 * torso] + 2 * b3 * std::sin(pitch), d->xpos[3 * torso + 2] + 2 * b3 * std::cos(pitch)};
  f.points[1] = xz(d->xpos + 3 * torso);
  const char* const shanks[2] = {"shankL", "shankR"};
  const char* const feet[2] = {"footL", "footR"};
  const int racks[2] = {rackL, rackR};
  for (int side = 0; side < 2; ++side) {
    const int shank = body(shanks[side]), foot = body(feet[side]);
    const mjtNum* x = d->xpos + 3 * foot;
    const mjtNum* R = d->xmat + 9 * foot;  // row-major: column 0 is the foot's x axis, column 2 its z axis
    const double rack = d->qpos[racks[side]];
    f.points[static_cast<size_t>(2 + 3 * side)] = xz(d->xpos + 3 * shank);
    f.points[static_cast<size_t>(3 + 3 * side)] = {x[0] - rack * R[0], x[2] - rack * R[6]};
    f.points[static_cast<size_t>(4 + 3 * side)] = {x[0] - radius * R[2], x[2] - radius * R[8]};
  }
  return f;
}

}  // namespace

SimulationResult simulate_walk(const ParameterSet& p, const Walk& walk, const SimulationOptions& o) {
  const WalkerModel model = load_walker(p, walk.gait, o.contact);
  mjModel* m = model.get();
  const std::unique_ptr<mjData, DataDeleter> data(mj_makeData(m));
  mjData* d = data.get();
  const FullConstants k = FullSingleSupport::constants(p);
  const RobotGeometry geometry{p("R"), p("beta"), p("l1"), p("l2")};
  const GaitSpec& g = walk.gait;
  FloatingInverseDynamics inverse(m, p("R"));

  // start in the plan's first state, soles flat on the floor
  const WalkSample* sample = nullptr;
  const PlanState start = plan_at(walk, 0, o.torso_fixed, &sample);
  const WalkerFrame start_frame{start.left_stance, sample->stance_x};
  const WalkerVector q0 = walker_pose(k, geometry, plan_coordinates(start.q), start_frame);
  const WalkerVector v0 = walker_velocity(k, geometry, plan_coordinates(start.q), plan_coordinates(start.qd), start_frame);
  for (int j = 0; j < kWalkerJoints; ++j) d->qpos[j] = q0[static_cast<size_t>(j)], d->qvel[j] = v0[static_cast<size_t>(j)];
  mj_forward(m, d);

  SimulationResult r;
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  const int foot[2] = {mj_name2id(m, mjOBJ_BODY, "footL"), mj_name2id(m, mjOBJ_BODY, "footR")};
  const double end = walk.samples.back().t;
  double total_mass = 0;
  for (int b = 0; b < m->nbody; ++b) total_mass += m->body_mass[b];
  double err2 = 0;
  int contact_samples = 0;
  r.cop_margin_min = 1e9;
  double stance_foot_start = 0;
  int last_step = -1;
  const int every = static_cast<int>(std::lround(0.2 / o.contact.timestep));
  const int max_steps = static_cast<int>(end / o.contact.timestep) + 10;
  for (int n = 0; d->time < end && n < max_steps; ++n) {
    const PlanState plan = plan_at(walk, d->time, o.torso_fixed, &sample);
    const WalkSample& s = *sample;
    const WalkerCoordinates measured = measured_coordinates(geometry, d->qpos), rate = measured_rates(geometry, d->qvel);
    const WalkerCoordinates wanted = desired_acceleration(k, plan, measured, rate, o.gains);
    const WalkerFrame frame{plan.left_stance, s.stance_x};
    const WalkerVector qacc = walker_acceleration(k, geometry, measured, rate, wanted, frame);
    SoleContacts soles;
    soles.left = plan.double_support || plan.left_stance;
    soles.right = plan.double_support || !plan.left_stance;
    soles.left_is_rear = !plan.left_stance;
    soles.rear_share = 1 - s.kappa;
    const Eigen::Matrix<double, 6, 1> tau = inverse.solve(d->qpos, d->qvel, qacc, soles).tau;
    mju_zero(d->qfrc_applied, m->nv);
    for (size_t a = 0; a < kWalkerActuated.size(); ++a) d->qfrc_applied[kWalkerActuated[a]] = tau(static_cast<int>(a));
    mj_step(m, d);
    if (d->warning[mjWARN_BADQACC].number > 0) {  // MuJoCo reset the unstable simulation: that is a fall
      r.fell = true;
      r.fell_at = r.samples.empty() ? 0 : r.samples.back().t;
      break;
    }
    const auto [cop, fz] = centre_of_pressure(m, d, floor);
    const double hip_height = d->qpos[root_z];
    r.samples.push_back({d->time, cop, s.x_zmp, d->qpos[root_pitch], plan.q(th3), hip_height, fz});
    if (fz > 0.05 * total_mass * p("g")) {
      const double e = cop - s.x_zmp;
      err2 += e * e;
      ++contact_samples;
      r.cop_error_max = std::max(r.cop_error_max, std::abs(e));
      const double back = s.stance_x - (plan.double_support ? g.step_length : 0) - g.sole_length / 2;
      r.cop_margin_min = std::min(r.cop_margin_min, std::min(cop - back, s.stance_x + g.sole_length / 2 - cop));
    }
    // stance foot slip: the stance foot of this step, from its single-support start
    const int stance_body = foot[plan.left_stance ? 0 : 1];
    if (s.step != last_step && !plan.double_support) {
      stance_foot_start = d->xpos[3 * stance_body];
      last_step = s.step;
    }
    if (s.step == last_step) r.foot_slip_max = std::max(r.foot_slip_max, std::abs(d->xpos[3 * stance_body] - stance_foot_start));
    for (const auto& [level, rack] : {std::pair{levelL, rackL}, std::pair{levelR, rackR}})
      r.rolling_violation_max = std::max(r.rolling_violation_max, std::abs(d->qpos[rack] - p("R") * (d->qpos[level] + p("beta"))));
    if (hip_height < 0.6 * (p("l1") + p("l2") + p("R")) || std::abs(d->qpos[root_pitch]) > 1.0) {
      r.fell = true;
      r.fell_at = d->time;
      break;
    }
    r.steps_completed = static_cast<int>(d->time / g.step_period);
    if (n % every == 0) r.stick_frames.push_back(stick_frame(m, d, p("b3"), p("R")));
  }
  if (!r.fell) r.steps_completed = g.steps;
  r.cop_error_rms = contact_samples > 0 ? std::sqrt(err2 / contact_samples) : 0;
  return r;
}

}  // namespace biped
