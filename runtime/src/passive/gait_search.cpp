#include "biped/passive/gait_search.hpp"

#include <fmt/format.h>

#include <numbers>

#include "bipedgen/common/input_error.hpp"

namespace biped::passive {

std::optional<Gait> find_gait(const Params& p, double slope_deg, const std::optional<Section>& guess, std::string& why) {
  constexpr double kRad = std::numbers::pi / 180;
  const Walker walker(p, slope_deg * kRad);
  const auto in_degrees = [&](std::optional<Gait> g) {
    if (g) g->slope_deg = slope_deg;  // as asked for: no round trip through radians
    return g;
  };
  if (guess) return in_degrees(walker.solve(*guess, &why));
  for (const Section& z : walker.default_guesses())
    if (auto g = walker.solve(z, &why)) return in_degrees(std::move(g));
  why = "none of the default guesses converges (the last: " + why + "); give one with --guess";
  return std::nullopt;
}

Gait passive_gait(const Params& p, double slope_deg, const std::optional<Section>& guess, const std::string& guess_file) {
  if (!(slope_deg >= 0 && slope_deg < 45))
    throw bipedgen::InputError(fmt::format("--slope {}: expected a slope in [0, 45) degrees", slope_deg));
  std::string why;
  std::optional<Gait> gait = find_gait(p, slope_deg, guess, why);
  if (!gait)
    throw bipedgen::InputError(fmt::format("biped passive: no period-one gait at slope {} deg from {}: {}", slope_deg,
                                           guess_file.empty() ? "the default guesses" : guess_file, why));
  return std::move(*gait);
}

}  // namespace biped::passive
