#pragma once
// What every IPOPT solve of the project shares: the failure that is the problem's fault, and
// MUMPS's ordering of the KKT systems.
#include <string>

#include "bipedgen/common/input_error.hpp"

namespace biped {

// The problem has no solution IPOPT could find: the message names the constraint violated most at
// IPOPT's last point and by how much. The problem file asks for too much, so it is bad input (exit 2),
// as an unreachable gait is for `biped gait`.
class InfeasibleProblem : public bipedgen::InputError {
 public:
  explicit InfeasibleProblem(const std::string& message) : InputError(message) {}
};

// MUMPS's fill-reducing ordering of IPOPT's KKT systems (its option mumps_pivot_order). The
// KKT systems of one step are banded (node after node); measured in bench/bench_optimize.cpp,
// AMD factors them faster than the ordering MUMPS picks by itself.
enum class KktOrdering { amd = 0, mumps_automatic = 7 };

}  // namespace biped
