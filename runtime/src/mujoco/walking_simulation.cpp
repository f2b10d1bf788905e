#include "biped/mujoco/walking_simulation.hpp"

#include <mujoco/mujoco.h>

#include "biped/mujoco/controller.hpp"
#include "biped/mujoco/replay_metrics.hpp"
#include "biped/mujoco/walker_pose.hpp"
#include "biped/planning/generated_models.hpp"
#include "biped/planning/work_limits.hpp"
#include "bipedgen/common/input_error.hpp"
#include "bipedgen/paper_biped/full_ss.hpp"

#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace biped {
namespace {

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
  PlanState s{(1 - w) * a.q + w * b.q,          (1 - w) * a.qd + w * b.qd, (1 - w) * a.qdd + w * b.qdd,
              a.phase == Phase::double_support, a.step % 2 == 0,           (1 - w) * a.kappa + w * b.kappa};
  if (torso_fixed) {
    s.q(th3) = walk.samples.front().q(th3);
    s.qd(th3) = s.qdd(th3) = 0;
  }
  return s;
}

// The ZMP of the motion followed (the plan, or the ablation's fixed torso), world x.
double followed_zmp(const TorqueModels& models, const PlanState& plan, double stance_x) {
  const bool left = plan.left_stance;
  return stance_x + robot_zmp(models, stance_first(plan.q, left), stance_first(plan.qd, left), stance_first(plan.qdd, left));
}

void check_options(const Walk& walk, const SimulationOptions& o) {
  if (walk.samples.size() < 2) throw bipedgen::InputError("simulate_walk: the walk has fewer than two samples");
  if (!(o.contact.timestep > 0 && o.contact.timestep <= 0.01))
    throw bipedgen::InputError("simulate_walk: the timestep must be in (0, 0.01] s");
  check_replay_size(walk.samples.back().t, o.contact.timestep);
  const SimulationOptions::Push& push = o.push;
  if (!std::isfinite(push.at) || !std::isfinite(push.force) || !(push.duration > 0) || !std::isfinite(push.duration))
    throw bipedgen::InputError("simulate_walk: the push needs a finite time and force and a positive duration");
}

// A model error may be in the mass distribution only: the plan's poses must fit the simulated robot.
void check_same_geometry(const ParameterSet& known, const ParameterSet& simulated) {
  using P = robot_model::Params<double>;
  const P k = params_of(known), s = params_of(simulated);
  constexpr std::array<std::pair<const char*, double P::*>, 5> kGeometry = {
      {{"l1", &P::l1}, {"l2", &P::l2}, {"R", &P::R}, {"beta", &P::beta}, {"g", &P::g}}};
  for (const auto& [key, member] : kGeometry)
    if (k.*member != s.*member)
      throw bipedgen::InputError(
          simulated.file + ": key '" + key + "' differs from " + known.file +
          ": a model error may change masses, inertias and centres of mass (m0 m1 m2 m m3 I1 I2 I3 b1 b2 b3), not the geometry");
}

}  // namespace

SimulationResult simulate_walk(const ParameterSet& robot, const Walk& walk, const SimulationOptions& options) {
  check_options(walk, options);
  if (options.true_robot) check_same_geometry(robot, *options.true_robot);
  const ParameterSet& simulated = options.true_robot ? *options.true_robot : robot;
  const FloatingWalker walker(simulated, options.contact);
  mjModel* m = walker.model();
  const DataHandle data = make_data(m);
  mjData* d = data.get();
  const FullConstants k = constants_of<FullSingleSupport>(robot);
  const FloatingConstants floating = Floating::constants(params_of(robot));
  const TorqueModels models = torque_models(robot);
  const double R = params_of(robot).R;
  // the controller's own MuJoCo walker: the robot it knows
  const std::optional<FloatingWalker> known =
      options.true_robot ? std::optional<FloatingWalker>(std::in_place, robot, options.contact) : std::nullopt;
  const std::unique_ptr<Controller> controller =
      make_controller(options.controller, known ? *known : walker, robot, walk.gait, options.split);

  // start in the plan's first state, soles flat on the floor
  const WalkSample* sample = nullptr;
  const PlanState start = plan_at(walk, 0, options.torso_fixed, &sample);
  walker.set_state(d, walker_state(floating, start.q, start.qd, {start.left_stance, sample->stance_x}));
  mj_forward(m, d);

  const int torso = mj_name2id(m, mjOBJ_BODY, "torso");
  const double end = walk.samples.back().t;
  const int max_steps = static_cast<int>(end / options.contact.timestep) + 10;
  ReplayMetrics metrics(walker, simulated, walk.gait, static_cast<size_t>(max_steps));
  std::vector<PoseFrame> frames;
  double next_frame = 0;
  for (int n = 0; d->time < end && n < max_steps && !metrics.fell(); ++n) {
    const PlanState plan = plan_at(walk, d->time, options.torso_fixed, &sample);
    const WalkSample& s = *sample;
    // computed torque: the plan's acceleration plus PD, through the inverse dynamics at the measured state
    const WalkerState measured = walker.state(d);
    const Q joints = absolute_joints(measured.q, R), rates = absolute_joints(measured.qd, R);
    const Q wanted = desired_acceleration(k, plan, joints, rates, options.gains);
    // in double support the floor holds both soles flat: the tie is not driven
    const WalkerQ qdd = walker_acceleration(
        floating, R, measured, wanted, plan.double_support ? 0 : level_tie(measured, plan.left_stance, options.gains), plan.left_stance);
    const WalkerForces tau = controller->forces({plan,
                                                 s.stance_x,
                                                 joints,
                                                 rates,
                                                 wanted,
                                                 measured,
                                                 qdd,
                                                 {d->qpos, static_cast<size_t>(m->nq)},
                                                 {d->qvel, static_cast<size_t>(m->nv)}});
    Eigen::Map<QposVector>(d->qfrc_applied) = walker.generalized_forces(tau);
    const bool pushed = d->time >= options.push.at && d->time < options.push.at + options.push.duration;
    d->xfrc_applied[6 * static_cast<ptrdiff_t>(torso)] = pushed ? options.push.force : 0;  // at the torso's centre of mass
    mj_step(m, d);
    if (d->warning[mjWARN_BADQACC].number > 0) {  // MuJoCo reset the unstable simulation
      metrics.record_instability(d);
      break;
    }
    metrics.record(d, plan, s, followed_zmp(models, plan, s.stance_x));
    if (options.frame_period > 0 && d->time >= next_frame) {
      frames.push_back({d->time, std::vector<double>(d->qpos, d->qpos + m->nq)});
      next_frame += options.frame_period;
    }
  }
  SimulationResult result = metrics.finish();
  result.pose_frames = std::move(frames);
  return result;
}

}  // namespace biped
