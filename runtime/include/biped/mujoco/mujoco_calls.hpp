#pragma once
// The two MuJoCo calls both MuJoCo users here make (the cross-check's
// MujocoDynamics and the walker): an MJCF text compiled through MuJoCo's
// virtual file system, and the minimal pipeline that gives the joint-space
// mass matrix and bias forces without contacts or constraints.
#include <memory>
#include <span>
#include <string>

struct mjModel_;
struct mjData_;

namespace biped {

// Every MuJoCo model and data object of the project is owned by one of these.
struct MujocoModelDeleter {
  void operator()(mjModel_* m) const;
};
struct MujocoDataDeleter {
  void operator()(mjData_* d) const;
};
using ModelHandle = std::unique_ptr<mjModel_, MujocoModelDeleter>;
using DataHandle = std::unique_ptr<mjData_, MujocoDataDeleter>;
DataHandle make_data(const mjModel_* model);

// Throws with MuJoCo's message (and `name`) when the text does not compile; the caller owns the model.
ModelHandle load_mjcf(const std::string& name, const std::string& xml);

// At d's qpos and qvel: mj_kinematics, mj_comPos, mj_crb, mj_comVel, then M (nv x nv, row-major;
// symmetric) by mj_fullM and the bias c + G by mj_rne with flg_acc = 0.
void mass_and_bias(const mjModel_* m, mjData_* d, std::span<double> M, std::span<double> bias);

}  // namespace biped
