#pragma once
// What a MuJoCo replay measures after every timestep: the centre of pressure
// (from the soles' contact forces) against the planned ZMP and the support
// polygon, the stance sole's slip, the rolling-equality violation, the fall
// criteria (hip below 60 % of the leg, torso beyond 1 rad), and the stick
// frames of the figure. Poses are read in the walker's floating coordinates
// (FloatingWalker::state), forces and sole poses from MuJoCo's contacts and geoms.
#include <array>

#include "biped/mujoco/floating_walker.hpp"
#include "biped/mujoco/walking_simulation.hpp"

struct mjModel_;
struct mjData_;

namespace biped {

// MuJoCo's pose now as a stick figure (StickFrame's points), through the floating view's points; b3: the torso's COM height.
StickFrame stick_frame(const FloatingWalker& walker, const FloatingConstants& k, double b3, const mjData_* d);

class ReplayMetrics {
 public:
  // timesteps: how many are expected (the samples are reserved for them)
  ReplayMetrics(const FloatingWalker& walker, const ParameterSet& robot, GaitSpec gait, size_t timesteps);

  // plan: what was followed at this time; planned_zmp: the ZMP of that motion (world x)
  void record(const mjData_* d, const PlanState& plan, const WalkSample& sample, double planned_zmp);
  void record_instability(const mjData_* d);  // MuJoCo reset the simulation: a fall
  [[nodiscard]] bool fell() const { return result_.fell; }
  SimulationResult finish();

 private:
  void record_cop(const mjData_* d, const PlanState& plan, const WalkSample& s, double planned_zmp, double torso_pitch, double hip_height);
  void record_stance_slip(const mjData_* d, const PlanState& plan, const WalkSample& s);
  void record_fall(double time, double hip_height, double torso_pitch);
  void record_touchdowns(const mjData_* d);

  const FloatingWalker& walker_;
  FloatingConstants k_;
  double b3_, leg_, weight_;
  GaitSpec gait_;
  SimulationResult result_;
  double err2_ = 0;
  int contact_samples_ = 0, last_stance_step_ = -1, stick_every_, timesteps_ = 0;
  double stance_sole_start_ = 0;
  std::array<bool, 2> swung_{false, false};  // a sole risen since it last carried
  std::array<double, 2> carried_at_{};       // world x of each sole where it last carried
};

}  // namespace biped
