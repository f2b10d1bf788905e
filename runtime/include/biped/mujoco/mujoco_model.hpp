#pragma once
// The MuJoCo model (MJCF) of one of the generated models, written from the
// same parameter file: no second copy of the geometry to keep in step.
//
// The paper's plane x-y is MuJoCo's x-z; hinges turn about +y, so a positive
// MuJoCo angle tilts +z towards +x, as the paper's angles do. Every body's
// default frame is upright; the rolling foot (d = R theta) is a slide along x
// followed by a hinge at the circle centre; the hip point mass is fused into
// the stance thigh exactly (mass, centre of mass, inertia by parallel axes).
// MuJoCo's joints are relative, the paper's angles absolute: the two are
// related by a constant map, qpos = J q + q0, qvel = J q'.
#include <Eigen/Core>
#include <string>

#include "biped/planning/robot_parameters.hpp"

namespace biped {

struct MujocoModel {
  std::string model;   // stance_torso, swing or full_ss
  std::string xml;     // MJCF
  Eigen::MatrixXd J;   // nv x n: qvel = J q'
  Eigen::VectorXd q0;  // qpos = J q + q0
};

// rolling_sign = -1 builds J with the rolling constraint reversed (d = -R theta):
// a deliberately wrong map, for the negative control of the cross-check.
MujocoModel mujoco_model(const ParameterSet& p, const std::string& model, double rolling_sign = 1.0);

}  // namespace biped
