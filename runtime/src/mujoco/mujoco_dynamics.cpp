#include "biped/mujoco/mujoco_dynamics.hpp"

#include <mujoco/mujoco.h>

#include <stdexcept>

#include "biped/mujoco/mujoco_calls.hpp"

namespace biped {

MujocoDynamics::MujocoDynamics(const MujocoModel& model) : model_(model) {
  const std::string name = model.model + ".xml";
  m_ = load_mjcf(name, model.xml);
  if (m_->nv != model.J.rows()) {
    throw std::runtime_error("MuJoCo model " + name + " has an unexpected number of joints");
  }
  d_ = make_data(m_.get());
  dense_.resize(m_->nv, m_->nv);
  bias_.resize(m_->nv);
}

void MujocoDynamics::set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const Eigen::VectorXd qpos = model_.J * q + model_.q0, qvel = model_.J * qd;
  for (int i = 0; i < m_->nq; ++i) d_->qpos[i] = qpos(i);
  for (int i = 0; i < m_->nv; ++i) d_->qvel[i] = qvel(i);
}

void MujocoDynamics::bias_and_mass(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::MatrixXd& H, Eigen::VectorXd& bias) {
  set_state(q, qd);
  // a row-major nv x nv matrix; M is symmetric, so the layout does not matter
  mass_and_bias(m_.get(), d_.get(), {dense_.data(), static_cast<size_t>(dense_.size())}, {bias_.data(), static_cast<size_t>(bias_.size())});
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
  mj_forward(m_.get(), d_.get());
}

}  // namespace biped
