#pragma once
// The generated models behind one interface, so that code written once (the
// `biped eval` command, the gait, the benchmarks) can run on any of them.
#include "biped/parameter_file.hpp"
#include "full_ss.hpp"
#include "stance_torso.hpp"
#include "swing.hpp"

namespace biped {

#define BIPED_MODEL(TYPE, NS, HAS_ZMP)                                                                     \
  struct TYPE {                                                                                            \
    static constexpr const char* name = #NS;                                                               \
    static constexpr int dof = bipedgen::NS::kDof;                                                         \
    static constexpr bool has_zmp = HAS_ZMP;                                                               \
    using Constants = bipedgen::NS::Constants<double>;                                                     \
    using Vector = bipedgen::NS::Vector<double>;                                                           \
    using Matrix = bipedgen::NS::Matrix<double>;                                                           \
    static Constants constants(const ParameterSet& p) {                                                    \
      return bipedgen::NS::constants(bipedgen::NS::make_params<double>(p));                                \
    }                                                                                                      \
    static void dynamics(const Constants& k, const Vector& q, const Vector& qd, Matrix& H, Vector& c,      \
                         Vector& G) {                                                                      \
      bipedgen::NS::dynamics(k, q, qd, H, c, G);                                                           \
    }                                                                                                      \
    static double kinetic_energy(const Constants& k, const Vector& q, const Vector& qd) {                  \
      return bipedgen::NS::T(k, q, qd);                                                                    \
    }                                                                                                      \
    static double potential_energy(const Constants& k, const Vector& q) { return bipedgen::NS::P(k, q); } \
  };

BIPED_MODEL(StanceTorso, stance_torso, true)
BIPED_MODEL(Swing, swing, false)
BIPED_MODEL(FullSingleSupport, full_ss, true)
#undef BIPED_MODEL

// The ZMP exists for the models fixed to the ground.
inline double x_zmp(const StanceTorso::Constants& k, const StanceTorso::Vector& q, const StanceTorso::Vector& qd,
                    const StanceTorso::Vector& qdd) {
  return bipedgen::stance_torso::x_zmp(k, q, qd, qdd);
}
inline double x_zmp(const FullSingleSupport::Constants& k, const FullSingleSupport::Vector& q,
                    const FullSingleSupport::Vector& qd, const FullSingleSupport::Vector& qdd) {
  return bipedgen::full_ss::x_zmp(k, q, qd, qdd);
}

}  // namespace biped
