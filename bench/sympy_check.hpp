#pragma once
// Does the SymPy pipeline (sympy_pipeline.py) derive the model the generator
// derived? Runs it once with --check at one state of a robot (the bundled one
// with beta = 0.05, so that beta's terms count) and compares its H, c, G with
// the generated full_ss::dynamics there. Used by the benchmark before it times
// SymPy, and by the tests, as a cross-check of full_ss by an independent
// derivation.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "biped/io/parameter_file.hpp"
#include "biped/planning/generated_models.hpp"
#include "child_process.hpp"

namespace bench {

inline constexpr const char* kPython = "/usr/bin/python3";  // Debian's, with python3-sympy

// The largest |SymPy - generated| of H, c and G, each relative to the generated one's norm, or why there is none
struct SympyComparison {
  std::optional<std::string> problem;  // SymPy missing, or the script failed
  double largest_relative_difference = 0;
};

inline SympyComparison compare_sympy_with_generated(const std::string& script, const std::string& robot_file) {
  if (run_child({kPython, "-c", "import sympy"}).status != 0) return {"SymPy not found (/usr/bin/python3 -c 'import sympy' failed)"};
  biped::ParameterSet robot = biped::load_parameters(robot_file);
  robot.values["beta"] = 0.05;
  const Eigen::Matrix<double, 5, 1> q{0.02, 0.3, -0.1, -0.03, -0.4}, qd{0.5, -1.2, 0.7, 0.9, 1.5};
  nlohmann::json at(robot.values);
  at["q"] = std::vector<double>(q.data(), q.data() + q.size());
  at["qd"] = std::vector<double>(qd.data(), qd.data() + qd.size());
  const ChildResult r = run_child({kPython, script, "--check", at.dump()});
  if (r.status != 0) return {fmt::format("{} --check exited with {}", script, r.status)};
  const auto sympy = nlohmann::json::parse(r.out);
  using Model = biped::FullSingleSupport;
  Model::Matrix<double> H;
  Model::Vector<double> c, G;
  dynamics(biped::constants_of<Model>(robot), q, qd, H, c, G);
  const auto relative_difference = [](const std::vector<double>& theirs, const auto& ours) {
    double d = 0;
    for (int i = 0; i < ours.size(); ++i) d = std::max(d, std::abs(theirs.at(i) - ours.data()[i]));  // both column-major
    return d / ours.norm();
  };
  return {std::nullopt,
          std::max({relative_difference(sympy.at("H"), H), relative_difference(sympy.at("c"), c), relative_difference(sympy.at("G"), G)})};
}

}  // namespace bench
