#pragma once
// Presents the paper check: a text table for people, JSON for programs
// (the contract of DESIGN.md: {"checks":[{id, verdict, printed, derived, difference}]}).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bipedgen/paper_check.hpp"

namespace bipedgen {

nlohmann::ordered_json verify_json(const std::vector<CheckResult>& checks);
std::string verify_table(const std::vector<CheckResult>& checks);

}  // namespace bipedgen
