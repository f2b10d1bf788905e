#pragma once
// A model file's view derived by the generator library (Lagrange in GiNaC) and evaluated in
// doubles: H and c + G at (q, q') for one parameter file. What the URDF tests hold MuJoCo to.
#include <map>
#include <string>
#include <vector>

#include "bipedgen/compiled_expressions.hpp"
#include "bipedgen/lagrange.hpp"
#include "bipedgen/mjcf_file.hpp"
#include "bipedgen/model_file.hpp"

namespace test {

class DerivedDynamics {
 public:
  DerivedDynamics(const std::string& model_file, const std::string& view, const std::string& parameter_file)
      : robot_(bipedgen::load_robot(model_file)),
        values_(bipedgen::load_parameter_values(parameter_file, robot_)),
        ring_(robot_.ring()),
        mechanics_(bipedgen::derive_mechanics(bipedgen::build_kinematics(robot_, view, ring_))),
        compiled_(outputs(), inputs()) {}

  [[nodiscard]] size_t dof() const { return mechanics_.dof(); }
  [[nodiscard]] const std::vector<bipedgen::Coordinate>& coordinates() const { return mechanics_.kinematics.q; }

  // H (row-major, dof x dof), then c + G (dof).
  [[nodiscard]] std::vector<double> operator()(const std::vector<double>& q, const std::vector<double>& qd) const {
    std::vector<double> in;
    for (const bipedgen::Parameter& p : robot_.parameters) in.push_back(values_.at(p.name));
    in.insert(in.end(), q.begin(), q.end());
    in.insert(in.end(), qd.begin(), qd.end());
    return compiled_(in);
  }

 private:
  [[nodiscard]] std::vector<GiNaC::symbol> inputs() const {
    std::vector<GiNaC::symbol> in;
    for (const bipedgen::Parameter& p : robot_.parameters) in.push_back(p.symbol);
    for (const bipedgen::Coordinate& c : mechanics_.kinematics.q) in.push_back(c.q);
    for (const bipedgen::Coordinate& c : mechanics_.kinematics.q) in.push_back(c.qd);
    return in;
  }
  [[nodiscard]] std::vector<GiNaC::ex> outputs() const {
    const size_t n = mechanics_.dof();
    std::vector<GiNaC::ex> out;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) out.push_back(ring_.to_trig(mechanics_.H(i, j)));
    for (size_t i = 0; i < n; ++i) out.push_back(ring_.to_trig(mechanics_.c(i, 0) + mechanics_.G(i, 0)));
    return out;
  }

  bipedgen::RobotDescription robot_;
  std::map<std::string, double> values_;
  bipedgen::TrigRing ring_;
  bipedgen::Mechanics mechanics_;
  bipedgen::CompiledExpressions compiled_;
};

}  // namespace test
