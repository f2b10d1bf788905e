#pragma once
// The MuJoCo walker of `biped simulate`: the model file's floating view as the
// generator writes it (its MJCF, with the floor and the contacts' geoms, and the
// map qpos = A q + b, qvel = A q'), tuned for the replay (timestep, contact
// and equality stiffness). Its coordinates are the base contact's x, y and
// pitch, then the model's own, then one per tie: an equality of the view that
// is not a rolling pair (a hinge tied to a slide) keeps a sole parallel to the
// base (the paper's soles "level by fiat"); the walker drives it by a motor
// instead (on the ground both soles are held flat by the floor, and with the
// tie their pitch would be held twice). So qpos = A q + E t + b (E: the ties'
// directions, t their lengths), and generalized forces f on the actuated
// coordinates and the ties reach MuJoCo as torques of motors on the hinges off
// the base, W_m^T tau_m = S f (W = [A E], W_m its motors' rows): the same power
// on every motion the remaining equalities allow, nothing on the base.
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
inline constexpr int kTies = 1;                           // the paper's swing sole kept parallel
inline constexpr int kWalkerDof = Floating::dof + kTies;  // the floating coordinates, then the ties
using WalkerQ = Eigen::Matrix<double, kWalkerDof, 1>;
using WalkerForces = Eigen::Matrix<double, Floating::actuated + kTies, 1>;  // the actuated coordinates', then the ties'
using QposVector = Eigen::Matrix<double, Floating::qpos, 1>;
using WalkerMap = Eigen::Matrix<double, Floating::qpos, kWalkerDof>;
static_assert(Floating::free_base, "the walker stands on a floating view");

struct WalkerContact {
  double timestep = 0.0005;          // s
  double contact_timeconst = 0.001;  // s, the contacts' solref (at least 2 timesteps are used)
};

// A state in the walker's coordinates.
struct WalkerState {
  WalkerQ q = WalkerQ::Zero(), qd = WalkerQ::Zero();
  [[nodiscard]] FloatingQ floating_q() const { return q.head<Floating::dof>(); }
  [[nodiscard]] FloatingQ floating_qd() const { return qd.head<Floating::dof>(); }
};

class FloatingWalker {
 public:
  // Throws bipedgen::InputError with MuJoCo's message if the generated model does not load.
  FloatingWalker(const ParameterSet& robot, const WalkerContact& contact);

  [[nodiscard]] mjModel_* model() const { return model_.get(); }

  // MuJoCo's state in the walker's coordinates (least squares through the map: exact where the
  // rolling equalities hold), and back.
  [[nodiscard]] WalkerState state(const mjData_* d) const;
  void set_state(mjData_* d, const WalkerState& s) const;
  [[nodiscard]] QposVector qacc(const WalkerQ& qdd) const { return map_ * qdd; }
  [[nodiscard]] QposVector generalized_forces(const WalkerForces& f) const { return actuation_ * f; }
  // qvel = map q' (the floating view's A, then the ties' directions)
  [[nodiscard]] const WalkerMap& map() const { return map_; }
  // The generalized forces' selection: the actuated coordinates', then the ties'.
  [[nodiscard]] static Eigen::Matrix<double, kWalkerDof, Floating::actuated + kTies> selection();

  [[nodiscard]] int floor_geom() const { return floor_; }
  [[nodiscard]] int contact_geom(int contact) const { return geoms_[static_cast<size_t>(contact)]; }
  // A contact's point in MuJoCo (world x, z): the middle of its geom's lower face.
  [[nodiscard]] Eigen::Vector2d contact_point(const mjData_* d, int contact) const;
  // The tilt of a contact's geom, its z axis towards +x (rad).
  [[nodiscard]] double contact_pitch(const mjData_* d, int contact) const;
  // The largest slip of a rolling equality (a hinge tied to a slide), in metres of the slide.
  [[nodiscard]] double rolling_violation(const mjData_* d) const;
  // The rotational inertia MuJoCo gives the masses at a sole's point (see floating_walker.cpp).
  [[nodiscard]] double sole_inertia(int contact) const { return sole_inertia_[static_cast<size_t>(contact)]; }

 private:
  ModelHandle model_;
  WalkerMap map_;
  QposVector b_;
  Eigen::Matrix<double, kWalkerDof, Floating::qpos> left_inverse_;               // (W^T W)^-1 W^T
  Eigen::Matrix<double, Floating::qpos, Floating::actuated + kTies> actuation_;  // the motors' rows: W_m^-T S
  std::array<int, Floating::contacts> geoms_{};
  std::array<double, Floating::contacts> sole_inertia_{};
  int floor_ = -1;
};

}  // namespace biped
