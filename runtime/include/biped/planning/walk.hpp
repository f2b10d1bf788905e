#pragma once
// A walk of several steps: the lower body of one step, the periodic torso
// that balances it, the ZMP, kappa and the joint torques; then the step
// repeated with the legs swapped (section 2.2: the same equations hold).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "biped/planning/gait_spec.hpp"
#include "biped/planning/joint_torques.hpp"
#include "biped/planning/lower_body.hpp"
#include "biped/planning/robot_parameters.hpp"
#include "biped/planning/torso_balance.hpp"

namespace biped {

struct WalkSample {
  double t;  // since the start of the walk
  int step;
  Phase phase;
  Q q, qd, qdd;                        // [d1L, th2L, th3, d1R, th2R] of the physical left and right legs
  double x_zmp, zmp_reference, kappa;  // world frame (x of the first stance sole = 0)
  Q tau_decoupled, tau_coupled;        // same order as q (coupled: full_ss, with the rear foot's share in double support)
  double swing_x, swing_y;             // world frame
  double stance_x;                     // world x of this step's stance sole centre
};

struct WalkSummary {
  double zmp_margin_min = 0;                        // m, > 0: inside the support polygon at every sample
  double torso_periodicity_residual = 0;            // rad
  double swing_clearance_min = 0;                   // m, interior of single support
  double knee_flexion_min = 0;                      // rad, swing knee in single support (>= 0: no backward bending)
  double q_jump_max = 0, qd_jump_max = 0;           // at phase and step boundaries
  std::array<double, 5> decoupling_torque_error{};  // per joint, single support (the paper's decoupling)
  std::array<double, 5> blend_torque_error{};       // per joint, double support (the paper's kappa-blend)
  double planning_ms_per_step = 0;
  int steps = 0, samples = 0;
};

struct TorsoMarch {
  double start = 0;
  TorsoTrajectory trajectory;
};

struct Walk {
  GaitSpec gait;
  FullConstants full{};                          // the full_ss model of this robot (for drawing)
  std::vector<LowerBodySample> step_lower_body;  // one step, stance-foot frame
  TorsoTrajectory torso;                         // the periodic solution, one step
  std::vector<TorsoMarch> marches;               // the paper's procedure from three start angles
  std::vector<WalkSample> samples;
  WalkSummary summary;
};

Walk plan_walk(const ParameterSet& robot, const GaitSpec& gait);

// The torso's problem for one step: the lower body, the ZMP reference, the stance foot's weight.
TorsoBalanceProblem balance_problem(const FullConstants& k, const std::vector<LowerBodySample>& lower_body, const GaitSpec& gait,
                                    double foot_weight);

// One step, everything the walk repeats: lower body, periodic torso, ZMP, kappa, torques.
struct StepPlan {
  LowerBodyPlan lower;
  TorsoTrajectory torso;
  std::vector<double> zmp, kappa;
  std::vector<Q> tau_decoupled, tau_coupled;
};
StepPlan plan_step(const ParameterSet& robot, const GaitSpec& gait);

// Plans the step again and again (a robot re-planning at every step) without allocating
// after the first call: the lower body, the torso's equations and Newton storage and the
// step's outputs live in the planner, as Pinocchio keeps its Data beside the Model.
class StepPlanner {
 public:
  StepPlanner(const ParameterSet& robot, GaitSpec gait);
  ~StepPlanner();
  StepPlanner(const StepPlanner&) = delete;
  StepPlanner& operator=(const StepPlanner&) = delete;
  const StepPlan& plan();                          // valid until the next call
  StepPlan release() { return std::move(plan_); }  // the last plan, moved out (its storage leaves with it)
  [[nodiscard]] const TorqueModels& models() const { return models_; }

 private:
  struct Workspace;
  GaitSpec gait_;
  RobotGeometry geometry_;
  TorqueModels models_;
  StepPlan plan_;
  std::unique_ptr<Workspace> work_;
};

// The paper's three starting angles of Fig. 9 (degrees).
inline constexpr std::array<double, 3> kMarchStartDegrees = {-4.0, -6.0, -7.0};

}  // namespace biped
