#pragma once
// Physics checks of derived mechanics, for any robot (no printed formulas
// needed): the properties every Lagrangian model must have, each a verdict.
//   H_symmetric          exact: H - H^T reduces to 0 in the trig ring
//   H_positive_definite  numeric: smallest eigenvalue of H > 0 at sampled states and parameters
//   Hdot_minus_2C_skew   exact: (H' - 2C) + (H' - 2C)^T reduces to 0
//   G_is_dP_dq           exact: G - dP/dq reduces to 0, P from the bodies' heights
//   c_is_Cqd             exact: c - C q' reduces to 0
//   energy_balance       numeric: T + P (from the COM velocities and heights) constant along the
//                        unforced motion H q'' + c + G = 0, integrated by RK4
// Samples come from a fixed-seed generator, so the verdicts and numbers are repeatable.
#include <cstdint>
#include <string>
#include <vector>

#include "bipedgen/lagrange.hpp"
#include "bipedgen/robot_description.hpp"

namespace bipedgen {

struct PhysicsVerdict {
  std::string id;     // "<model>.<check>"
  std::string model;  // the model view
  std::string check;  // e.g. "H_symmetric"
  bool pass = false;
  // The worst residual: for an exact check 0 when it holds, else the largest |difference| at the
  // sampled states relative to the largest |term|; for H_positive_definite the smallest
  // eigenvalue / largest eigenvalue; for energy_balance the largest |E(t) - E(0)| / max(T + |P|).
  double residual = 0;
  std::string detail;
};

struct PhysicsSettings {
  std::uint64_t seed = 22;            // of the sampled parameters and states
  int samples = 24;                   // sampled states (each with its own parameter values)
  double step = 1e-4;                 // RK4 step of the energy check, s
  double duration = 0.2;              // simulated time of the energy check, s
  double energy_tolerance = 1e-8;     // the energy check's relative drift allowed
  double definiteness_floor = 1e-12;  // smallest eigenvalue / largest must exceed this
};

// The checks of one model's mechanics (derived, or supplied by a test to be broken).
// `robot` gives the parameters' kinds, from which their sampled values are drawn.
std::vector<PhysicsVerdict> check_mechanics(const RobotDescription& robot, const Mechanics& mechanics,
                                            const PhysicsSettings& settings = {});

// Derives every model view of the robot and checks each, in the file's order of models.
std::vector<PhysicsVerdict> check_physics(const RobotDescription& robot, const PhysicsSettings& settings = {});

}  // namespace bipedgen
