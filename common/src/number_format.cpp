#include "bipedgen/common/number_format.hpp"

#include <fmt/format.h>

#include <cmath>

namespace bipedgen {

std::string round_trip(double v) { return fmt::format("{:.17g}", v); }

std::string round_trip_or_nan(double v) { return std::isfinite(v) ? round_trip(v) : "nan"; }

}  // namespace bipedgen
