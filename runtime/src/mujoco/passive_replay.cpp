#include "biped/mujoco/passive_replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "biped/mujoco/passive_mujoco_model.hpp"
#include "bipedgen/common/input_error.hpp"

namespace biped::passive {
namespace {

// Where each single_support coordinate is among the floating view's, by name (as biped passive maps them).
std::array<int, kDof> floating_index_of_stance_coordinates() {
  std::array<int, kDof> at{};
  for (int i = 0; i < kDof; ++i) {
    at[static_cast<size_t>(i)] = -1;
    for (int j = 0; j < kFloatingDof; ++j)
      if (std::strcmp(stance_view::kCoordinateNames[i], impact_view::kCoordinateNames[j]) == 0) at[static_cast<size_t>(i)] = j;
    if (at[static_cast<size_t>(i)] < 0) throw bipedgen::InternalError("a single_support coordinate is not one of the floating view's");
  }
  return at;
}

// A point in slope coordinates: along the slope (downhill) and above it.
struct OnSlope {
  double along = 0, above = 0;
};

}  // namespace

PassiveReplay replay_passive(const Params& p, double slope_rad, const State& fixed_point, const ReplayOptions& o) {
  const PassiveMujocoModel pm = passive_mujoco_model(p, slope_rad, o);
  mjModel* m = pm.model.get();
  const DataHandle data = make_data(m);
  mjData* d = data.get();
  const std::array<int, kDof> at = floating_index_of_stance_coordinates();
  const double cs = std::cos(slope_rad), sn = std::sin(slope_rad);
  const auto on_slope = [&](const Eigen::Vector2d& xz) { return OnSlope{cs * xz(0) - sn * xz(1), sn * xz(0) + cs * xz(1)}; };
  const double leg = p.a + p.b;

  // the fixed point, the floating view's base at the origin and at rest: the generated foot_st stands
  using FloatingVector = Eigen::Matrix<double, kFloatingDof, 1>;
  FloatingVector q = FloatingVector::Zero(), qd = FloatingVector::Zero();
  for (int i = 0; i < kDof; ++i) {
    q(at[static_cast<size_t>(i)]) = fixed_point(i);
    qd(at[static_cast<size_t>(i)]) = fixed_point(kDof + i);
  }
  Eigen::Map<Eigen::Matrix<double, kQpos, 1>>(d->qpos) = pm.A * q + pm.b;
  Eigen::Map<Eigen::Matrix<double, kQpos, 1>>(d->qvel) = pm.A * qd;

  // the model's state with the stance role on geom `stance`: the floating view's coordinates,
  // its legs swapped (the generated kSwapSource) when the stance foot is the generated foot_sw
  const auto model_state = [&](int stance) {
    FloatingVector fq = pm.A_inverse * (Eigen::Map<const Eigen::Matrix<double, kQpos, 1>>(d->qpos) - pm.b);
    FloatingVector fqd = pm.A_inverse * Eigen::Map<const Eigen::Matrix<double, kQpos, 1>>(d->qvel);
    if (stance == impact_view::kSwingContact) {
      const FloatingVector q0 = fq, qd0 = fqd;
      for (int i = impact_view::kBaseCoordinates; i < kFloatingDof; ++i) {
        fq(i) = impact_view::kSwapSign[static_cast<size_t>(i)] * q0(impact_view::kSwapSource[static_cast<size_t>(i)]);
        fqd(i) = impact_view::kSwapSign[static_cast<size_t>(i)] * qd0(impact_view::kSwapSource[static_cast<size_t>(i)]);
      }
    }
    State x;
    for (int i = 0; i < kDof; ++i) {
      x(i) = fq(at[static_cast<size_t>(i)]);
      x(kDof + i) = fqd(at[static_cast<size_t>(i)]);
    }
    return x;
  };
  const auto touching = [&](int foot) {
    const int g = pm.feet[static_cast<size_t>(foot)];
    for (int c = 0; c < d->ncon; ++c)
      if (d->contact[c].geom1 == g || d->contact[c].geom2 == g) return true;
    return false;
  };
  const auto normal_force = [&](int foot) {
    const int g = pm.feet[static_cast<size_t>(foot)];
    double f = 0;
    for (int c = 0; c < d->ncon; ++c) {
      if (d->contact[c].geom1 != g && d->contact[c].geom2 != g) continue;
      std::array<mjtNum, 6> force{};
      mj_contactForce(m, d, c, force.data());
      f += force[0];
    }
    return f;
  };

  PassiveReplay out;
  int stance = impact_view::kStanceContact;
  int leaving = -1;    // the old stance foot after a heel strike, until it has left the ground
  bool armed = false;  // the swing foot's contact on: it is in front of the stance foot
  set_foot_contact(pm, 1 - stance, !o.gate_swing_contact);
  double last_strike = 0, strike_speed = 0;
  bool impact_open = false;
  double airborne_from = -1;
  std::array<double, 2> previous_above{};
  OnSlope stance_start = on_slope(Eigen::Vector2d::Zero());
  const double timeout = 3 * std::sqrt(leg / p.g) * 2 * M_PI;  // no heel strike in this long: stopped
  const int sample_every = std::max(1, static_cast<int>(std::lround(o.sample_period / o.timestep)));
  out.samples.reserve(static_cast<size_t>(o.steps * (timeout / 3) / o.sample_period) + 2);  // a step a pendulum period
  out.steps.reserve(static_cast<size_t>(o.steps));
  out.armed_clearance_min = leg;
  mj_forward(m, d);
  for (int i = 0; i < 2; ++i) previous_above[static_cast<size_t>(i)] = on_slope(foot_point(pm, d, i)).above;
  for (long n = 0;; ++n) {
    mj_step1(m, d);  // the positions and the contacts at the current state
    const double t = d->time;
    const std::array<OnSlope, 2> feet = {on_slope(foot_point(pm, d, 0)), on_slope(foot_point(pm, d, 1))};
    std::array<double, 2> speed_above{};
    for (int i = 0; i < 2; ++i) {
      speed_above[static_cast<size_t>(i)] = (feet[static_cast<size_t>(i)].above - previous_above[static_cast<size_t>(i)]) / o.timestep;
      previous_above[static_cast<size_t>(i)] = feet[static_cast<size_t>(i)].above;
    }
    const int swing = 1 - stance;
    const auto& st = feet[static_cast<size_t>(stance)];
    const auto& sw = feet[static_cast<size_t>(swing)];
    const bool in_front = o.gate_swing_contact ? armed : leaving < 0 && sw.along > st.along;
    const bool struck = in_front && touching(swing);
    if (struck) {
      ReplayStep s;
      s.t = t;
      s.period = t - last_strike;
      s.length = sw.along - st.along;
      s.stance_foot = swing;
      s.after = model_state(swing);
      out.steps.push_back(s);
      last_strike = t;
      strike_speed = std::abs(speed_above[static_cast<size_t>(swing)]);
      impact_open = true;
      leaving = stance;
      stance = swing;
      armed = false;
      stance_start = sw;
    } else {
      if (armed) out.armed_clearance_min = std::min(out.armed_clearance_min, sw.above);
      if (leaving < 0 && !armed) out.scuff_depth_max = std::max(out.scuff_depth_max, -sw.above);
    }
    if (impact_open && speed_above[static_cast<size_t>(stance)] > -0.01 * strike_speed) {
      ReplayStep& s = out.steps.back();
      s.impact_duration = t - s.t;
      s.after.tail<kDof>() = model_state(stance).tail<kDof>();
      impact_open = false;
      stance_start = feet[static_cast<size_t>(stance)];
    }
    if (leaving >= 0 && !touching(leaving)) {
      if (o.gate_swing_contact) set_foot_contact(pm, leaving, false);
      leaving = -1;
    }
    const int now_swing = 1 - stance;
    if (o.gate_swing_contact && !armed && leaving < 0 &&
        feet[static_cast<size_t>(now_swing)].along > feet[static_cast<size_t>(stance)].along) {
      armed = true;
      set_foot_contact(pm, now_swing, true);
    }
    if (!touching(stance)) {  // the stance foot off the ground: the robot in the air
      if (airborne_from < 0) airborne_from = t;
      out.stance_airborne_max = std::max(out.stance_airborne_max, t - airborne_from);
    } else {
      airborne_from = -1;
    }
    if (!impact_open)
      out.stance_slip_max = std::max(out.stance_slip_max, std::abs(feet[static_cast<size_t>(stance)].along - stance_start.along));
    const State x = model_state(stance);
    // the hip: from the (current) stance foot point along the stance leg
    const double hip_above = feet[static_cast<size_t>(stance)].above + leg * std::cos(x(0) - slope_rad);
    if (n % sample_every == 0) {
      ReplaySample r;
      r.t = t;
      r.x = x;
      r.stance_foot = stance;
      r.hip_height = hip_above;
      r.swing_clearance = feet[static_cast<size_t>(1 - stance)].above;
      r.normal_force = normal_force(stance);
      out.samples.push_back(r);
    }
    if (static_cast<int>(out.steps.size()) >= o.steps && !impact_open) break;
    if (hip_above < 0.5 * leg || t - last_strike > timeout) {
      out.fell = true;
      out.fell_at = t;
      out.fell_why = hip_above < 0.5 * leg ? "the hip fell below half the leg's length above the slope"
                                           : "no heel strike in " + std::to_string(timeout) + " s";
      break;
    }
    mj_step2(m, d);
  }
  return out;
}

}  // namespace biped::passive
