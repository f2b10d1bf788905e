#include "bipedgen/codegen/function_catalogue.hpp"

#include <fmt/format.h>

namespace bipedgen::codegen {
namespace {

const std::string vq = "const Vector<S>& q", vqd = "const Vector<S>& qd", vqdd = "const Vector<S>& qdd";

std::vector<FunctionSpec> dynamics_functions(const Mechanics& m) {
  const size_t n = m.dof();
  FunctionSpec H{"Mass matrix H(q) (symmetric positive definite).", "Matrix<S>", "H", {vq}, "Matrix<S> out;", {}, {}};
  FunctionSpec c{"Coriolis and centrifugal vector c(q, q') = H'(q) q' - dT/dq.", "Vector<S>", "c", {vq, vqd}, "Vector<S> out;", {}, {}};
  FunctionSpec C{
      "Christoffel matrix C(q, q'): C q' = c and H' - 2C is skew-symmetric.", "Matrix<S>", "C", {vq, vqd}, "Matrix<S> out;", {}, {}};
  FunctionSpec G{"Gravity vector G(q) = dP/dq.", "Vector<S>", "G", {vq}, "Vector<S> out;", {}, {}};
  FunctionSpec hcg{"H, c and G together, sharing all common work (the inner loop of inverse and forward dynamics).",
                   "",
                   "dynamics",
                   {vq, vqd, "Matrix<S>& H", "Vector<S>& c", "Vector<S>& G"},
                   "",
                   {},
                   {}};
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) {
      H.outputs.emplace_back(fmt::format("out({}, {})", i, j), m.H(i, j));
      C.outputs.emplace_back(fmt::format("out({}, {})", i, j), m.C(i, j));
      hcg.outputs.emplace_back(fmt::format("H({}, {})", i, j), m.H(i, j));
    }
  }
  for (size_t i = 0; i < n; ++i) {
    c.outputs.emplace_back(fmt::format("out({})", i), m.c(i, 0));
    G.outputs.emplace_back(fmt::format("out({})", i), m.G(i, 0));
    hcg.outputs.emplace_back(fmt::format("c({})", i), m.c(i, 0));
  }
  for (size_t i = 0; i < n; ++i) hcg.outputs.emplace_back(fmt::format("G({})", i), m.G(i, 0));
  return {H,
          c,
          C,
          G,
          hcg,
          {"Kinetic energy T(q, q') by (9).", "S", "T", {vq, vqd}, "S out;", {{"out", m.T}}, {}},
          {"Potential energy P(q).", "S", "P", {vq}, "S out;", {{"out", m.P}}, {}}};
}

std::vector<FunctionSpec> kinematics_functions(const ModelKinematics& k) {
  FunctionSpec pos{"Centres of mass of the bodies (columns in kBodyNames order), x forward, y up.",
                   "BodyPoints<S>",
                   "com_positions",
                   {vq},
                   "BodyPoints<S> out;",
                   {},
                   {}};
  FunctionSpec acc{
      "Accelerations of the centres of mass.", "BodyPoints<S>", "com_accelerations", {vq, vqd, vqdd}, "BodyPoints<S> out;", {}, {}};
  for (size_t b = 0; b < k.bodies.size(); ++b) {
    for (size_t a = 0; a < 2; ++a) {
      pos.outputs.emplace_back(fmt::format("out({}, {})", a, b), k.bodies[b].position[a]);
      acc.outputs.emplace_back(fmt::format("out({}, {})", a, b), k.bodies[b].acceleration[a]);
    }
  }
  FunctionSpec points{"The named points of the model file that move with this model (columns in kPointNames order).",
                      "Points<S>",
                      "point_positions",
                      {vq},
                      "Points<S> out;",
                      {},
                      {}};
  for (size_t p = 0; p < k.points.size(); ++p)
    for (size_t a = 0; a < 2; ++a) points.outputs.emplace_back(fmt::format("out({}, {})", a, p), k.points[p].position[a]);
  return {pos, acc, points};
}

FunctionSpec zmp_split_function(const ZmpSplit& split, const ModelKinematics& k) {
  const std::string& b = k.q[split.balance].name;
  FunctionSpec f{"The ZMP's moment and vertical force split on the balance coordinate " + b +
                     ": zmp_moment = sum_i moment[i] * "
                     "sin^e0 cos^e1 rate^e2 acceleration^e3 of " +
                     b + " with e = kZmpSplitExponents[i] (the same for the force).",
                 "",
                 "zmp_split",
                 {vq, vqd, vqdd, "std::array<S, kZmpSplitTerms>& moment", "std::array<S, kZmpSplitTerms>& force"},
                 "",
                 {},
                 {}};
  for (size_t i = 0; i < split.terms.size(); ++i) {
    f.outputs.emplace_back(fmt::format("moment[{}]", i), split.terms[i].moment);
    f.outputs.emplace_back(fmt::format("force[{}]", i), split.terms[i].force);
  }
  return f;
}

std::vector<FunctionSpec> zmp_functions(const ZmpExpression& z) {
  return {{"Zero-moment point x (ground frame) over this model's bodies, from first principles: where the moment of the "
           "gravity-plus-inertia forces vanishes.",
           "S",
           "x_zmp",
           {vq, vqd, vqdd},
           "S out;",
           {},
           {{"out", {z.numerator, z.denominator}}}},
          {"Moment about the origin of this model's gravity-plus-inertia forces, counter-clockwise: x_zmp = zmp_moment / "
           "zmp_vertical_force. (Add fixed bodies' weights m g x and m g to both.)",
           "S",
           "zmp_moment",
           {vq, vqd, vqdd},
           "S out;",
           {{"out", z.numerator}},
           {}},
          {"Vertical ground reaction force that carries this model's bodies: sum m_i (y_i'' + g).",
           "S",
           "zmp_vertical_force",
           {vq, vqd, vqdd},
           "S out;",
           {{"out", z.denominator}},
           {}}};
}

std::vector<FunctionSpec> constraint_functions(const ConstraintMechanics& con, size_t n) {
  FunctionSpec r{"Position of point " + con.name + " (double support: it stays on the ground).",
                 "Point<S>",
                 con.name + "_position",
                 {vq},
                 "Point<S> out;",
                 {},
                 {}};
  FunctionSpec J{"Jacobian d(" + con.name + ")/dq.", "PointJacobian<S>", con.name + "_jacobian", {vq}, "PointJacobian<S> out;", {}, {}};
  FunctionSpec Jd{"J'(q, q') q' of point " + con.name + ".", "Point<S>", con.name + "_jacobian_dot_qd", {vq, vqd}, "Point<S> out;", {}, {}};
  for (unsigned a = 0; a < 2; ++a) {
    r.outputs.emplace_back(fmt::format("out({})", a), con.r(a, 0));
    Jd.outputs.emplace_back(fmt::format("out({})", a), con.Jdot_qd(a, 0));
    for (size_t j = 0; j < n; ++j) J.outputs.emplace_back(fmt::format("out({}, {})", a, j), con.J(a, static_cast<unsigned>(j)));
  }
  return {r, J, Jd};
}

void append(std::vector<FunctionSpec>& to, std::vector<FunctionSpec> more) {
  for (FunctionSpec& f : more) to.push_back(std::move(f));
}

}  // namespace

ModelFunctions model_functions(const Mechanics& m) {
  const ModelKinematics& k = m.kinematics;
  ModelFunctions out;
  out.functions = dynamics_functions(m);
  append(out.functions, kinematics_functions(k));
  if (k.origin_fixed_to_ground()) {
    const ZmpExpression z = zmp_first_principles(k);
    if (!k.balance.empty()) {
      out.zmp_split = zmp_split(z, k);
      out.functions.push_back(zmp_split_function(*out.zmp_split, k));
    }
    append(out.functions, zmp_functions(z));
    out.has_zmp = true;
  }
  for (const ConstraintMechanics& con : m.constraints) append(out.functions, constraint_functions(con, m.dof()));
  return out;
}

}  // namespace bipedgen::codegen
