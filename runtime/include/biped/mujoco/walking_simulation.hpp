#pragma once
// The planned walk replayed in MuJoCo with real contacts: the generated
// floating walker (floating_walker.hpp) on its floor, started in the plan's
// first state. Every timestep the actuated coordinates get the generalized
// forces of the floating-base inverse dynamics (in MuJoCo's model, or from the
// generated model) for the plan's acceleration plus PD feedback on the
// paper's coordinates (walk_tracking.hpp), with the soles' wrenches split as
// kappa intends. The centre of pressure comes from the contact forces at
// every step.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "biped/mujoco/controller.hpp"
#include "biped/mujoco/floating_walker.hpp"
#include "biped/mujoco/walk_tracking.hpp"
#include "biped/planning/walk.hpp"

namespace biped {

struct SimulationOptions {
  bool torso_fixed = false;  // ablation: hold the torso at its start angle (no ZMP correction)
  // The robot MuJoCo simulates, when it is not the one the plan and the controller know (a model
  // error): it may differ in masses, inertias and centres of mass, not in the geometry.
  std::optional<ParameterSet> true_robot;
  // A push: a horizontal force (N, + forward) on the torso body's centre of mass (torso and hip mass)
  // from `at` (s) for `duration` (s).
  struct Push {
    double at = 0, force = 0, duration = 0.1;
  } push;
  ControllerKind controller = ControllerKind::mujoco_inverse_dynamics;
  DoubleSupportSplit split = DoubleSupportSplit::commanded_motion;
  double frame_period = 0;  // s, > 0: keep MuJoCo's qpos this often (the animation's frames, walk_video.hpp)
  WalkerContact contact;
  TrackingGains gains;
};

struct SimulationSample {
  double t, cop_x, zmp_planned, torso, torso_planned, hip_height, normal_force;  // zmp_planned: of the motion followed
};

// The robot's points at one instant, x and z: torso tip (2 b3 along the torso), hip,
// then per leg (left, right) knee, circle centre a and sole centre.
struct StickFrame {
  double t;
  std::array<std::array<double, 2>, 8> points;
};

// MuJoCo's generalised positions at one instant (an animation frame).
struct PoseFrame {
  double t;
  std::vector<double> qpos;
};

struct SimulationResult {
  std::vector<SimulationSample> samples;
  bool fell = false;
  double fell_at = 0;
  int steps_completed = 0;
  double cop_error_rms = 0, cop_error_max = 0;  // m, simulated COP against the planned ZMP (samples with contact)
  double cop_margin_min = 0;                    // m, COP to the support polygon's edge (> 0 inside)
  double planned_zmp_margin_min = 0;            // m, the same for the ZMP of the motion followed (the ablation's: torso fixed)
  double planned_zmp_outside_at = -1;           // s, when that ZMP first leaves the polygon (-1: never)
  double foot_slip_max = 0;                     // m, drift of a stance sole during its single support
  double rolling_violation_max = 0;             // m, the largest slip of a rolling equality (d = R theta)
  double sole_tilt_max = 0;                     // rad, the pitch of a sole the plan has on the floor (a tipping sole)
  std::vector<StickFrame> stick_frames;         // every 0.2 s
  std::vector<PoseFrame> pose_frames;           // every options.frame_period (none when 0)
};

// robot: what the plan and the controller know (and MuJoCo simulates, unless options.true_robot)
SimulationResult simulate_walk(const ParameterSet& robot, const Walk& walk, const SimulationOptions& options);

}  // namespace biped
