#pragma once
// The MuJoCo model of biped simulate --passive: the compass gait's generated floating view
// (floating::mjcf, its qpos map), loaded as generated and then set for a passive walk down a
// slope: the floor turned to the slope, stiff near-plastic contacts, friction, small feet.
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>

#include "biped/mujoco/mujoco_calls.hpp"
#include "biped/passive/passive_walk.hpp"

namespace biped::passive {

struct ReplayOptions;

inline constexpr int kQpos = impact_view::kQpos;
inline constexpr int kFloatingDof = impact_view::kDof;

struct PassiveMujocoModel {
  ModelHandle model;
  int floor = -1;
  std::array<int, impact_view::kContacts> feet{};     // the foot geoms, kContactNames order
  std::array<int, impact_view::kContacts> contype{};  // and their generated contype
  Eigen::Matrix<double, kQpos, kFloatingDof> A;       // qpos = A q + b, qvel = A q' (q: the floating view's coordinates)
  Eigen::Matrix<double, kQpos, 1> b;
  Eigen::Matrix<double, kFloatingDof, kQpos> A_inverse;
  double foot_radius = 0;
};

// The generated MJCF with the floor turned about MuJoCo's y axis (the model's out-of-plane axis)
// so that it descends towards +x at slope_rad through the origin: gravity stays along -z, so
// MuJoCo's angles are the model's (from the vertical).
PassiveMujocoModel passive_mujoco_model(const Params& p, double slope_rad, const ReplayOptions& options);

// A foot's contact on (the generated contype) or off.
void set_foot_contact(const PassiveMujocoModel& pm, int foot, bool on);

// The foot point (the leg's end, below its sphere's centre along the leg) in MuJoCo's x, z.
Eigen::Vector2d foot_point(const PassiveMujocoModel& pm, const mjData* d, int foot);

}  // namespace biped::passive
