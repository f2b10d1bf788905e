#pragma once
// The MuJoCo model (MJCF) of a generated model, as its header writes it (mjcf(), from the model
// file's chain: docs/generated_code.md#the-mjcf), with the linear map between MuJoCo's joints and
// the model's coordinates, qpos = J q + q0, qvel = J q'. Nothing here restates the robot.
#include <Eigen/Core>
#include <string>

#include "biped/planning/robot_parameters.hpp"

namespace biped {

struct MujocoModel {
  std::string model;   // the generated model's name
  std::string xml;     // MJCF
  Eigen::MatrixXd J;   // nv x n: qvel = J q'
  Eigen::VectorXd q0;  // qpos = J q + q0
};

// The MJCF and qpos map of a generated model (by its Traits) for one set of parameters.
template <class Traits>
MujocoModel mujoco_model_of(const robot_model::Params<double>& p) {
  Eigen::Matrix<double, Traits::qpos, Traits::dof> A;
  Eigen::Matrix<double, Traits::qpos, 1> b;
  Traits::qpos_map(p, A, b);
  return {Traits::name, Traits::mjcf(p), A, b};
}

// The same by the model's name (stance_torso, swing, full_ss); std::invalid_argument for another.
MujocoModel mujoco_model(const ParameterSet& p, const std::string& model);

}  // namespace biped
