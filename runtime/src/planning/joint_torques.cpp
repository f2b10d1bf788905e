#include "biped/planning/joint_torques.hpp"

#include "biped/planning/zmp_reference.hpp"

#include <stdexcept>
#include <string>

namespace biped {
namespace {

namespace fs = bipedgen::paper_biped::full_ss;

StanceTorso::Vector<double> leg(const Q& v, int d1, int th2) { return {v(d1), v(th2), v(th3)}; }

// A model's sines and cosines, picked from full_ss's at the indices `at`.
template <class Trig, size_t N>
Trig pick(const fs::Trig<double>& full, const std::array<int, N>& at) {
  Trig out{};
  for (size_t j = 0; j < N; ++j) out.s[j] = full.s[at[j]], out.c[j] = full.c[at[j]];
  return out;
}

StanceTorso::Vector<double> stance_torques(const TorqueModels& m, const fs::Trig<double>& tr, const Q& q, const Q& qd, const Q& qdd,
                                           bool rear) {
  const int d1 = rear ? d1R : d1L, th2 = rear ? th2R : th2L;
  const auto leg_trig = pick<bipedgen::paper_biped::stance_torso::Trig<double>>(tr, rear ? m.rear_angles : m.front_angles);
  return bipedgen::paper_biped::stance_torso::inverse_dynamics(m.stance, leg_trig, leg(q, d1, th2), leg(qd, d1, th2), leg(qdd, d1, th2));
}

// Where the angles `names` of a model sit among full_ss's; `rear` reads them on the rear leg (L -> R).
template <size_t N>
// NOLINTNEXTLINE(modernize-avoid-c-arrays): the generated name tables (kAngleNames) are C arrays
std::array<int, N> angle_indices(const char* const (&names)[N], bool rear) {
  std::array<int, N> at{};
  for (size_t j = 0; j < N; ++j) {
    std::string name = names[j];
    if (rear && name.back() == 'L') name.back() = 'R';
    at[j] = -1;
    for (int i = 0; i < fs::kAngles; ++i)
      if (name == fs::kAngleNames[i]) at[j] = i;
    if (at[j] < 0) throw std::logic_error("angle " + name + " is not one of full_ss's");
  }
  return at;
}

}  // namespace

TorqueModels torque_models(const ParameterSet& robot) {
  const robot_model::Params<double> p = params_of(robot);
  TorqueModels m{constants_of<StanceTorso>(robot),
                 constants_of<Swing>(robot),
                 constants_of<FullSingleSupport>(robot),
                 fs::body_masses(p),
                 p.m0 * p.g,
                 p.g,
                 {},
                 {},
                 {}};
  m.front_angles = angle_indices(bipedgen::paper_biped::stance_torso::kAngleNames, false);
  m.rear_angles = angle_indices(bipedgen::paper_biped::stance_torso::kAngleNames, true);
  m.swing_angles = angle_indices(bipedgen::paper_biped::swing::kAngleNames, false);
  return m;
}

double robot_zmp(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd) { return robot_zmp(m, fs::trig(m.full, q), q, qd, qdd); }

double robot_zmp(const TorqueModels& m, const fs::Trig<double>& tr, const Q& q, const Q& qd, const Q& qdd) {
  return fs::zmp_moment(m.full, tr, q, qd, qdd) / (fs::zmp_vertical_force(m.full, tr, q, qd, qdd) + m.foot_weight);
}

double motion_kappa(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd, double step_length) {
  return motion_kappa(m, fs::trig(m.full, q), q, qd, qdd, step_length);
}

double motion_kappa(const TorqueModels& m, const fs::Trig<double>& tr, const Q& q, const Q& qd, const Q& qdd, double step_length) {
  return kappa(robot_zmp(m, tr, q, qd, qdd), -step_length, true);
}

Q decoupled_torques(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd, bool double_support, double kappa) {
  return decoupled_torques(m, fs::trig(m.full, q), q, qd, qdd, double_support, kappa);
}

Q decoupled_torques(const TorqueModels& m, const fs::Trig<double>& tr, const Q& q, const Q& qd, const Q& qdd, bool double_support,
                    double kappa) {
  const StanceTorso::Vector<double> front = stance_torques(m, tr, q, qd, qdd, false);
  Q tau;
  if (double_support) {
    // the rear leg with the torso is a stance_torso model too, from its own foot
    const StanceTorso::Vector<double> rear = stance_torques(m, tr, q, qd, qdd, true);
    tau << kappa * front(0), kappa * front(1), kappa * front(2) + (1 - kappa) * rear(2), (1 - kappa) * rear(0), (1 - kappa) * rear(1);
    return tau;
  }
  const Swing::Vector<double> sw = bipedgen::paper_biped::swing::inverse_dynamics(
      m.swing, pick<bipedgen::paper_biped::swing::Trig<double>>(tr, m.swing_angles), Swing::Vector<double>(q(d1R), q(th2R)),
      Swing::Vector<double>(qd(d1R), qd(th2R)), Swing::Vector<double>(qdd(d1R), qdd(th2R)));
  tau << front(0), front(1), front(2), sw(0), sw(1);
  return tau;
}

Eigen::Vector2d rear_sole_force(const TorqueModels& m, const fs::BodyPoints<double>& com_accelerations, double kappa) {
  Eigen::Vector2d ground(0, m.foot_weight);
  for (int b = 0; b < fs::kBodies; ++b) ground += m.masses(b) * Eigen::Vector2d(com_accelerations(0, b), com_accelerations(1, b) + m.g);
  return (1 - kappa) * ground;
}

Eigen::Vector2d rear_sole_force(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd, double kappa) {
  return rear_sole_force(m, fs::com_accelerations(m.full, fs::trig(m.full, q), q, qd, qdd), kappa);
}

Q coupled_torques(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd, bool double_support, double kappa) {
  return coupled_torques(m, fs::trig(m.full, q), q, qd, qdd, double_support, kappa);
}

Q coupled_torques(const TorqueModels& m, const fs::Trig<double>& tr, const Q& q, const Q& qd, const Q& qdd, bool double_support,
                  double kappa) {
  if (!double_support) return fs::inverse_dynamics(m.full, tr, q, qd, qdd);
  return coupled_torques_for(m, tr, q, qd, qdd, rear_sole_force(m, fs::com_accelerations(m.full, tr, q, qd, qdd), kappa));
}

Q coupled_torques_for(const TorqueModels& m, const fs::Trig<double>& tr, const Q& q, const Q& qd, const Q& qdd,
                      const Eigen::Vector2d& rear_force) {
  return fs::inverse_dynamics(m.full, tr, q, qd, qdd) - fs::soleR_jacobian(m.full, tr, q).transpose() * rear_force;
}

}  // namespace biped
