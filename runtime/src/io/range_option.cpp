#include "biped/io/range_option.hpp"

#include <fmt/format.h>

#include <vector>

#include "bipedgen/common/yaml_reader.hpp"

namespace biped {

std::array<double, 3> range_parts(const std::string& range, const char* option, const char* example) {
  const auto fail = [&](const std::string& problem) { throw bipedgen::InputError(fmt::format("{} {}: {}", option, range, problem)); };
  std::vector<double> parts;
  size_t begin = 0;
  for (size_t end = 0; end <= range.size(); ++end) {
    if (end < range.size() && range[end] != ':') continue;
    const bipedgen::NumberReading r = bipedgen::read_number(range.substr(begin, end - begin));
    if (!r.value) fail(r.problem);
    parts.push_back(*r.value);
    begin = end + 1;
  }
  if (parts.size() != 3) fail(fmt::format("expected FROM:TO:STEP, e.g. {}", example));
  return {parts[0], parts[1], parts[2]};
}

}  // namespace biped
