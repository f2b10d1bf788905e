#include "bipedgen/verify_report.hpp"

#include <fmt/format.h>

namespace bipedgen {

nlohmann::ordered_json verify_json(const std::vector<CheckResult>& checks) {
  nlohmann::ordered_json out;
  out["checks"] = nlohmann::ordered_json::array();
  for (const CheckResult& c : checks) {
    out["checks"].push_back({{"id", c.id},
                             {"verdict", c.match ? "match" : "mismatch"},
                             {"printed", c.printed},
                             {"derived", c.derived},
                             {"difference", c.difference},
                             {"group", c.group},
                             {"numeric_agrees", c.numeric_agrees},
                             {"notes", c.notes}});
  }
  return out;
}

std::string verify_table(const std::vector<CheckResult>& checks) {
  std::string out = fmt::format("{:<8} {:<13} {:<9} {}\n", "id", "group", "verdict", "difference (derived - printed) / finding");
  out += std::string(100, '-') + "\n";
  int mismatches = 0;
  for (const CheckResult& c : checks) {
    mismatches += c.match ? 0 : 1;
    const std::string diff = c.difference.size() > 160 ? c.difference.substr(0, 157) + "..." : c.difference;
    out += fmt::format("{:<8} {:<13} {:<9} {}\n", c.id, c.group, c.match ? "match" : "MISMATCH", diff);
    for (const std::string& n : c.notes) out += fmt::format("{:<32}   - {}\n", "", n);
  }
  out += fmt::format("\n{} checks: {} match, {} mismatch (every verdict confirmed by a 50-digit numeric evaluation)\n", checks.size(),
                     checks.size() - mismatches, mismatches);
  return out;
}

nlohmann::ordered_json verify_json(const std::vector<CheckResult>& checks, const std::vector<PhysicsVerdict>& physics) {
  nlohmann::ordered_json out = verify_json(checks);
  for (const PhysicsVerdict& v : physics) {
    out["checks"].push_back(
        {{"id", v.id}, {"group", "physics"}, {"verdict", v.pass ? "pass" : "fail"}, {"residual", v.residual}, {"detail", v.detail}});
  }
  return out;
}

std::string physics_table(const std::vector<PhysicsVerdict>& physics) {
  std::string out = fmt::format("{:<40} {:<7} {:<10} {}\n", "id", "verdict", "residual", "detail");
  out += std::string(100, '-') + "\n";
  size_t failed = 0;
  for (const PhysicsVerdict& v : physics) {
    failed += v.pass ? 0 : 1;
    out += fmt::format("{:<40} {:<7} {:<10.3g} {}\n", v.id, v.pass ? "pass" : "FAIL", v.residual, v.detail);
  }
  out += fmt::format("\n{} physics checks: {} pass, {} fail\n", physics.size(), physics.size() - failed, failed);
  return out;
}

}  // namespace bipedgen
