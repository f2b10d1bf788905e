#pragma once
// Numbers written to CSV, JSON-like text and MJCF: 17 significant digits, so
// that reading them back gives the same double (and the same inputs give
// byte-identical files).
#include <string>

namespace bipedgen {

// "{:.17g}"
std::string round_trip(double v);
// round_trip, or "nan" for a non-finite value (a CSV cell with no value).
std::string round_trip_or_nan(double v);

}  // namespace bipedgen
