#pragma once
// `biped eval`: H, c, G, T, P (and x_zmp) of one model at one state, as JSON.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "biped/planning/robot_parameters.hpp"

namespace biped {

struct EvalRequest {
  std::string model;
  ParameterSet parameters;
  std::vector<double> q, qd;
  std::optional<std::vector<double>> qdd;
};

// Throws bipedgen::InputError (unknown model, wrong vector length).
nlohmann::ordered_json evaluate(const EvalRequest& request);

}  // namespace biped
