#pragma once
// Kinematics of one model view, as polynomials of the trigonometric ring:
// body COM positions, velocities, accelerations and angular rates, and the
// positions of constrained points. Velocities come from the chain rule
// through q, accelerations from one more time derivative.
#include <string>
#include <vector>

#include "bipedgen/robot_description.hpp"
#include "bipedgen/trig_ring.hpp"

namespace bipedgen {

struct BodyKinematics {
  std::string name;
  GiNaC::ex mass, inertia;
  bool rotates = false;
  Vec2 position, velocity, acceleration;
  GiNaC::ex omega, omega_dot;
};

struct PointKinematics {
  std::string name;
  Vec2 position;
};

struct ModelKinematics {
  std::string model;
  std::vector<Coordinate> q;
  std::vector<BodyKinematics> bodies;
  std::vector<PointKinematics> constraints;
  std::vector<PointKinematics> points;                    // every named point that moves with this model's coordinates only
  std::vector<PointKinematics> contacts;                  // the robot's contacts at such points (contact name, its point's position)
  std::vector<std::pair<std::string, GiNaC::ex>> limits;  // the limits in this model's coordinates: value >= 0
  GiNaC::ex gravity;
  std::string origin;   // the point positions are measured from ("" : the ground frame)
  std::string balance;  // the coordinate that balances the ZMP, or
  const TrigRing* ring = nullptr;

  bool origin_fixed_to_ground() const { return origin.empty(); }

  // d/dt of a ring polynomial in q and q': sum dF/dq q' + dF/dq' q''.
  GiNaC::ex time_derivative(const GiNaC::ex& e) const;
  // Partial derivative with respect to coordinate i.
  GiNaC::ex partial(const GiNaC::ex& e, size_t i) const { return ring->diff(e, q[i].q); }
  // The partials with respect to every coordinate (q order), in one pass over e.
  std::vector<GiNaC::ex> partials(const GiNaC::ex& e) const;
  // The same over the state (q, q', q''), in that order: 3n derivatives.
  std::vector<GiNaC::ex> state_partials(const GiNaC::ex& e) const;
};

// The ring must outlive the result.
ModelKinematics build_kinematics(const RobotDescription& robot, const std::string& model, const TrigRing& ring);

}  // namespace bipedgen
