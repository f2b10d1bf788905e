#include "biped/mujoco/mujoco_model.hpp"

#include <stdexcept>
#include <tuple>

#include "biped/planning/generated_models.hpp"

namespace biped {

MujocoModel mujoco_model(const ParameterSet& p, const std::string& model) {
  MujocoModel out;
  bool found = false;
  std::apply(
      [&](auto... traits) {
        (
            [&](auto t) {
              using Traits = decltype(t);
              if (model == Traits::name) {
                out = mujoco_model_of<Traits>(params_of(p));
                found = true;
              }
            }(traits),
            ...);
      },
      robot_model::Models{});
  if (!found) throw std::invalid_argument("no MuJoCo model for '" + model + "'");
  return out;
}

}  // namespace biped
