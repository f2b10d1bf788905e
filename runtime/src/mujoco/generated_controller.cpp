#include "biped/mujoco/generated_controller.hpp"

#include "bipedgen/paper_biped/full_ss.hpp"

namespace biped {

static_assert(bipedgen::paper_biped::floating::kActuatedCoordinates[0] == kBaseCoordinates && Floating::actuated == Q::RowsAtCompileTime,
              "the walker's actuated coordinates are the paper's five, in order");

GeneratedController::GeneratedController(const ParameterSet& robot, const GaitSpec& gait, std::array<double, 2> sole_inertia)
    : models_(torque_models(robot)), step_length_(gait.step_length), m0_(params_of(robot).m0), sole_inertia_(sole_inertia) {}

WalkerForces GeneratedController::torques(const PlanState& plan, const Q& measured, const Q& rate, const Q& acceleration,
                                          double tie_acceleration) const {
  namespace fs = bipedgen::paper_biped::full_ss;
  const bool left = plan.left_stance;
  const Q q = stance_first(measured, left), qd = stance_first(rate, left), qdd = stance_first(acceleration, left);
  // one set of sines and cosines and one of accelerations for the split, the torques and the tie
  const fs::Trig<double> tr = fs::trig(models_.full, q);
  const fs::BodyPoints<double> com_acc = fs::com_accelerations(models_.full, tr, q, qd, qdd);
  Eigen::Vector2d floor_on_other = Eigen::Vector2d::Zero();  // on the other sole (model's R): the rear one in double support
  const double kappa = plan.double_support ? motion_kappa(models_, tr, q, qd, qdd, step_length_) : 1.0;
  if (plan.double_support) floor_on_other = rear_sole_force(models_, com_acc, kappa);
  WalkerForces f;
  f.head<Q::RowsAtCompileTime>() = stance_first(coupled_torques_for(models_, tr, q, qd, qdd, floor_on_other), left);
  // The floor's moments on the soles at their centres: what the whole motion needs about the front
  // sole's centre, less the rear force's, on the front sole; on the rear one when it carries alone.
  const double moments =
      -fs::zmp_moment(models_.full, tr, q, qd, qdd) + fs::contact_positions(models_.full, tr, q)(0, 1) * floor_on_other.y();
  const bool rear_alone = plan.double_support && kappa <= 0;
  const double front_moment = rear_alone ? 0 : moments, rear_moment = rear_alone ? moments : 0;
  // the right sole: the model's R (swing or rear) in left stance, its stance sole in right stance
  const double rack = measured(d1R);
  double lift = 0, push = 0, moment = 0;
  if (left) {
    lift = com_acc(1, fs::kBodies - 1) + rack * tie_acceleration;  // footR, and what the tie adds
    push = floor_on_other.y();
    moment = rear_moment;
  } else {
    push = fs::zmp_vertical_force(models_.full, tr, q, qd, qdd) + models_.foot_weight - floor_on_other.y();
    moment = front_moment;
  }
  // the tie turns the swing sole: the right one in left stance, the base (the left sole) back in right stance
  const double turning = sole_inertia_[left ? 1 : 0];
  f(Q::RowsAtCompileTime) = m0_ * (lift + models_.g) * rack + turning * tie_acceleration - push * rack - moment;
  return f;
}

}  // namespace biped
