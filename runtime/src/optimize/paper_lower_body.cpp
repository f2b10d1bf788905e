#include "biped/optimize/paper_lower_body.hpp"

#include "biped/planning/state.hpp"
#include "bipedgen/common/input_error.hpp"

#include <cstdlib>

namespace biped {

std::vector<VariablePin> paper_lower_body_pins(const NlpPoint& scripted, const Transcription& t) {
  if (scripted.x.size() != static_cast<size_t>(t.variables()))
    throw bipedgen::InternalError("paper_lower_body_pins: the scripted start is not of this problem");
  std::vector<VariablePin> pins;
  const auto pin = [&](int k, int coordinate) {
    const int v = Transcription::q(k, coordinate);
    pins.push_back({v, scripted.x[static_cast<size_t>(v)]});
  };
  const int lift_off = t.lift_off(), last = t.intervals();
  for (int k = 0; k <= last; ++k) {
    const bool near_change = k < kPhaseChangeMargin || k > last - kPhaseChangeMargin || std::abs(k - lift_off) < kPhaseChangeMargin;
    if (near_change) continue;
    if (t.double_support(k)) {
      pin(k, th2R);
      continue;
    }
    for (int coordinate : {d1L, d1R, th2R}) pin(k, coordinate);
  }
  return pins;
}

}  // namespace biped
