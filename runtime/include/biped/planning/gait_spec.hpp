#pragma once
// What one walking step looks like (the gait file's contents, io/gait_file.hpp).
#include <string>

namespace biped {

enum class ZmpShape { linear, smooth };

struct GaitSpec {
  std::string file;
  double step_length = 0;              // m, stance foot to the next stance foot
  double step_period = 0;              // s, one step (double + single support)
  double double_support_fraction = 0;  // of the step period
  double alpha = 0;                    // rad, rear knee flexion at the end of double support (paper: 14 deg)
  double swing_clearance = 0;          // m, highest lift of the swing sole
  double sole_length = 0;              // m, the support polygon of one foot
  double sample_period = 0.001;        // s
  int steps = 0;
  ZmpShape zmp_shape = ZmpShape::smooth;
  double zmp_single_support_travel = 0;  // m, how far the ZMP moves forward inside the stance sole

  [[nodiscard]] double double_support_time() const { return double_support_fraction * step_period; }
  [[nodiscard]] int samples_per_step() const;
};

}  // namespace biped
