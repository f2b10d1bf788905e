#pragma once
// Joint torques (8) along the gait. Single support: by the paper's decoupled
// models (stance_torso for [d1L, th2L, th3], swing for [d1R, th2R] with the
// hip held fixed) and by the coupled full_ss model. Double support: the
// kappa-blend of 3.2, stance_torso evaluated for the front and for the rear leg.
#include "biped/planning/generated_models.hpp"
#include "biped/planning/lower_body.hpp"

#include <array>

namespace biped {

struct TorqueModels {
  StanceTorso::Constants<double> stance;
  Swing::Constants<double> swing;
  FullConstants full;
  Eigen::Matrix<double, 1, bipedgen::paper_biped::full_ss::kBodies> masses;
  double foot_weight;  // m0 g of the stance foot
  double g;
  // where each model's angles sit among full_ss's (kAngleNames): the front and rear legs' stance_torso, the swing
  std::array<int, bipedgen::paper_biped::stance_torso::kAngles> front_angles{}, rear_angles{};
  std::array<int, bipedgen::paper_biped::swing::kAngles> swing_angles{};
};

TorqueModels torque_models(const ParameterSet& robot);

// The robot's ZMP for a motion (stance sole first, its frame): the generated moment over the
// vertical force of the moving bodies, the stance sole's weight at its centre included.
double robot_zmp(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd);
double robot_zmp(const TorqueModels& m, const bipedgen::paper_biped::full_ss::Trig<double>& tr, const Q& q, const Q& qd, const Q& qdd);
// kappa (19) of that ZMP in double support, the front sole's share (zmp_reference.hpp's kappa:
// the rear sole centre one step behind).
double motion_kappa(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd, double step_length);
double motion_kappa(const TorqueModels& m, const bipedgen::paper_biped::full_ss::Trig<double>& tr, const Q& q, const Q& qd, const Q& qdd,
                    double step_length);

// [F1L, T2L, T3, F1R, T2R] (full_ss order), the decoupled / blended torques.
Q decoupled_torques(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd, bool double_support, double kappa);
// The same with full_ss's sines and cosines at q given (one set for both kinds of torques).
Q decoupled_torques(const TorqueModels& m, const bipedgen::paper_biped::full_ss::Trig<double>& tr, const Q& q, const Q& qd, const Q& qdd,
                    bool double_support, double kappa);
// The coupled torques of full_ss. In single support: its inverse dynamics.
// In double support the rear sole is held by the ground force lambda too,
// H q'' + c + G = tau + J^T lambda, and the system is redundant; lambda is
// taken as the rear foot's share (1 - kappa) of the whole ground reaction
// sum m (a + g) (the paper's kappa, applied consistently), then
// tau = H q'' + c + G - J^T lambda.
Q coupled_torques(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd, bool double_support = false, double kappa = 1);
Q coupled_torques(const TorqueModels& m, const bipedgen::paper_biped::full_ss::Trig<double>& tr, const Q& q, const Q& qd, const Q& qdd,
                  bool double_support, double kappa);
// tau = H q'' + c + G - J^T lambda for a given lambda on the rear sole.
Q coupled_torques_for(const TorqueModels& m, const bipedgen::paper_biped::full_ss::Trig<double>& tr, const Q& q, const Q& qd, const Q& qdd,
                      const Eigen::Vector2d& rear_force);
// That lambda: the rear sole's share (1 - kappa) of the whole ground reaction (x, y), from the
// bodies' COM accelerations (full_ss::com_accelerations) or from the motion.
Eigen::Vector2d rear_sole_force(const TorqueModels& m, const bipedgen::paper_biped::full_ss::BodyPoints<double>& com_accelerations,
                                double kappa);
Eigen::Vector2d rear_sole_force(const TorqueModels& m, const Q& q, const Q& qd, const Q& qdd, double kappa);

}  // namespace biped
