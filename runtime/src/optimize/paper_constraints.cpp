#include "biped/optimize/paper_constraints.hpp"

#include "biped/planning/zmp_reference.hpp"

namespace biped {

namespace fs = bipedgen::paper_biped::full_ss;

const std::array<const char*, kPaperRows> kPaperRowNames = {"centre of pressure on the paper's ZMP reference",
                                                            "stance knee flexion rate = 0 (straight, paper_constraints)"};

PaperRows paper_rows(const StanceModel& m, const NodeState& s, double zmp_reference) {
  PaperRows out;
  out.jacobian.setZero();
  const Eigen::Vector3d r = fs::ground_reaction(m.k, s.q, s.qd, s.qdd);
  const Eigen::Matrix<double, 3, Transcription::kNodeVariables> dr = fs::ground_reaction_jacobian(m.k, s.q, s.qd, s.qdd);
  out.value(zmp_on_reference) = r(2) - zmp_reference * (r(1) + m.foot_weight);
  out.jacobian.row(zmp_on_reference) = dr.row(2) - zmp_reference * dr.row(1);
  // the flexion's rate: knee_flexion's (constant) Jacobian times q'
  const KneeFlexion knees = knee_flexion(m, s.q);
  out.value(stance_knee_rate) = knees.jacobian.row(0) * s.qd;
  out.jacobian.block<1, Transcription::kDof>(stance_knee_rate, Transcription::kDof) = knees.jacobian.row(0);
  return out;
}

int first_paper_row(const Transcription& t, int k) { return k == t.intervals() ? stance_knee_rate : zmp_on_reference; }
int paper_row_count(const Transcription& /*t*/, int k) { return k == 0 ? 2 : 1; }

double paper_zmp_reference(const ProblemSpec& p, const Transcription& t, int k) {
  GaitSpec g;
  g.step_length = p.step_length;
  g.step_period = t.h() * t.intervals();
  g.double_support_fraction = static_cast<double>(t.lift_off()) / t.intervals();
  g.zmp_shape = p.paper.zmp_shape;
  g.zmp_single_support_travel = p.paper.zmp_single_support_travel;
  return zmp_reference(g, k * t.h());
}

}  // namespace biped
