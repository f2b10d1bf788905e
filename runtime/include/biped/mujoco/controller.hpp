#pragma once
// The replay's controller: every timestep, the generalized forces on the
// actuated coordinates (the emitted actuation's order: the paper's five, of the
// physical legs) and on the walker's tie (the right sole's pitch) that give the
// desired acceleration of the tracking law (walk_tracking.hpp) at the measured
// state. Two implementations:
// InverseDynamicsController (floating-base inverse dynamics in MuJoCo's own
// model) and GeneratedController (the generated full_ss model alone).
#include <Eigen/Core>

#include <memory>
#include <span>

#include "biped/mujoco/walk_tracking.hpp"
#include "biped/mujoco/walker_pose.hpp"

struct mjModel_;

namespace biped {

struct ControlInput {
  const PlanState& plan;
  double stance_x;                     // world x of this step's stance sole centre
  const Q& joints;                     // the paper's coordinates read from MuJoCo (absolute_joints)
  const Q& joint_rates;                // their rates
  const Q& wanted;                     // the tracking law's accelerations of them
  const WalkerState& measured;         // the walker's coordinates and rates read from MuJoCo
  const WalkerQ& acceleration;         // desired (walker_acceleration of the tracking law's)
  std::span<const double> qpos, qvel;  // MuJoCo's own state (Floating::qpos each)
};

class Controller {
 public:
  virtual ~Controller() = default;
  [[nodiscard]] virtual WalkerForces forces(const ControlInput& in) = 0;
};

// How a controller splits the ground reaction between the soles in double support: by the ZMP of
// the motion it commands (kappa of that ZMP, as the paper's double support does), or as the
// plan splits it (PlanState::kappa: an optimised step's split is a decision of its own).
enum class DoubleSupportSplit {
  commanded_motion,
  plan,
};

enum class ControllerKind {
  mujoco_inverse_dynamics,  // InverseDynamicsController
  generated,                // GeneratedController
};

struct ParameterSet;
struct GaitSpec;
// walker: the MuJoCo walker of the robot the controller knows (used by the inverse-dynamics controller only).
class FloatingWalker;
std::unique_ptr<Controller> make_controller(ControllerKind kind, const FloatingWalker& walker, const ParameterSet& robot,
                                            const GaitSpec& gait, DoubleSupportSplit split = DoubleSupportSplit::commanded_motion);

}  // namespace biped
