#pragma once
// `bipedgen verify`: every printed formula of the paper judged by derivation.
// A verdict is exact (trigonometric canonical form) and must agree with a
// 50-digit numeric evaluation at random points; a disagreement is an error.
#include <string>
#include <vector>

#include "bipedgen/printed_formulas.hpp"
#include "bipedgen/robot_description.hpp"

namespace bipedgen {

struct CheckResult {
  std::string id;
  std::string group;
  bool match = false;
  std::string printed;             // as printed
  std::string derived;             // what the derivation gives (harmonic form)
  std::string difference;          // derived - printed, canonical ("0" for a match)
  std::vector<std::string> notes;  // explanation and the correction found, if any
  bool numeric_agrees = true;
};

std::vector<CheckResult> check_paper(const RobotDescription& robot, const PrintedPaper& paper);

}  // namespace bipedgen
