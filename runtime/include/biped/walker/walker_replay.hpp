#pragma once
// The replay of an optimised step of a robot of the generic core in MuJoCo, step after step with
// the legs swapped, on the MJCF its floating view's header writes (no MuJoCo model written by
// hand). Generic over the pinned view (the optimiser's) and the floating view of the same robot:
// MuJoCo's state is read through the floating view's qpos map (qpos = A q + b, A square here),
// relabelled into the pinned view's coordinates through the leg swap when the other leg stands,
// the motors' torques come from the virtual constraints (virtual_constraints.hpp) and go back the
// same way as generalised forces (MuJoCo's qfrc_applied = A^-T tau: the motors act on their
// joints only, so no force reaches the base). The stance leg changes when the swing foot's geom
// touches the floor past mid-step.
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "biped/mujoco/mujoco_calls.hpp"
#include "biped/walker/virtual_constraints.hpp"
#include "biped/walker/walk_solution.hpp"
#include "biped/walker/walker_replay_result.hpp"

namespace biped {

// The pinned view's state from the floating one's (base first), leg 0 (the floating view's base
// leg) standing, or leg 1 through the leg swap; and generalised forces back.
template <class Pinned>
class LegRelabelling {
 public:
  using Vector = typename Pinned::template Vector<double>;
  explicit LegRelabelling(const typename Pinned::template Parameters<double>& p) : p_(p) {}
  // (q, q') of the pinned view: the floating view's own, or through the emitted leg swap.
  void state(const Vector& q, const Vector& qd, bool swapped, Vector& q_pinned, Vector& qd_pinned) const {
    if (swapped) {
      Pinned::swap_legs(p_, q, qd, q_pinned, qd_pinned);
    } else {
      q_pinned = q, qd_pinned = qd;
    }
  }
  // tau on the floating view's coordinates from tau on the pinned view's (the transpose of the map).
  [[nodiscard]] Vector force(const Vector& tau, bool swapped) const {
    if (!swapped) return tau;
    Vector out = Vector::Zero();
    for (int i = 0; i < Pinned::dof; ++i) out(Pinned::swap_source[i]) += Pinned::swap_sign[i] * tau(i);
    return out;
  }

 private:
  typename Pinned::template Parameters<double> p_;
};

template <class Pinned, class Floating>
WalkerReplay replay_walk(const Robot<Pinned>& r, const WalkSolution& plan, const WalkerReplayOptions& o) {
  constexpr int n = Pinned::dof, nf = Floating::dof, nb = Floating::base_coordinates;
  static_assert(nf == n + nb, "the floating view is the pinned view on a free base");
  static_assert(Floating::qpos == nf, "a square qpos map (no MuJoCo equality)");
  using VectorF = Eigen::Matrix<double, nf, 1>;
  using VectorP = typename Pinned::template Vector<double>;
  Eigen::Matrix<double, nf, nf> A;
  Eigen::Matrix<double, nf, 1> b;
  Floating::qpos_map(r.p, A, b);
  const Eigen::Matrix<double, nf, nf> A_inv = A.inverse();
  ModelHandle model = load_mjcf(std::string(Floating::robot) + ".floating.xml", Floating::mjcf(r.p));
  mjModel* m = model.get();
  m->opt.timestep = o.timestep;
  for (int g = 0; g < m->ngeom; ++g) {
    m->geom_friction[3 * g] = o.friction;
    m->geom_solref[mjNREF * g] = o.contact_timeconst > 0 ? o.contact_timeconst : 4 * o.timestep;
  }
  // leg 0's foot is the floating view's stance contact (its base), leg 1's its swing contact
  const std::array<int, 2> foot = {mj_name2id(m, mjOBJ_GEOM, Floating::contact_names[Floating::stance_contact]),
                                   mj_name2id(m, mjOBJ_GEOM, Floating::contact_names[Floating::swing_contact])};
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  DataHandle data = make_data(m);
  mjData* d = data.get();
  const VirtualConstraints<Pinned> control(r, plan, o.bandwidth, o.landing_depth);
  const LegRelabelling<Pinned> legs(r.p);

  VectorF q = VectorF::Zero(), qd = VectorF::Zero();  // the plan's first node, leg 0 standing at the origin
  q.template tail<n>() = plan.q.front();
  qd.template tail<n>() = plan.qd.front();
  Eigen::Map<Eigen::Matrix<double, nf, 1>>(d->qpos) = A * q + b;
  Eigen::Map<Eigen::Matrix<double, nf, 1>>(d->qvel) = A * qd;
  mj_forward(m, d);

  WalkerReplay out;
  out.coordinates.assign(Floating::coordinate_names, Floating::coordinate_names + nf);
  for (int j = 0; j < Pinned::actuated; ++j) out.motors.emplace_back(Pinned::coordinate_names[Pinned::actuated_coordinates[j]]);
  const auto touching = [&](int geom) {
    for (int c = 0; c < d->ncon; ++c)
      if ((d->contact[c].geom1 == geom && d->contact[c].geom2 == floor) || (d->contact[c].geom2 == geom && d->contact[c].geom1 == floor))
        return true;
    return false;
  };
  bool swapped = false;  // leg 1 standing
  double step_start = 0, stance_x = 0, error_square = 0, next_sample = 0;
  long ticks = 0;
  const double duration = (o.steps + 0.5) * plan.step_period * 2;  // time enough for the steps at half the plan's pace
  double fall_height = std::numeric_limits<double>::infinity();    // half the plan's lowest centre of mass
  for (const Eigen::VectorXd& node : plan.q) fall_height = std::min(fall_height, 0.5 * control.com(node)(1));
  while (d->time < duration) {
    q = A_inv * (Eigen::Map<const Eigen::Matrix<double, nf, 1>>(d->qpos) - b);
    qd = A_inv * Eigen::Map<const Eigen::Matrix<double, nf, 1>>(d->qvel);
    VectorP qp, qdp;
    legs.state(q.template tail<n>(), qd.template tail<n>(), swapped, qp, qdp);
    const auto cmd = control.command(qp, qdp);
    // touch-down: the swing foot on the floor past mid-step
    if (cmd.s > 0.5 && touching(foot[swapped ? 0 : 1])) {
      const auto at = contact_positions(r.k, qp);
      out.step_periods.push_back(d->time - step_start);
      out.step_lengths.push_back(at(0, Pinned::swing_contact));
      stance_x += at(0, Pinned::swing_contact);
      step_start = d->time;
      swapped = !swapped;
      if (++out.steps_walked == o.steps) break;
      continue;
    }
    // fallen: the centre of mass below half its lowest planned height, or no foot on the floor
    if (control.com(qp)(1) < fall_height || (!touching(foot[0]) && !touching(foot[1]) && d->time > step_start + 0.05)) {
      out.fell = true;
      out.fell_at = d->time;
      break;
    }
    VectorP tau = r.B * cmd.u;
    VectorF tau_f = VectorF::Zero();
    tau_f.template tail<n>() = legs.force(tau, swapped);
    Eigen::Map<Eigen::Matrix<double, nf, 1>>(d->qfrc_applied) = A_inv.transpose() * tau_f;
    out.torque_max = std::max(out.torque_max, cmd.u.cwiseAbs().maxCoeff());
    error_square += cmd.y.squaredNorm() / Pinned::actuated;
    ++ticks;
    if (d->time >= next_sample) {
      out.samples.push_back({d->time, out.steps_walked, q, cmd.u, cmd.s, cmd.y.cwiseAbs().maxCoeff()});
      next_sample += o.sample_period;
    }
    mj_step(m, d);
  }
  out.duration = d->time;
  out.distance = stance_x;
  out.output_error_rms = ticks > 0 ? std::sqrt(error_square / static_cast<double>(ticks)) : 0;
  return out;
}

}  // namespace biped
