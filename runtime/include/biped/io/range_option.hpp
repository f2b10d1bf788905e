#pragma once
// A FROM:TO:STEP option (biped optimize --sweep, biped passive --slope-sweep): its three numbers.
#include <array>
#include <string>

namespace biped {

// The three numbers of "FROM:TO:STEP"; an InputError "<option> <range>: <problem>" when a part is
// not a number or there are not three (`example` shows the form, e.g. "0.1:1.0:0.1 (m/s)").
std::array<double, 3> range_parts(const std::string& range, const char* option, const char* example);

}  // namespace biped
