// The MuJoCo walker of `biped simulate`, piece by piece: the pose map against
// MuJoCo's own kinematics and the generated kinematics; the accelerations
// against MuJoCo's body accelerations; the floating-base inverse dynamics
// against MuJoCo's forward dynamics and, in single support, against the
// generated model's torques.
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <array>
#include <catch2/catch.hpp>
#include <random>

#include "biped/io/gait_file.hpp"
#include "biped/io/parameter_file.hpp"
#include "biped/mujoco/floating_inverse_dynamics.hpp"
#include "biped/mujoco/generated_controller.hpp"
#include "biped/mujoco/walker_mjcf.hpp"
#include "biped/mujoco/walker_pose.hpp"
#include "biped/planning/generated_models.hpp"
#include "biped/planning/walk.hpp"
#include "biped/planning/zmp_reference.hpp"
#include "bipedgen/paper_biped/full_ss.hpp"

using namespace biped;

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
  RobotGeometry geometry = geometry_of(robot);
  ModelHandle model = load_walker(robot, gait, {});

  // every 37th sample over the first two steps: both phases, both stance legs
  [[nodiscard]] std::vector<const WalkSample*> samples() const {
    std::vector<const WalkSample*> out;
    for (size_t i = 0; i < walk.samples.size() && walk.samples[i].step < 2; i += 37) out.push_back(&walk.samples[i]);
    return out;
  }
  static WalkerFrame frame(const WalkSample& s) { return {s.step % 2 == 0, s.stance_x}; }
  void set_state(mjData* d, const WalkSample& s) const {
    const WalkerVector q = walker_pose(k, geometry, level_soles(s.q), frame(s));
    const WalkerVector v = walker_velocity(k, geometry, level_soles(s.q), level_soles(s.qd), frame(s));
    for (int j = 0; j < kWalkerJoints; ++j) d->qpos[j] = q[static_cast<size_t>(j)], d->qvel[j] = v[static_cast<size_t>(j)];
  }
  [[nodiscard]] WalkerVector acceleration(const WalkSample& s) const {
    return walker_acceleration(k, geometry, level_soles(s.q), level_soles(s.qd), level_soles(s.qdd), frame(s));
  }
  [[nodiscard]] int foot(int side) const { return mj_name2id(model.get(), mjOBJ_BODY, side == 0 ? "footL" : "footR"); }
  // the sole centre in MuJoCo: R below the foot frame, along the foot's z axis
  Eigen::Vector2d sole(const mjData* d, int side) const {
    const std::array<double, 3> c = sole_centre(d, foot(side), robot.values.at("R"));
    return {c[0], c[2]};
  }
};

}  // namespace

TEST_CASE("walker_pose puts the stance sole flat at its place and the swing sole where the generated kinematics put it",
          "[mujoco][walker]") {
  const Fixture f;
  const DataHandle d = make_data(f.model.get());
  for (const WalkSample* s : f.samples()) {
    f.set_state(d.get(), *s);
    mj_kinematics(f.model.get(), d.get());
    const int stance = s->step % 2 == 0 ? 0 : 1;
    CHECK(f.sole(d.get(), stance).x() == Approx(s->stance_x).margin(1e-12));
    CHECK(f.sole(d.get(), stance).y() == Approx(0).margin(1e-12));
    for (int side = 0; side < 2; ++side) CHECK(d->xmat[9 * f.foot(side) + 6] == Approx(0).margin(1e-12));  // both soles level
    const Q local = stance == 0 ? s->q : swap_legs(s->q);
    const Eigen::Vector2d swing = bipedgen::paper_biped::full_ss::soleR_position(f.k, local);
    CHECK(f.sole(d.get(), 1 - stance).x() == Approx(s->stance_x + swing.x()).margin(1e-12));
    CHECK(f.sole(d.get(), 1 - stance).y() == Approx(swing.y()).margin(1e-12));
  }
}

TEST_CASE("measured_coordinates inverts walker_pose, the swing sole's pitch included", "[mujoco][walker]") {
  const Fixture f;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int n = 0; n < 200; ++n) {
    WalkerCoordinates c;
    for (int i = 0; i < 5; ++i) c.q(i) = u(rng);
    const bool left_stance = n % 2 == 0;
    (left_stance ? c.psiR : c.psiL) = u(rng);
    const WalkerVector j = walker_pose(f.k, f.geometry, c, {left_stance, 0.4});
    const WalkerCoordinates back = measured_coordinates(f.geometry, j.data());
    CHECK((back.q - c.q).cwiseAbs().maxCoeff() < 1e-14);
    CHECK(back.psiL == Approx(c.psiL).margin(1e-14));
    CHECK(back.psiR == Approx(c.psiR).margin(1e-14));
    CHECK(j[rackL] ==
          Approx(f.robot.values.at("R") * (j[levelL] + f.robot.values.at("beta"))).margin(1e-14));  // the rolling equality holds
    CHECK(j[rackR] == Approx(f.robot.values.at("R") * (j[levelR] + f.robot.values.at("beta"))).margin(1e-14));
  }
}

TEST_CASE("walker_velocity and walker_acceleration keep the stance sole still in MuJoCo's body kinematics", "[mujoco][walker]") {
  const Fixture f;
  mjModel* m = f.model.get();
  m->opt.disableflags |= mjDSBL_GRAVITY | mjDSBL_CONTACT;  // cacc then holds the bodies' own accelerations
  const DataHandle d = make_data(m);
  double moving_max = 0;
  for (const WalkSample* s : f.samples()) {
    f.set_state(d.get(), *s);
    mj_forward(m, d.get());
    const WalkerVector a = f.acceleration(*s);
    for (int j = 0; j < kWalkerJoints; ++j) d->qacc[j] = a[static_cast<size_t>(j)];
    mj_rnePostConstraint(m, d.get());
    const int stance = s->step % 2 == 0 ? 0 : 1;
    std::array<mjtNum, 6> velocity{}, acceleration{};
    mj_objectVelocity(m, d.get(), mjOBJ_BODY, f.foot(stance), velocity.data(), 0);
    mj_objectAcceleration(m, d.get(), mjOBJ_BODY, f.foot(stance), acceleration.data(), 0);
    for (int i = 0; i < 6; ++i) {
      CHECK(std::abs(velocity[i]) < 1e-9);
      CHECK(std::abs(acceleration[i]) < 1e-5);
    }
    // the swing sole does move (the check above could not pass by a frozen model)
    mj_objectVelocity(m, d.get(), mjOBJ_BODY, f.foot(1 - stance), velocity.data(), 0);
    if (s->phase == Phase::single_support) moving_max = std::max(moving_max, std::abs(velocity[3]));
  }
  CHECK(moving_max > 0.1);
}

TEST_CASE("the floating-base inverse dynamics balances MuJoCo's own inverse dynamics, the soles' wrenches mapped by mj_applyFT",
          "[mujoco][walker]") {
  // mj_inverse (its own pipeline, constraints disabled) gives M qacc + bias; the solution's
  // motor forces, rolling-equality forces and sole wrenches must add up to it.
  const Fixture f;
  mjModel* m = f.model.get();
  FloatingInverseDynamics inverse(m, f.robot.values.at("R"));
  m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_EQUALITY;
  const DataHandle d = make_data(m);
  const double R = f.robot.values.at("R");
  for (const WalkSample* s : f.samples()) {
    f.set_state(d.get(), *s);
    const WalkerVector a = f.acceleration(*s);
    const bool ds = s->phase == Phase::double_support, left_stance = s->step % 2 == 0;
    const SoleContacts soles{ds || left_stance, ds || !left_stance, !left_stance, 1 - s->kappa};
    const InverseDynamicsSolution sol = inverse.solve(walker_state(d->qpos), walker_state(d->qvel), a, soles);
    for (int j = 0; j < kWalkerJoints; ++j) d->qacc[j] = a[static_cast<size_t>(j)];
    mj_inverse(m, d.get());
    Eigen::VectorXd supplied = Eigen::VectorXd::Zero(m->nv);
    for (size_t i = 0; i < kWalkerActuated.size(); ++i) supplied(kWalkerActuated[i]) += sol.tau(static_cast<int>(i));
    supplied(rackL) += sol.equality(0), supplied(levelL) -= R * sol.equality(0);
    supplied(rackR) += sol.equality(1), supplied(levelR) -= R * sol.equality(1);
    const std::array<const SoleWrench*, 2> wrench = {&sol.left, &sol.right};
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector2d p = f.sole(d.get(), side);
      std::array<mjtNum, 3> force = {wrench[side]->fx, 0, wrench[side]->fz}, torque = {0, wrench[side]->my, 0}, point = {p.x(), 0, p.y()};
      mj_applyFT(m, d.get(), force.data(), torque.data(), point.data(), f.foot(side), supplied.data());
    }
    const Eigen::Map<const Eigen::VectorXd> needed(d->qfrc_inverse, m->nv);
    CHECK((supplied - needed).cwiseAbs().maxCoeff() < 1e-9 * needed.cwiseAbs().maxCoeff());
    if (ds) {  // the closing conditions: both centres of pressure at the sole centres, the horizontal split
      CHECK(sol.left.my == Approx(0).margin(1e-9));
      CHECK(sol.right.my == Approx(0).margin(1e-9));
      const SoleWrench& rear = left_stance ? sol.right : sol.left;
      CHECK(rear.fx == Approx(soles.rear_share * (sol.left.fx + sol.right.fx)).margin(1e-9));
    } else {  // the stance sole carries the whole robot: the generated vertical ground reaction
      const Q q = stance_first(s->q, left_stance), qd = stance_first(s->qd, left_stance), qdd = stance_first(s->qdd, left_stance);
      const TorqueModels tm = torque_models(f.robot);
      const double carried = bipedgen::paper_biped::full_ss::zmp_vertical_force(tm.full, q, qd, qdd) + tm.foot_weight;
      CHECK((left_stance ? sol.left : sol.right).fz == Approx(carried).epsilon(1e-7));  // (second differences in the accelerations)
    }
  }
}

TEST_CASE("in single support the inverse dynamics at the plan is the generated model's torques on the motors", "[mujoco][walker]") {
  const Fixture f;
  FloatingInverseDynamics inverse(f.model.get(), f.robot.values.at("R"));
  const DataHandle d = make_data(f.model.get());
  const double r = 1 / f.robot.values.at("R");
  int checked = 0;
  double level_keeping_max = 0;
  for (const WalkSample* s : f.samples()) {
    if (s->phase != Phase::single_support) continue;
    const bool left_stance = s->step % 2 == 0;
    f.set_state(d.get(), *s);
    const InverseDynamicsSolution sol =
        inverse.solve(walker_state(d->qpos), walker_state(d->qvel), f.acceleration(*s), {left_stance, !left_stance, false, 0});
    // motor rates = A [d1L th2L th3 d1R th2R psi_swing]'; power balance: A' tau = [Q; Q_psi].
    // Q_psi keeps the swing sole level, a reaction the paper's model leaves implicit: turning
    // the sole by psi about the gear (the rack following by R psi) lifts its mass by d1 psi,
    // so Q_psi = m0 (y'' + g) d1 with y'' the swing sole's vertical acceleration.
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    const std::array<int, 2> d1 = {d1L, d1R}, th2 = {th2L, th2R};
    for (int side = 0; side < 2; ++side) {
      const int row = 3 * side;
      A(row, th2[side]) = 1, A(row, th3) = -1;               // hip = th2 - th3
      A(row + 1, d1[side]) = r, A(row + 1, th2[side]) = -1;  // knee = phi - th2
      A(row + 2, d1[side]) = -r;                             // gear = psi - phi
    }
    A(left_stance ? 5 : 2, 5) = 1;                                               // the swing sole's pitch
    const auto flip = [&](const Q& v) { return stance_first(v, left_stance); };  // physical <-> stance first (its own inverse)
    const Q generalized = flip(bipedgen::paper_biped::full_ss::inverse_dynamics(f.k, flip(s->q), flip(s->qd), flip(s->qdd)));
    const double sole_vertical =
        bipedgen::paper_biped::full_ss::com_accelerations(f.k, flip(s->q), flip(s->qd), flip(s->qdd))(1, 6);  // footR
    Eigen::Matrix<double, 6, 1> rhs;
    rhs.head<5>() = generalized;
    rhs(5) = f.robot.values.at("m0") * (sole_vertical + f.robot.values.at("g")) * s->q(left_stance ? d1R : d1L);
    const Eigen::Matrix<double, 6, 1> expected = A.transpose().fullPivLu().solve(rhs);
    CHECK((sol.tau - expected).cwiseAbs().maxCoeff() < 1e-6 * expected.cwiseAbs().maxCoeff());
    level_keeping_max = std::max(level_keeping_max, std::abs(rhs(5)));
    ++checked;
  }
  CHECK(checked > 10);
  CHECK(level_keeping_max > 0.03);  // the level-keeping torque is there (up to ~0.1 N m): the check has teeth
}

TEST_CASE("the generated control's motor forces equal the floating-base inverse dynamics in both phases", "[mujoco][walker]") {
  const Fixture f;
  FloatingInverseDynamics inverse(f.model.get(), f.robot.values.at("R"));
  const GeneratedController generated(f.robot, f.gait, sole_inertia(f.robot, f.gait));
  const DataHandle d = make_data(f.model.get());
  std::array<int, 2> phases = {0, 0};
  for (const WalkSample* s : f.samples()) {
    const bool ds = s->phase == Phase::double_support, left_stance = s->step % 2 == 0;
    f.set_state(d.get(), *s);
    const SoleContacts soles{ds || left_stance, ds || !left_stance, !left_stance, 1 - s->kappa};
    const Eigen::Matrix<double, 6, 1> mujoco = inverse.solve(walker_state(d->qpos), walker_state(d->qvel), f.acceleration(*s), soles).tau;
    const PlanState plan{s->q, s->qd, s->qdd, ds, left_stance};
    const Eigen::Matrix<double, 6, 1> ours = generated.torques(plan, level_soles(s->q), level_soles(s->qd), level_soles(s->qdd));
    CHECK((ours - mujoco).cwiseAbs().maxCoeff() < 1e-6 * mujoco.cwiseAbs().maxCoeff());
    ++phases[ds ? 1 : 0];
  }
  CHECK(phases[0] > 10);
  CHECK(phases[1] > 3);
}

TEST_CASE("off the plan too, the two controllers give the same motor forces", "[mujoco][walker]") {
  // The measured state off the plan and the PD's acceleration: both controllers split double
  // support by kappa of that commanded motion (motion_kappa), so they must still agree. (Which
  // kappa, the plan's or the commanded motion's, made a 2 N m difference in a first version.)
  const Fixture f;
  FloatingInverseDynamics inverse(f.model.get(), f.robot.values.at("R"));
  const GeneratedController generated(f.robot, f.gait, sole_inertia(f.robot, f.gait));
  const TorqueModels tm = torque_models(f.robot);
  const DataHandle d = make_data(f.model.get());
  std::mt19937 rng(5);
  std::normal_distribution<double> off(0, 0.003);  // rad or m
  for (const WalkSample* s : f.samples()) {
    const bool ds = s->phase == Phase::double_support, left = s->step % 2 == 0;
    WalkerCoordinates measured = level_soles(s->q), rate = level_soles(s->qd);
    for (int i = 0; i < 5; ++i) rate.q(i) += 10 * off(rng);
    if (ds) {  // the rates along the closed chain (the rear sole stays on the floor)
      const bipedgen::paper_biped::full_ss::PointJacobian<double> J =
          bipedgen::paper_biped::full_ss::soleR_jacobian(f.k, stance_first(measured.q, left));
      Q local_rate = stance_first(rate.q, left);
      local_rate -= J.transpose() * (J * J.transpose()).ldlt().solve(J * local_rate);
      rate.q = stance_first(local_rate, left);
    } else {  // and the positions off too, where nothing closes the chain
      for (int i = 0; i < 5; ++i) measured.q(i) += off(rng);
    }
    const PlanState plan{s->q, s->qd, s->qdd, ds, left};
    const WalkerCoordinates wanted = desired_acceleration(f.k, plan, measured, rate, {});
    const WalkerFrame frame{left, s->stance_x};
    const WalkerVector qpos = walker_pose(f.k, f.geometry, measured, frame), qvel = walker_velocity(f.k, f.geometry, measured, rate, frame);
    const WalkerVector qacc = walker_acceleration(f.k, f.geometry, measured, rate, wanted, frame);
    const double kappa =
        ds ? motion_kappa(tm, stance_first(measured.q, left), stance_first(rate.q, left), stance_first(wanted.q, left), f.gait.step_length)
           : 1.0;
    const Eigen::Matrix<double, 6, 1> mujoco = inverse.solve(qpos, qvel, qacc, carrying_soles(ds, left, kappa)).tau;
    const Eigen::Matrix<double, 6, 1> ours = generated.torques(plan, measured, rate, wanted);
    CHECK((ours - mujoco).cwiseAbs().maxCoeff() < 1e-6 * mujoco.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("the generated ZMP is the centre of pressure of MuJoCo's floor wrenches for the same motion", "[mujoco][walker]") {
  // The floating-base inverse dynamics gives the soles' wrenches (Fx, Fz, My) the motion needs; their
  // centre of pressure, sum(x Fz - My) / sum(Fz), must be the generated ZMP (moment over force, the
  // stance sole's weight included). This caught the sign of the bodies' I w' term in a first version.
  const Fixture f;
  FloatingInverseDynamics inverse(f.model.get(), f.robot.values.at("R"));
  const DataHandle d = make_data(f.model.get());
  const TorqueModels tm = torque_models(f.robot);
  double rotation_effect = 0;
  for (const WalkSample* s : f.samples()) {
    const bool ds = s->phase == Phase::double_support, left_stance = s->step % 2 == 0;
    f.set_state(d.get(), *s);
    const InverseDynamicsSolution sol = inverse.solve(walker_state(d->qpos), walker_state(d->qvel), f.acceleration(*s),
                                                      {ds || left_stance, ds || !left_stance, !left_stance, 1 - s->kappa});
    mj_kinematics(f.model.get(), d.get());
    double moment = 0, force = 0;
    for (int side = 0; side < 2; ++side) {
      const SoleWrench& w = side == 0 ? sol.left : sol.right;
      moment += f.sole(d.get(), side).x() * w.fz - w.my;
      force += w.fz;
    }
    const Q q = stance_first(s->q, left_stance), qd = stance_first(s->qd, left_stance), qdd = stance_first(s->qdd, left_stance);
    const double generated = s->stance_x + bipedgen::paper_biped::full_ss::zmp_moment(tm.full, q, qd, qdd) /
                                               (bipedgen::paper_biped::full_ss::zmp_vertical_force(tm.full, q, qd, qdd) + tm.foot_weight);
    CHECK(moment / force == Approx(generated).margin(1e-9));
    CHECK(s->x_zmp == Approx(generated).margin(1e-9));  // and it is what the plan balanced
    rotation_effect = std::max(rotation_effect, std::abs(f.robot.values.at("I3") * s->qdd(th3)) / force);
  }
  CHECK(rotation_effect > 0.005);  // the torso's I w' alone moves the ZMP by more than 5 mm: the check has teeth
}
