#pragma once
// The MuJoCo walker of `biped simulate`: the model file's floating view as the
// generator writes it (its MJCF, with the floor and the contacts' geoms, and the
// map qpos = A q + b, qvel = A q'), tuned for the replay (timestep, contact
// and equality stiffness). Its coordinates q are the base contact's x, y and
// pitch, then the model's own. Generalized forces tau on the actuated
// coordinates reach MuJoCo as qfrc = A (A^T A)^-1 S tau (S the emitted
// actuation matrix): the same power tau . q' on every motion the equalities
// allow, and nothing on the base.
#include <Eigen/Core>

#include <array>

#include "biped/mujoco/mujoco_calls.hpp"
#include "biped/planning/robot_parameters.hpp"
#include "bipedgen/paper_biped/floating.hpp"

struct mjModel_;
struct mjData_;

namespace biped {

using Floating = bipedgen::paper_biped::floating::Traits;
using FloatingQ = Floating::Vector<double>;
using FloatingConstants = Floating::Constants<double>;
using QposVector = Eigen::Matrix<double, Floating::qpos, 1>;
using ActuatedForces = Eigen::Matrix<double, Floating::actuated, 1>;
static_assert(Floating::free_base, "the walker stands on a floating view");

struct WalkerContact {
  double timestep = 0.0005;          // s
  double contact_timeconst = 0.001;  // s, the contacts' solref (at least 2 timesteps are used)
};

// A state in the floating view's coordinates.
struct FloatingState {
  FloatingQ q = FloatingQ::Zero(), qd = FloatingQ::Zero();
};

class FloatingWalker {
 public:
  // Throws bipedgen::InputError with MuJoCo's message if the generated model does not load.
  FloatingWalker(const ParameterSet& robot, const WalkerContact& contact);

  [[nodiscard]] mjModel_* model() const { return model_.get(); }

  // MuJoCo's state in the floating coordinates (least squares through the map: exact where the
  // equalities hold), and back.
  [[nodiscard]] FloatingState state(const mjData_* d) const;
  void set_state(mjData_* d, const FloatingState& s) const;
  [[nodiscard]] QposVector qacc(const FloatingQ& qdd) const { return A_ * qdd; }
  [[nodiscard]] QposVector generalized_forces(const ActuatedForces& tau) const { return actuation_ * tau; }
  // The map's columns as MuJoCo's dofs see them (qvel = A q').
  [[nodiscard]] const Eigen::Matrix<double, Floating::qpos, Floating::dof>& map() const { return A_; }

  [[nodiscard]] int floor_geom() const { return floor_; }
  [[nodiscard]] int contact_geom(int contact) const { return geoms_[static_cast<size_t>(contact)]; }
  // A contact's point in MuJoCo (world x, z): the middle of its geom's lower face.
  [[nodiscard]] Eigen::Vector2d contact_point(const mjData_* d, int contact) const;
  // The tilt of a contact's geom, its z axis towards +x (rad).
  [[nodiscard]] double contact_pitch(const mjData_* d, int contact) const;
  // The largest slip of a rolling equality (a hinge tied to a slide), in metres of the slide.
  [[nodiscard]] double rolling_violation(const mjData_* d) const;

 private:
  ModelHandle model_;
  Eigen::Matrix<double, Floating::qpos, Floating::dof> A_;
  QposVector b_;
  Eigen::Matrix<double, Floating::dof, Floating::qpos> left_inverse_;   // (A^T A)^-1 A^T
  Eigen::Matrix<double, Floating::qpos, Floating::actuated> actuation_;  // A (A^T A)^-1 S
  std::array<int, Floating::contacts> geoms_{};
  int floor_ = -1;
};

}  // namespace biped
