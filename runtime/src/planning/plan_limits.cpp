#include "biped/planning/plan_limits.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

#include "biped/planning/quintic_hermite.hpp"

namespace biped {
namespace {
namespace fs = bipedgen::paper_biped::full_ss;

// The rolling contacts and the coordinates they roll on (the model file's `rolling: {coordinate: ...}`;
// the header emits the contacts' names and shapes, not their coordinates: held to them here).
struct Rack {
  int contact, coordinate;
};
constexpr std::array<Rack, 2> kRacks = {{{0, d1L}, {1, d1R}}};
static_assert(fs::kContacts == 2 && std::string_view(fs::kContactNames[0]) == "soleL" &&
                  std::string_view(fs::kContactNames[1]) == "soleR" && std::string_view(fs::kContactShapes[0]) == "rolling" &&
                  std::string_view(fs::kContactShapes[1]) == "rolling",
              "d1L and d1R are the rack travels of the rolling contacts soleL and soleR");

// What a written plan keeps its limits to: biped optimize's IPOPT holds its constraints to 1e-7
// (constr_viol_tol; the bundled brisk step's knees reach -7.5e-9 rad), a CSV row its chain to 17 digits.
constexpr double kTolerance = 1e-6;
// The motion between two rows is checked at this many equal parts of the interval.
constexpr int kBetweenParts = 8;

const Rack* rack_of(int coordinate) {
  for (const Rack& r : kRacks)
    if (r.coordinate == coordinate) return &r;
  return nullptr;
}
const char* unit_of(int coordinate) { return rack_of(coordinate) != nullptr ? "m" : "rad"; }
std::string column(const char* prefix, int coordinate) { return prefix + std::string(fs::kCoordinateNames[coordinate]); }

// The coordinate that pulls limit l down most: its term, what the limit loses when it is 0 (exact for
// the model's limits, linear in q).
int most_pulling(const FullConstants& k, int l, const Q& q) {
  const double at_q = fs::limits(k, q)(l);
  int worst = 0;
  double pull = std::numeric_limits<double>::infinity();
  for (int j = 0; j < fs::kDof; ++j) {
    Q without = q;
    without(j) = 0;
    const double term = at_q - fs::limits(k, without)(l);
    if (term < pull) {
      worst = j;
      pull = term;
    }
  }
  return worst;
}

}  // namespace

PlanLimits::PlanLimits(const ParameterSet& robot, double sole_length) : k_(fs::constants(params_of(robot))), sole_length_(sole_length) {}

std::optional<PlanLimits::Excess> PlanLimits::out_of_range(int coordinate, double value) const {
  const double bound = rack_of(coordinate) != nullptr ? sole_length_ / 2 : std::numbers::pi;
  if (std::abs(value) <= bound) return std::nullopt;
  return Excess{value, std::isfinite(value) ? std::abs(value) - bound : std::numeric_limits<double>::infinity()};
}

std::string PlanLimits::range_text(int coordinate) const {
  const std::string name = column("q_", coordinate);
  if (const Rack* r = rack_of(coordinate))
    return fmt::format("|{}| <= {:g} m (the rolling contact {} rolls on its sole, {:g} m long: half of it each way from the centre)", name,
                       sole_length_ / 2, fs::kContactNames[static_cast<size_t>(r->contact)], sole_length_);
  return fmt::format("|{}| <= pi rad (an absolute angle from the vertical: beyond it a pose repeats)", name);
}

std::optional<LimitBreak> PlanLimits::at_row(const WalkSample& s, bool swing_in_frame) const {
  for (int i = 0; i < fs::kDof; ++i)
    if (const auto e = out_of_range(i, s.q(i)))
      return LimitBreak{column("q_", i),
                        fmt::format("{:.6g} {} breaks {} by {:.3g} {}", e->value, unit_of(i), range_text(i), e->by, unit_of(i))};
  const Eigen::Matrix<double, fs::kLimits, 1> limits = fs::limits(k_, s.q);
  for (int l = 0; l < fs::kLimits; ++l)
    if (limits(l) < -kTolerance) {
      const int blamed = most_pulling(k_, l, s.q);
      return LimitBreak{column("q_", blamed), fmt::format("the model's limit {} >= 0 is {:.6g} at this row's q: broken by {:.3g}",
                                                          fs::kLimitNames[static_cast<size_t>(l)], limits(l), -limits(l))};
    }
  if (!(s.kappa >= -kTolerance && s.kappa <= 1 + kTolerance))
    return LimitBreak{"kappa", fmt::format("{:.6g} is no share of the load (the front sole's, within [0, 1]): outside by {:.3g}", s.kappa,
                                           s.kappa < 0 ? -s.kappa : s.kappa - 1)};
  if (swing_in_frame) {
    const Eigen::Vector2d sole = fs::soleR_position(k_, s.q), written(s.swing_x, s.swing_y);
    for (int a = 0; a < 2; ++a) {
      const double off = std::abs(written(a) - sole(a));
      if (!(off <= kTolerance))
        return LimitBreak{a == 0 ? "swing_x" : "swing_y",
                          fmt::format("{:.6g} m, where this row's q puts the swing sole (soleR) at {:.6g} m: off by {:.3g} m "
                                      "(the step length is read from the first row's)",
                                      written(a), sole(a), off)};
    }
  }
  return std::nullopt;
}

std::optional<LimitBreak> PlanLimits::between_rows(const WalkSample& a, const WalkSample& b) const {
  const double h = b.t - a.t;
  for (int i = 0; i < fs::kDof; ++i) {
    const Motion1 from{a.q(i), a.qd(i), a.qdd(i)}, to{b.q(i), b.qd(i), b.qdd(i)};
    for (int part = 1; part < kBetweenParts; ++part) {
      const double s = static_cast<double>(part) / kBetweenParts;
      const double value = quintic_hermite(from, to, h, s).q;
      if (!std::isfinite(value))  // finite rows, too far apart for their rates (e.g. 1e300 s): blame the time
        return LimitBreak{"time",
                          fmt::format("{:.6g} s: the motion the replay follows from the row before (the quintic through both rows' "
                                      "q, q' and q'') is not finite {:.6g} s after it",
                                      b.t, h),
                          true};
      const auto e = out_of_range(i, value);
      if (!e) continue;
      // the quintic is linear in its end values: the rate or acceleration with the largest term there is blamed
      struct Term {
        const char* prefix;
        bool next;
        double value, term;
      };
      const std::array<Term, 4> terms = {{{"qd_", false, a.qd(i), quintic_hermite({0, a.qd(i), 0}, {0, 0, 0}, h, s).q},
                                          {"qdd_", false, a.qdd(i), quintic_hermite({0, 0, a.qdd(i)}, {0, 0, 0}, h, s).q},
                                          {"qd_", true, b.qd(i), quintic_hermite({0, 0, 0}, {0, b.qd(i), 0}, h, s).q},
                                          {"qdd_", true, b.qdd(i), quintic_hermite({0, 0, 0}, {0, 0, b.qdd(i)}, h, s).q}}};
      const Term& blamed =
          *std::max_element(terms.begin(), terms.end(), [](const Term& x, const Term& y) { return std::abs(x.term) < std::abs(y.term); });
      return LimitBreak{column(blamed.prefix, i),
                        fmt::format("{:.6g} is more than the two rows can hold: the motion the replay follows between them (the quintic "
                                    "through both rows' q, q' and q'') reaches {:.3g} {} there, which breaks {} by {:.3g} {}",
                                    blamed.value, e->value, unit_of(i), range_text(i), e->by, unit_of(i)),
                        blamed.next};
    }
  }
  return std::nullopt;
}

}  // namespace biped
