#include "biped/joint_torques.hpp"

namespace biped {
namespace {

StanceTorso::Vector leg(const Q& v, int d1, int th2) { return StanceTorso::Vector(v(d1), v(th2), v(th3)); }

StanceTorso::Vector stance_torques(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd, int d1, int th2) {
  return bipedgen::stance_torso::inverse_dynamics(m.stance, leg(q, d1, th2), leg(qd, d1, th2), leg(qdd, d1, th2));
}

}  // namespace

TorqueModels torque_models(const ParameterSet& robot) {
  return {StanceTorso::constants(robot), Swing::constants(robot), FullSingleSupport::constants(robot),
          bipedgen::full_ss::body_masses(bipedgen::full_ss::make_params<double>(robot)), robot("m0") * robot("g"), robot("g")};
}

Q decoupled_torques(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd, bool double_support, double kappa) {
  const StanceTorso::Vector front = stance_torques(m, q, qd, qdd, d1L, th2L);
  Q tau;
  if (double_support) {
    // the rear leg with the torso is a stance_torso model too, from its own foot
    const StanceTorso::Vector rear = stance_torques(m, q, qd, qdd, d1R, th2R);
    tau << kappa * front(0), kappa * front(1), kappa * front(2) + (1 - kappa) * rear(2), (1 - kappa) * rear(0), (1 - kappa) * rear(1);
    return tau;
  }
  const Swing::Vector sw = bipedgen::swing::inverse_dynamics(m.swing, Swing::Vector(q(d1R), q(th2R)), Swing::Vector(qd(d1R), qd(th2R)),
                                                            Swing::Vector(qdd(d1R), qdd(th2R)));
  tau << front(0), front(1), front(2), sw(0), sw(1);
  return tau;
}

Eigen::Vector2d rear_sole_force(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd, double kappa) {
  namespace fs = bipedgen::full_ss;
  const fs::BodyPoints<double> a = fs::com_accelerations(m.full, q, qd, qdd);
  Eigen::Vector2d ground(0, m.foot_weight);
  for (int b = 0; b < fs::kBodies; ++b) ground += m.masses(b) * Eigen::Vector2d(a(0, b), a(1, b) + m.g);
  return (1 - kappa) * ground;
}

Q coupled_torques(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd, bool double_support, double kappa) {
  namespace fs = bipedgen::full_ss;
  const Q free = fs::inverse_dynamics(m.full, q, qd, qdd);
  if (!double_support) return free;
  return free - fs::soleR_jacobian(m.full, q).transpose() * rear_sole_force(m, q, qd, qdd, kappa);
}

}  // namespace biped
