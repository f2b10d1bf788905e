#include "biped/mujoco_dynamics.hpp"

#include <mujoco/mujoco.h>

#include <cstring>
#include <stdexcept>

namespace biped {

MujocoDynamics::MujocoDynamics(const MujocoModel& model) : model_(model) {
  auto vfs = std::make_unique<mjVFS>();  // large: not on the stack
  mj_defaultVFS(vfs.get());
  const std::string name = model.model + ".xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(model.xml.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot make a virtual file for " + name);
  }
  const int index = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[index], model.xml.data(), model.xml.size());
  char error[1000] = "";
  m_ = mj_loadXML(name.c_str(), vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (m_ == nullptr) throw std::runtime_error("MuJoCo cannot load the generated " + name + ": " + error);
  if (m_->nv != model.J.rows()) throw std::runtime_error("MuJoCo model " + name + " has an unexpected number of joints");
  d_ = mj_makeData(m_);
  dense_.resize(m_->nv, m_->nv);
  bias_.resize(m_->nv);
}

MujocoDynamics::~MujocoDynamics() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

void MujocoDynamics::set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const Eigen::VectorXd qpos = model_.J * q + model_.q0, qvel = model_.J * qd;
  for (int i = 0; i < m_->nq; ++i) d_->qpos[i] = qpos(i);
  for (int i = 0; i < m_->nv; ++i) d_->qvel[i] = qvel(i);
}

void MujocoDynamics::bias_and_mass(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::MatrixXd& H, Eigen::VectorXd& bias) {
  set_state(q, qd);
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
  mj_crb(m_, d_);
  mj_comVel(m_, d_);
  // mj_fullM writes a row-major nv x nv matrix; M is symmetric, so the layout does not matter
  mj_fullM(m_, dense_.data(), d_->qM);
  mj_rne(m_, d_, 0, bias_.data());
  H = model_.J.transpose() * dense_ * model_.J;
  bias = model_.J.transpose() * bias_;
}

MujocoDynamics::Result MujocoDynamics::evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  Result r;
  Eigen::VectorXd with_gravity;
  bias_and_mass(q, qd, r.H, with_gravity);
  const mjtNum g = m_->opt.gravity[2];
  m_->opt.gravity[2] = 0;
  Eigen::MatrixXd unused;
  bias_and_mass(q, qd, unused, r.c);
  m_->opt.gravity[2] = g;
  r.G = with_gravity - r.c;
  return r;
}

void MujocoDynamics::forward(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  set_state(q, qd);
  mj_forward(m_, d_);
}

}  // namespace biped
