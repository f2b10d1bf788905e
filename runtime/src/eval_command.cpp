#include "biped/eval_command.hpp"

#include <stdexcept>

#include "biped/models.hpp"

namespace biped {
namespace {

template <class Model>
typename Model::Vector vector_of(const std::vector<double>& v, const char* option) {
  if (static_cast<int>(v.size()) != Model::dof) {
    throw std::invalid_argument(std::string(option) + ": model " + Model::name + " has " + std::to_string(Model::dof) +
                                " coordinates, got " + std::to_string(v.size()) + " values");
  }
  return Eigen::Map<const typename Model::Vector>(v.data());
}

template <class Model>
nlohmann::ordered_json evaluate_model(const EvalRequest& r) {
  const auto q = vector_of<Model>(r.q, "--q");
  const auto qd = vector_of<Model>(r.qd, "--qd");
  const auto k = Model::constants(r.parameters);
  typename Model::Matrix H;
  typename Model::Vector c, G;
  Model::dynamics(k, q, qd, H, c, G);
  nlohmann::ordered_json out;
  out["model"] = Model::name;
  out["H"] = nlohmann::ordered_json::array();
  for (int i = 0; i < Model::dof; ++i) {
    std::vector<double> row;
    for (int j = 0; j < Model::dof; ++j) row.push_back(H(i, j));
    out["H"].push_back(row);
  }
  out["c"] = std::vector<double>(c.data(), c.data() + Model::dof);
  out["G"] = std::vector<double>(G.data(), G.data() + Model::dof);
  out["T"] = Model::kinetic_energy(k, q, qd);
  out["P"] = Model::potential_energy(k, q);
  if constexpr (Model::has_zmp) {
    if (r.qdd) out["x_zmp"] = x_zmp(k, q, qd, vector_of<Model>(*r.qdd, "--qdd"));
  } else if (r.qdd) {
    vector_of<Model>(*r.qdd, "--qdd");  // still validated
  }
  return out;
}

}  // namespace

nlohmann::ordered_json evaluate(const EvalRequest& r) {
  if (r.model == StanceTorso::name) return evaluate_model<StanceTorso>(r);
  if (r.model == Swing::name) return evaluate_model<Swing>(r);
  if (r.model == FullSingleSupport::name) return evaluate_model<FullSingleSupport>(r);
  throw std::invalid_argument("--model: unknown model '" + r.model + "' (stance_torso, swing, full_ss)");
}

}  // namespace biped
