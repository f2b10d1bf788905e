#pragma once
// Test helper: evaluates ring polynomials of a model numerically at a state
// (parameters, q, q', q'') with double precision.
#include <ginac/ginac.h>
#include <Eigen/Dense>

#include <random>

#include "bipedgen/lagrange.hpp"
#include "bipedgen/robot_description.hpp"

namespace bipedgen::test {

struct State {
  Eigen::VectorXd q, qd, qdd;
};

class StateEvaluator {
 public:
  StateEvaluator(const RobotDescription& robot, const Mechanics& m, unsigned seed);
  // Random but physical parameters (masses, lengths > 0; R > 0).
  void randomize_parameters();
  State random_state();
  [[nodiscard]] double value(const GiNaC::ex& ring_polynomial, const State& s) const;
  [[nodiscard]] Eigen::MatrixXd value(const GiNaC::matrix& m, const State& s) const;
  // The current value of a parameter, by the paper's name.
  double parameter(const char* name) const;

 private:
  const RobotDescription& robot_;
  const Mechanics& mechanics_;
  const TrigRing& ring_;
  GiNaC::exmap parameters_;
  std::mt19937 rng_;
};

}  // namespace bipedgen::test
