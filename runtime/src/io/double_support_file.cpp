#include "biped/io/double_support_file.hpp"

#include <sstream>

#include "bipedgen/common/number_format.hpp"

namespace biped {

std::string double_support_csv(const std::vector<RearSoleForce>& rows) {
  std::ostringstream out;
  out << "time,rear_fx,rear_fy,rear_moment\n";
  for (const RearSoleForce& r : rows)
    out << bipedgen::round_trip(r.t) << ',' << bipedgen::round_trip(r.force(0)) << ',' << bipedgen::round_trip(r.force(1)) << ','
        << bipedgen::round_trip(r.force(2)) << '\n';
  return out.str();
}

}  // namespace biped
