#pragma once
// Presents `bipedgen verify`: a text table for people, JSON for programs
// (the contract of DESIGN.md: {"checks":[{id, verdict, printed, derived, difference}]}),
// the paper check's verdicts first, then the physics checks'.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bipedgen/paper_check.hpp"
#include "bipedgen/physics_check.hpp"

namespace bipedgen {

nlohmann::ordered_json verify_json(const std::vector<CheckResult>& checks);
std::string verify_table(const std::vector<CheckResult>& checks);

// Both kinds in one {"checks":[...]}: a physics verdict is
// {"id": "<model>.<check>", "group": "physics", "verdict": "pass" | "fail", "residual": x, "detail": "..."}.
nlohmann::ordered_json verify_json(const std::vector<CheckResult>& checks, const std::vector<PhysicsVerdict>& physics);
// One line per physics verdict and a count.
std::string physics_table(const std::vector<PhysicsVerdict>& physics);

}  // namespace bipedgen
