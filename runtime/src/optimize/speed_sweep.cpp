#include "biped/optimize/speed_sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "biped/io/range_option.hpp"
#include "biped/optimize/step_objective.hpp"
#include "bipedgen/common/yaml_reader.hpp"

namespace biped {

std::vector<double> sweep_speeds(const std::string& range, const char* option) {
  const auto fail = [&](const std::string& problem) { throw bipedgen::InputError(fmt::format("{} {}: {}", option, range, problem)); };
  const std::array<double, 3> parts = range_parts(range, option, "0.1:1.0:0.1 (m/s)");
  const double from = parts[0], to = parts[1], step = parts[2];
  if (!(from > 0) || !(to >= from) || !(step > 0)) fail("the speeds must be positive, TO >= FROM, and STEP > 0");
  const double count = std::floor((to - from) / step + 1e-9) + 1;  // in floating point: no overflow
  if (count > kMaxSweepSpeeds) fail(fmt::format("{:.3g} speeds; the limit is {}", count, kMaxSweepSpeeds));
  std::vector<double> speeds;
  speeds.reserve(static_cast<size_t>(count));
  for (int i = 0; i < static_cast<int>(count); ++i) speeds.push_back(from + i * step);
  return speeds;
}

std::vector<SweepPoint> sweep_speed(const ParameterSet& robot, const ProblemSpec& problem, const std::vector<double>& speeds,
                                    const std::function<std::string(double)>& log_file,
                                    const std::function<void(const SweepPoint&, size_t, size_t)>& progress) {
  std::vector<SweepPoint> points;
  points.reserve(speeds.size());
  const OptimisedGait* last = nullptr;
  for (size_t i = 0; i < speeds.size(); ++i) {
    ProblemSpec p = problem;
    p.speed = speeds[i];
    SweepPoint point;
    point.speed = speeds[i];
    const auto solve = [&](const NlpPoint& start) {
      try {
        point.gait = optimise_gait(robot, p, log_file(p.speed), start);
        point.failure.clear();
      } catch (const InfeasibleProblem& e) {
        point.failure = e.what();
      }
    };
    if (last != nullptr) {
      point.warm = true;
      solve(warm_start(*last, p));
    }
    if (!point.gait) {  // no neighbour, or its path did not lead to a solution: the cold guess
      point.warm = false;
      solve({});
    }
    points.push_back(std::move(point));
    if (points.back().gait) last = &*points.back().gait;
    progress(points.back(), i, speeds.size());
  }
  return points;
}

namespace {
// The ZMP ahead of the loaded sole's centre; in double support, outside the segment between
// the two soles' centres (the rear sole one step behind the stance sole).
double scripted_cop_offset(const Walk& walk, const WalkSample& s) {
  const double rear = s.phase == Phase::double_support ? s.stance_x - walk.gait.step_length : s.stance_x;
  return s.x_zmp - std::clamp(s.x_zmp, rear, s.stance_x);
}
}  // namespace

double scripted_step_cost(const Walk& walk, const ProblemSpec& problem, const StanceModel& model) {
  double cost = 0;
  for (const WalkSample& s : walk.samples) {
    if (s.step != 0) break;
    const double offset = scripted_cop_offset(walk, s);
    cost += node_cost(problem, model, s.qd, s.tau_coupled, offset * offset) * walk.gait.sample_period;
  }
  return cost;
}

}  // namespace biped
