#pragma once
// MuJoCo as an independent engine for the same model: loads the MJCF from
// memory and returns H, c and G in the paper's coordinates,
// H = J^T M J and c + G = J^T bias (c alone with gravity switched off),
// from MuJoCo's minimal pipeline (mj_kinematics, mj_comPos, mj_crb,
// mj_comVel, mj_fullM, mj_rne with flg_acc = 0).
#include <Eigen/Core>
#include <memory>
#include <string>

#include "biped/mujoco/mujoco_calls.hpp"
#include "biped/mujoco/mujoco_model.hpp"

namespace biped {

class MujocoDynamics {
 public:
  explicit MujocoDynamics(const MujocoModel& model);

  struct Result {
    Eigen::MatrixXd H;
    Eigen::VectorXd c, G;
  };
  Result evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  // Only the pipeline and the projection (for the benchmark), gravity on.
  void bias_and_mass(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::MatrixXd& H, Eigen::VectorXd& bias);
  // mj_forward at the state (the full pipeline, for the benchmark).
  void forward(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

 private:
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  MujocoModel model_;
  ModelHandle m_;
  DataHandle d_;
  Eigen::MatrixXd dense_;
  Eigen::VectorXd bias_;
};

}  // namespace biped
