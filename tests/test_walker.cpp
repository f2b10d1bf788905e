// The MuJoCo walker of `biped simulate`, piece by piece: the generated floating
// MJCF and its map against MuJoCo's own kinematics and equalities; the plan's
// poses and accelerations against MuJoCo's body kinematics; the floating-base
// inverse dynamics against MuJoCo's own inverse dynamics and, in single
// support, against the generated model's torques.
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <array>
#include <catch2/catch.hpp>
#include <random>

#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/mujoco/floating_inverse_dynamics.hpp"
#include "biped/mujoco/floating_walker.hpp"
#include "biped/mujoco/generated_controller.hpp"
#include "biped/mujoco/walk_tracking.hpp"
#include "biped/mujoco/walker_pose.hpp"
#include "biped/planning/generated_models.hpp"
#include "biped/planning/walk.hpp"
#include "bipedgen/paper_biped/full_ss.hpp"

using namespace biped;
namespace fs = bipedgen::paper_biped::full_ss;

namespace {

// The default robot, and one with a shank offset beta, a longer shank and a heavier torso
// (the default has beta = 0, which would hide a missing or misplaced beta).
ParameterSet robot_variant(int which) {
  ParameterSet p = load_parameters(BIPED_ROBOT_FILE);
  if (which == 1) {
    p.values["beta"] = 0.05;
    p.values["l1"] = 0.45;
    p.values["m3"] = 14.0;
    p.file = "variant";
  }
  return p;
}

struct Fixture {
  explicit Fixture(int which = GENERATE(0, 1)) : robot(robot_variant(which)) {}
  ParameterSet robot;
  GaitSpec gait = load_gait(BIPED_GAIT_FILE);
  Walk walk = plan_walk(robot, gait);
  FullConstants k = constants_of<FullSingleSupport>(robot);
  FloatingConstants floating = Floating::constants(params_of(robot));
  double R = params_of(robot).R;
  FloatingWalker walker{robot, {}};

  // every 37th sample over the first two steps: both phases, both stance legs
  [[nodiscard]] std::vector<const WalkSample*> samples() const {
    std::vector<const WalkSample*> out;
    for (size_t i = 0; i < walk.samples.size() && walk.samples[i].step < 2; i += 37) out.push_back(&walk.samples[i]);
    return out;
  }
  static WalkerFrame frame(const WalkSample& s) { return {s.step % 2 == 0, s.stance_x}; }
  [[nodiscard]] WalkerState state(const WalkSample& s) const { return walker_state(floating, s.q, s.qd, frame(s)); }
  [[nodiscard]] WalkerQ acceleration(const WalkSample& s, double tie = 0) const {
    return walker_acceleration(floating, R, state(s), s.qdd, tie, s.step % 2 == 0);
  }
  [[nodiscard]] int sole_body(int side) const { return walker.model()->geom_bodyid[walker.contact_geom(side)]; }
};

// MuJoCo's equality rows of the constraint Jacobian (dense: the walker is small) after mj_forward.
Eigen::MatrixXd equality_jacobian(const mjModel* m, const mjData* d) {
  Eigen::MatrixXd J(0, m->nv);
  for (int r = 0; r < d->nefc; ++r) {
    if (d->efc_type[r] != mjCNSTR_EQUALITY) continue;
    J.conservativeResize(J.rows() + 1, Eigen::NoChange);
    for (int c = 0; c < m->nv; ++c) J(J.rows() - 1, c) = d->efc_J[r * m->nv + c];
  }
  return J;
}

}  // namespace

TEST_CASE("the walker's map keeps MuJoCo's rolling equalities, its tie is the tendon's length, state() inverts set_state()",
          "[mujoco][walker]") {
  const Fixture f;
  mjModel* m = f.walker.model();
  const DataHandle d = make_data(m);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  REQUIRE(m->ntendon == 1);
  int tie = -1;
  for (int e = 0; e < m->neq; ++e)
    if (m->eq_type[e] == mjEQ_TENDON) tie = e;
  REQUIRE(tie >= 0);
  const double held_at = m->eq_data[mjNEQDATA * tie];  // the tendon's length where the generated model holds it
  for (int n = 0; n < 100; ++n) {
    WalkerState s;
    for (int i = 0; i < kWalkerDof; ++i) s.q(i) = u(rng), s.qd(i) = 3 * u(rng);
    f.walker.set_state(d.get(), s);
    mj_forward(m, d.get());
    const Eigen::MatrixXd J = equality_jacobian(m, d.get());
    REQUIRE(J.rows() == 2);  // the two rolling soles (the tie is a motor's)
    double position = 0;
    for (int r = 0; r < d->nefc; ++r)
      if (d->efc_type[r] == mjCNSTR_EQUALITY) position = std::max(position, std::abs(d->efc_pos[r]));
    CHECK(position < 1e-12);
    CHECK((J * Eigen::Map<const Eigen::VectorXd>(d->qvel, m->nv)).cwiseAbs().maxCoeff() < 1e-12);  // the rates too
    CHECK(d->ten_length[0] - held_at == Approx(s.q(kTie)).margin(1e-12));  // the swing sole's tie to the base: MuJoCo's fixed tendon
    const WalkerState back = f.walker.state(d.get());
    CHECK((back.q - s.q).cwiseAbs().maxCoeff() < 1e-13);
    CHECK((back.qd - s.qd).cwiseAbs().maxCoeff() < 1e-13);
    CHECK(f.walker.rolling_violation(d.get()) < 1e-13);
  }
}

TEST_CASE("walker_state puts the stance sole flat at its place and the swing sole where full_ss puts it", "[mujoco][walker]") {
  const Fixture f;
  const DataHandle d = make_data(f.walker.model());
  for (const WalkSample* s : f.samples()) {
    f.walker.set_state(d.get(), f.state(*s));
    mj_kinematics(f.walker.model(), d.get());
    const int stance = s->step % 2 == 0 ? 0 : 1;
    CHECK(f.walker.contact_point(d.get(), stance).x() == Approx(s->stance_x).margin(1e-12));
    CHECK(f.walker.contact_point(d.get(), stance).y() == Approx(0).margin(1e-12));
    for (int side = 0; side < 2; ++side) CHECK(f.walker.contact_pitch(d.get(), side) == Approx(0).margin(1e-12));  // both soles level
    const Eigen::Vector2d swing = fs::soleR_position(f.k, stance_first(s->q, stance == 0));
    CHECK(f.walker.contact_point(d.get(), 1 - stance).x() == Approx(s->stance_x + swing.x()).margin(1e-12));
    CHECK(f.walker.contact_point(d.get(), 1 - stance).y() == Approx(swing.y()).margin(1e-12));
  }
}

TEST_CASE("walker_state's rates and walker_acceleration keep the stance sole still in MuJoCo's body kinematics", "[mujoco][walker]") {
  // with the tie accelerated too: it turns the right sole, and in right stance the base back
  const Fixture f;
  mjModel* m = f.walker.model();
  m->opt.disableflags |= mjDSBL_GRAVITY | mjDSBL_CONTACT | mjDSBL_EQUALITY;  // cacc then holds the bodies' own accelerations
  const DataHandle d = make_data(m);
  double moving_max = 0;
  for (const WalkSample* s : f.samples()) {
    for (const double tie : {0.0, 0.7}) {
      f.walker.set_state(d.get(), f.state(*s));
      mj_forward(m, d.get());
      Eigen::Map<QposVector>(d->qacc) = f.walker.qacc(f.acceleration(*s, tie));
      mj_rnePostConstraint(m, d.get());
      const int stance = s->step % 2 == 0 ? 0 : 1;
      std::array<mjtNum, 6> velocity{}, acceleration{};
      mj_objectVelocity(m, d.get(), mjOBJ_GEOM, f.walker.contact_geom(stance), velocity.data(), 0);
      mj_objectAcceleration(m, d.get(), mjOBJ_GEOM, f.walker.contact_geom(stance), acceleration.data(), 0);
      for (int i = 0; i < 6; ++i) {
        CHECK(std::abs(velocity[i]) < 1e-12);
        CHECK(std::abs(acceleration[i]) < 1e-10);
      }
      // the swing sole does move, and turns as the tie says (the checks above could not pass by a frozen model)
      mj_objectVelocity(m, d.get(), mjOBJ_GEOM, f.walker.contact_geom(1 - stance), velocity.data(), 0);
      mj_objectAcceleration(m, d.get(), mjOBJ_GEOM, f.walker.contact_geom(1 - stance), acceleration.data(), 0);
      CHECK(acceleration[1] == Approx(stance == 0 ? tie : -tie).margin(1e-10));  // angular, about y
      if (s->phase == Phase::single_support) moving_max = std::max(moving_max, std::abs(velocity[3]));
    }
  }
  CHECK(moving_max > 0.1);
}

TEST_CASE("the floating-base inverse dynamics balances MuJoCo's own inverse dynamics up to MuJoCo's equality forces", "[mujoco][walker]") {
  // mj_inverse (its own pipeline, constraints disabled) gives M qacc + bias; the generalized forces
  // and the soles' wrenches (mapped by mj_applyFT) must leave only what MuJoCo's equality
  // constraints can carry: a combination of the rows of its equality Jacobian.
  const Fixture f;
  mjModel* m = f.walker.model();
  FloatingInverseDynamics inverse(f.walker);
  const DataHandle d = make_data(m);
  double carried = 0;
  for (const WalkSample* s : f.samples()) {
    f.walker.set_state(d.get(), f.state(*s));
    mj_forward(m, d.get());
    const Eigen::MatrixXd Jeq = equality_jacobian(m, d.get());
    const WalkerQ a = f.acceleration(*s);
    const bool ds = s->phase == Phase::double_support, left_stance = s->step % 2 == 0;
    const SoleContacts soles{ds || left_stance, ds || !left_stance, !left_stance, 1 - s->kappa};
    const InverseDynamicsSolution sol =
        inverse.solve({d->qpos, static_cast<size_t>(m->nq)}, {d->qvel, static_cast<size_t>(m->nv)}, a, soles);
    Eigen::Map<QposVector>(d->qacc) = f.walker.qacc(a);
    m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_EQUALITY;
    mj_inverse(m, d.get());
    m->opt.disableflags &= ~(mjDSBL_CONTACT | mjDSBL_EQUALITY);
    Eigen::VectorXd supplied = f.walker.generalized_forces(sol.tau);
    const std::array<const SoleWrench*, 2> wrench = {&sol.left, &sol.right};
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector2d p = f.walker.contact_point(d.get(), side);
      std::array<mjtNum, 3> force = {wrench[side]->fx, 0, wrench[side]->fz}, torque = {0, wrench[side]->my, 0}, point = {p.x(), 0, p.y()};
      mj_applyFT(m, d.get(), force.data(), torque.data(), point.data(), f.sole_body(side), supplied.data());
    }
    const Eigen::Map<const Eigen::VectorXd> needed(d->qfrc_inverse, m->nv);
    const Eigen::VectorXd rest = needed - supplied;
    const Eigen::VectorXd lambda = Jeq.transpose().colPivHouseholderQr().solve(rest);
    CHECK((rest - Jeq.transpose() * lambda).cwiseAbs().maxCoeff() < 1e-9 * needed.cwiseAbs().maxCoeff());
    carried = std::max(carried, rest.cwiseAbs().maxCoeff() / needed.cwiseAbs().maxCoeff());
    if (ds) {  // the closing conditions: both centres of pressure at the sole centres, the horizontal split
      CHECK(sol.left.my == Approx(0).margin(1e-9));
      CHECK(sol.right.my == Approx(0).margin(1e-9));
      const SoleWrench& rear = left_stance ? sol.right : sol.left;
      CHECK(rear.fx == Approx(soles.rear_share * (sol.left.fx + sol.right.fx)).margin(1e-9));
    } else {  // the stance sole carries the whole robot: the generated vertical ground reaction
      const Q q = stance_first(s->q, left_stance), qd = stance_first(s->qd, left_stance), qdd = stance_first(s->qdd, left_stance);
      const TorqueModels tm = torque_models(f.robot);
      const double carried = fs::zmp_vertical_force(tm.full, q, qd, qdd) + tm.foot_weight;
      CHECK((left_stance ? sol.left : sol.right).fz == Approx(carried).epsilon(1e-10));
    }
  }
  CHECK(carried > 1e-3);  // the rolling equalities do carry forces
}

TEST_CASE("in single support the inverse dynamics at the plan is full_ss's torques, and a tie force", "[mujoco][walker]") {
  const Fixture f;
  FloatingInverseDynamics inverse(f.walker);
  const DataHandle d = make_data(f.walker.model());
  int checked = 0;
  double level_keeping_max = 0;
  for (const WalkSample* s : f.samples()) {
    if (s->phase != Phase::single_support) continue;
    const bool left_stance = s->step % 2 == 0;
    f.walker.set_state(d.get(), f.state(*s));
    const InverseDynamicsSolution sol =
        inverse.solve({d->qpos, Floating::qpos}, {d->qvel, Floating::qpos}, f.acceleration(*s), {left_stance, !left_stance, false, 0});
    const auto flip = [&](const Q& v) { return stance_first(v, left_stance); };  // physical <-> stance first (its own inverse)
    const Q expected = flip(fs::inverse_dynamics(f.k, flip(s->q), flip(s->qd), flip(s->qdd)));
    CHECK((sol.tau.head<5>() - expected).cwiseAbs().maxCoeff() < 1e-10 * expected.cwiseAbs().maxCoeff());
    level_keeping_max = std::max(level_keeping_max, std::abs(sol.tau(5)));
    ++checked;
  }
  CHECK(checked > 10);
  CHECK(level_keeping_max > 0.03);  // the tie's motor works (the level-keeping torque, up to ~0.1 N m here): the checks have teeth
}

TEST_CASE("the generated control's forces equal the floating-base inverse dynamics in both phases", "[mujoco][walker]") {
  const Fixture f;
  FloatingInverseDynamics inverse(f.walker);
  const GeneratedController generated(f.robot, f.gait, {f.walker.sole_inertia(0), f.walker.sole_inertia(1)});
  const DataHandle d = make_data(f.walker.model());
  std::array<int, 2> phases = {0, 0};
  for (const WalkSample* s : f.samples()) {
    const bool ds = s->phase == Phase::double_support, left_stance = s->step % 2 == 0;
    f.walker.set_state(d.get(), f.state(*s));
    const SoleContacts soles{ds || left_stance, ds || !left_stance, !left_stance, 1 - s->kappa};
    const PlanState plan{s->q, s->qd, s->qdd, ds, left_stance};
    const WalkerForces mujoco = inverse.solve({d->qpos, Floating::qpos}, {d->qvel, Floating::qpos}, f.acceleration(*s), soles).tau;
    const WalkerForces ours = generated.torques(plan, s->q, s->qd, s->qdd);
    CHECK((ours - mujoco).cwiseAbs().maxCoeff() < 1e-9 * mujoco.cwiseAbs().maxCoeff());
    if (!ds && left_stance) {  // a turning swing sole: the tie's force (the legs' then differ by the sole's coupling, a few mN m)
      const double turning = inverse.solve({d->qpos, Floating::qpos}, {d->qvel, Floating::qpos}, f.acceleration(*s, 0.7), soles).tau(5);
      CHECK(generated.torques(plan, s->q, s->qd, s->qdd, 0.7)(5) == Approx(turning).epsilon(1e-9));
    }
    ++phases[ds ? 1 : 0];
  }
  CHECK(phases[0] > 10);
  CHECK(phases[1] > 3);
}

TEST_CASE("off the plan too, the two controllers give the same forces", "[mujoco][walker]") {
  // The measured state off the plan and the PD's acceleration: both controllers split double
  // support by kappa of that commanded motion (motion_kappa), so they must still agree. (Which
  // kappa, the plan's or the commanded motion's, made a 2 N m difference in a first version.)
  const Fixture f;
  FloatingInverseDynamics inverse(f.walker);
  const GeneratedController generated(f.robot, f.gait, {f.walker.sole_inertia(0), f.walker.sole_inertia(1)});
  const TorqueModels tm = torque_models(f.robot);
  const DataHandle d = make_data(f.walker.model());
  std::mt19937 rng(5);
  std::normal_distribution<double> off(0, 0.003);  // rad or m
  for (const WalkSample* s : f.samples()) {
    const bool ds = s->phase == Phase::double_support, left = s->step % 2 == 0;
    Q measured = s->q, rate = s->qd;
    for (int i = 0; i < 5; ++i) rate(i) += 10 * off(rng);
    if (ds) {  // the rates along the closed chain (the rear sole stays on the floor)
      const fs::PointJacobian<double> J = fs::soleR_jacobian(f.k, stance_first(measured, left));
      Q local_rate = stance_first(rate, left);
      local_rate -= J.transpose() * (J * J.transpose()).ldlt().solve(J * local_rate);
      rate = stance_first(local_rate, left);
    } else {  // and the positions off too, where nothing closes the chain
      for (int i = 0; i < 5; ++i) measured(i) += off(rng);
    }
    const PlanState plan{s->q, s->qd, s->qdd, ds, left};
    const Q wanted = desired_acceleration(f.k, plan, measured, rate, {});
    const WalkerState state = walker_state(f.floating, measured, rate, {left, s->stance_x});
    f.walker.set_state(d.get(), state);
    const WalkerQ qdd = walker_acceleration(f.floating, f.R, state, wanted, 0, left);
    const double kappa =
        ds ? motion_kappa(tm, stance_first(measured, left), stance_first(rate, left), stance_first(wanted, left), f.gait.step_length) : 1.0;
    const InverseDynamicsSolution sol =
        inverse.solve({d->qpos, Floating::qpos}, {d->qvel, Floating::qpos}, qdd, carrying_soles(ds, left, kappa));
    const WalkerForces mujoco = sol.tau;
    const WalkerForces ours = generated.torques(plan, measured, rate, wanted);
    INFO("ds " << ds << " left " << left << " ours " << ours.transpose() << " mujoco " << mujoco.transpose() << " R " << sol.right.fx << " "
               << sol.right.fz << " " << sol.right.my << " L " << sol.left.fz << " " << sol.left.my << " d1R " << measured(d1R));
    CHECK((ours - mujoco).cwiseAbs().maxCoeff() < 1e-9 * mujoco.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("a turning swing sole: the generated tie force follows MuJoCo's in both stances", "[mujoco][walker]") {
  // The level-keeping law turns the swing sole in single support: the right one by the tie in left
  // stance, the base (the left sole) back by it in right stance. The paper's model holds its soles
  // level by fiat; the generated controller adds each sole's inertia against the tie. What it still
  // leaves out is the sole's coupling to the racks, a few mN m per rad/s^2 (docs/mujoco.md): without
  // the right stance's inertia the tie had no feedback there, and the replay diverged (560 rad/s^2).
  const Fixture f;
  FloatingInverseDynamics inverse(f.walker);
  const GeneratedController generated(f.robot, f.gait, {f.walker.sole_inertia(0), f.walker.sole_inertia(1)});
  const DataHandle d = make_data(f.walker.model());
  std::array<int, 2> stances = {0, 0};
  for (const WalkSample* s : f.samples()) {
    if (s->phase == Phase::double_support) continue;
    const bool left = s->step % 2 == 0;
    f.walker.set_state(d.get(), f.state(*s));
    const PlanState plan{s->q, s->qd, s->qdd, false, left};
    const SoleContacts soles{left, !left, false, 0};
    // the part of each controller's forces that a unit tie acceleration adds
    const auto mujoco_at = [&](double tie) {
      const WalkerQ qdd = walker_acceleration(f.floating, f.R, f.state(*s), s->qdd, tie, left);
      return WalkerForces(inverse.solve({d->qpos, Floating::qpos}, {d->qvel, Floating::qpos}, qdd, soles).tau);
    };
    const WalkerForces mujoco = mujoco_at(1) - mujoco_at(0);
    const WalkerForces ours = generated.torques(plan, s->q, s->qd, s->qdd, 1) - generated.torques(plan, s->q, s->qd, s->qdd, 0);
    INFO("left stance " << left << " ours " << ours.transpose() << " mujoco " << mujoco.transpose());
    CHECK(ours(Floating::actuated) > 0.4 * mujoco(Floating::actuated));  // the tie's own inertia: what feeds the level-keeping law back
    CHECK(ours(Floating::actuated) < 2.5 * mujoco(Floating::actuated));
    CHECK((ours - mujoco).cwiseAbs().maxCoeff() < 0.02);  // N m per rad/s^2
    ++stances[left ? 0 : 1];
  }
  CHECK(stances[0] > 5);
  CHECK(stances[1] > 5);
}

TEST_CASE("the generated ZMP is the centre of pressure of MuJoCo's floor wrenches for the same motion", "[mujoco][walker]") {
  // The floating-base inverse dynamics gives the soles' wrenches (Fx, Fz, My) the motion needs; their
  // centre of pressure, sum(x Fz - My) / sum(Fz), must be the generated ZMP (moment over force, the
  // stance sole's weight included). This caught the sign of the bodies' I w' term in a first version.
  const Fixture f;
  FloatingInverseDynamics inverse(f.walker);
  const DataHandle d = make_data(f.walker.model());
  const TorqueModels tm = torque_models(f.robot);
  double rotation_effect = 0;
  for (const WalkSample* s : f.samples()) {
    const bool ds = s->phase == Phase::double_support, left_stance = s->step % 2 == 0;
    f.walker.set_state(d.get(), f.state(*s));
    const InverseDynamicsSolution sol = inverse.solve({d->qpos, Floating::qpos}, {d->qvel, Floating::qpos}, f.acceleration(*s),
                                                      {ds || left_stance, ds || !left_stance, !left_stance, 1 - s->kappa});
    mj_kinematics(f.walker.model(), d.get());
    double moment = 0, force = 0;
    for (int side = 0; side < 2; ++side) {
      const SoleWrench& w = side == 0 ? sol.left : sol.right;
      moment += f.walker.contact_point(d.get(), side).x() * w.fz - w.my;
      force += w.fz;
    }
    const Q q = stance_first(s->q, left_stance), qd = stance_first(s->qd, left_stance), qdd = stance_first(s->qdd, left_stance);
    const double generated =
        s->stance_x + fs::zmp_moment(tm.full, q, qd, qdd) / (fs::zmp_vertical_force(tm.full, q, qd, qdd) + tm.foot_weight);
    CHECK(moment / force == Approx(generated).margin(1e-9));
    CHECK(s->x_zmp == Approx(generated).margin(1e-9));  // and it is what the plan balanced
    rotation_effect = std::max(rotation_effect, std::abs(f.robot.values.at("I3") * s->qdd(th3)) / force);
  }
  CHECK(rotation_effect > 0.005);  // the torso's I w' alone moves the ZMP by more than 5 mm: the check has teeth
}
