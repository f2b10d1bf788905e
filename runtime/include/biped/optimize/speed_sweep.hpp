#pragma once
// `biped optimize --sweep FROM:TO:STEP`: the problem solved at a row of speeds
// (the step length kept), each warm-started from the last feasible one (its path
// in the new time), a cold start where there is none or the warm start fails.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "biped/optimize/gait_optimizer.hpp"
#include "biped/planning/walk.hpp"

namespace biped {

inline constexpr int kMaxSweepSpeeds = 200;

struct SweepPoint {
  double speed = 0;
  std::optional<OptimisedGait> gait;  // none: infeasible
  std::string failure;                // why not, when infeasible (the constraint violated most)
  bool warm = false;                  // solved from the neighbour's gait
};

// "0.1:1.0:0.1" as the speeds it names (FROM and TO included); an InputError naming `option`
// for a malformed range, a speed that is not positive, or more than kMaxSweepSpeeds speeds.
std::vector<double> sweep_speeds(const std::string& range, const char* option);

// progress(point, index, count) after each speed. IPOPT's output: log_file(speed).
std::vector<SweepPoint> sweep_speed(const ParameterSet& robot, const ProblemSpec& problem, const std::vector<double>& speeds,
                                    const std::function<std::string(double)>& log_file,
                                    const std::function<void(const SweepPoint&, size_t, size_t)>& progress);

// The problem's objective (step_objective.hpp) for a planned walk's first step, from its coupled
// torques (full_ss with the rear foot's share in double support), integrated at the walk's
// sample period: where the scripted gait sits on the sweep's figure. For zmp_margin its ZMP's
// offset is measured from the stance sole's centre, in double support from the segment
// between the two soles' centres.
double scripted_step_cost(const Walk& walk, const ProblemSpec& problem, const StanceModel& model);

}  // namespace biped
