#include "biped/cli/eval_command.hpp"

#include <cmath>
#include <tuple>
#include <type_traits>

#include "biped/planning/generated_models.hpp"
#include "bipedgen/common/input_error.hpp"

namespace biped {
namespace {

template <class Model>
typename Model::template Vector<double> vector_of(const std::vector<double>& v, const char* option) {
  if (static_cast<int>(v.size()) != Model::dof) {
    throw bipedgen::InputError(std::string(option) + ": model " + Model::name + " has " + std::to_string(Model::dof) +
                               " coordinates, got " + std::to_string(v.size()) + " values");
  }
  for (size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]))
      throw bipedgen::InputError(std::string(option) + ": value " + std::to_string(i + 1) + " is not a finite number");
  }
  return Eigen::Map<const typename Model::template Vector<double>>(v.data());
}

// Finite results only: an overflow is an error naming the quantity and the inputs, never a null in the JSON.
template <class Value>
void require_finite(const Value& value, const char* what, const EvalRequest& r) {
  bool finite = true;
  if constexpr (std::is_arithmetic_v<Value>) {
    finite = std::isfinite(value);
  } else {
    finite = value.allFinite();
  }
  if (!finite) {
    throw bipedgen::InputError(std::string("the result overflowed: ") + what + " is not finite for model " + r.model +
                               " with the parameters in " + r.parameters.file + " at the given --q/--qd" + (r.qdd ? "/--qdd" : ""));
  }
}

// One model by its generated Traits; its functions are found by argument-dependent lookup.
template <class Model>
nlohmann::ordered_json evaluate_model(const EvalRequest& r) {
  const auto q = vector_of<Model>(r.q, "--q");
  const auto qd = vector_of<Model>(r.qd, "--qd");
  const auto k = constants_of<Model>(r.parameters);
  typename Model::template Matrix<double> H;
  typename Model::template Vector<double> c, G;
  dynamics(k, q, qd, H, c, G);
  require_finite(H, "H", r);
  require_finite(c, "c", r);
  require_finite(G, "G", r);
  const double kinetic = T(k, q, qd), potential = P(k, q);
  require_finite(kinetic, "T", r);
  require_finite(potential, "P", r);
  nlohmann::ordered_json out;
  out["model"] = Model::name;
  out["H"] = nlohmann::ordered_json::array();
  for (int i = 0; i < Model::dof; ++i) {
    std::vector<double> row;
    row.reserve(Model::dof);
    for (int j = 0; j < Model::dof; ++j) row.push_back(H(i, j));
    out["H"].push_back(row);
  }
  out["c"] = std::vector<double>(c.data(), c.data() + Model::dof);
  out["G"] = std::vector<double>(G.data(), G.data() + Model::dof);
  out["T"] = kinetic;
  out["P"] = potential;
  if (r.qdd) {
    const auto qdd = vector_of<Model>(*r.qdd, "--qdd");  // validated for every model
    if constexpr (Model::has_zmp) {
      const double zmp = x_zmp(k, q, qd, qdd);
      require_finite(zmp, "x_zmp (the bodies' vertical ground reaction is zero there)", r);
      out["x_zmp"] = zmp;
    }
  }
  return out;
}

template <class... Models>
nlohmann::ordered_json evaluate_one_of(const EvalRequest& r, std::tuple<Models...>* /*models*/) {
  nlohmann::ordered_json out;
  const bool found = ((r.model == Models::name ? (out = evaluate_model<Models>(r), true) : false) || ...);
  if (!found) {
    std::string names;
    ((names += (names.empty() ? "" : ", ") + std::string(Models::name)), ...);
    throw bipedgen::InputError("--model: unknown model '" + r.model + "' (" + names + ")");
  }
  return out;
}

}  // namespace

nlohmann::ordered_json evaluate(const EvalRequest& r) { return evaluate_one_of(r, static_cast<bipedgen::paper_biped::Models*>(nullptr)); }

}  // namespace biped
