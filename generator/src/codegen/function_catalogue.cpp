#include "bipedgen/codegen/function_catalogue.hpp"

#include <fmt/format.h>

#include <array>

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

// ---- derivatives for the optimiser (exact, by GiNaC, on the derived polynomials) ----

FunctionSpec inverse_dynamics_jacobians_function(const Mechanics& m) {
  const ModelKinematics& k = m.kinematics;
  const size_t n = m.dof();
  FunctionSpec f{"Inverse dynamics tau = H q'' + c + G and its Jacobians d tau/dq, d tau/dq' (d tau/dq'' is H).",
                 "",
                 "inverse_dynamics_jacobians",
                 {vq, vqd, vqdd, "Vector<S>& tau", "Matrix<S>& tau_q", "Matrix<S>& tau_qd"},
                 "",
                 {},
                 {}};
  std::vector<GiNaC::ex> tau(n);
  for (size_t i = 0; i < n; ++i) {
    tau[i] = m.c(i, 0) + m.G(i, 0);
    for (size_t j = 0; j < n; ++j) tau[i] += m.H(i, j) * k.q[j].qdd;
    f.outputs.emplace_back(fmt::format("tau({})", i), tau[i]);
    tau[i] = k.ring->reduce(tau[i]);  // expanded once: each partial below is then taken term by term
  }
  for (size_t i = 0; i < n; ++i) {
    const std::vector<GiNaC::ex> d = k.state_partials(tau[i]);  // over q, q', q'': the first 2n are taken
    for (size_t j = 0; j < n; ++j) {
      f.outputs.emplace_back(fmt::format("tau_q({}, {})", i, j), d[j]);
      f.outputs.emplace_back(fmt::format("tau_qd({}, {})", i, j), d[n + j]);
    }
  }
  return f;
}

// The ground's force on the model's bodies (x, y) and its moment about the origin: what the
// contact must supply, for the friction cone and the centre of pressure. The gradient of
// x_zmp = moment / vertical force is (d moment - x_zmp d force) / force from its Jacobian rows:
// emitted as one fraction per column it cost 10 496 operations against this Jacobian's 915.
std::array<GiNaC::ex, 3> ground_reaction(const ModelKinematics& k, const ZmpExpression& z) {
  GiNaC::ex fx = 0;
  for (const BodyKinematics& b : k.bodies) fx += b.mass * b.acceleration[0];
  return {k.ring->reduce(fx), z.denominator, z.numerator};
}

std::vector<FunctionSpec> ground_reaction_functions(const ModelKinematics& k, const ZmpExpression& z) {
  const std::string reaction_type = "Eigen::Matrix<S, 3, 1>", jacobian_type = "Eigen::Matrix<S, 3, 3 * kDof>";
  FunctionSpec r{
      "Ground reaction on this model's bodies: horizontal force, vertical force (zmp_vertical_force), moment about "
      "the origin (zmp_moment). (Add fixed bodies' weights to the last two.)",
      reaction_type,
      "ground_reaction",
      {vq, vqd, vqdd},
      reaction_type + " out;",
      {},
      {}};
  FunctionSpec J{"Jacobian of ground_reaction with respect to (q, q', q''), in that column order.",
                 jacobian_type,
                 "ground_reaction_jacobian",
                 {vq, vqd, vqdd},
                 jacobian_type + " out;",
                 {},
                 {}};
  const std::array<GiNaC::ex, 3> reaction = ground_reaction(k, z);
  const size_t columns = 3 * k.q.size();
  for (size_t a = 0; a < 3; ++a) {
    r.outputs.emplace_back(fmt::format("out({})", a), reaction[a]);
    const std::vector<GiNaC::ex> row = k.state_partials(reaction[a]);
    for (size_t j = 0; j < columns; ++j) J.outputs.emplace_back(fmt::format("out({}, {})", a, j), row[j]);
  }
  return {r, J};
}

FunctionSpec velocity_jacobian_function(const ConstraintMechanics& con, const ModelKinematics& k) {
  FunctionSpec f{"d(J q')/dq of point " + con.name + ": with " + con.name + "_jacobian (d(J q')/dq' = J) the Jacobians of its velocity.",
                 "PointJacobian<S>",
                 con.name + "_velocity_jacobian",
                 {vq, vqd},
                 "PointJacobian<S> out;",
                 {},
                 {}};
  for (unsigned a = 0; a < 2; ++a) {
    GiNaC::ex velocity = 0;
    for (size_t j = 0; j < k.q.size(); ++j) velocity += con.J(a, static_cast<unsigned>(j)) * k.q[j].qd;
    const std::vector<GiNaC::ex> row = k.partials(k.ring->reduce(velocity));
    for (size_t j = 0; j < k.q.size(); ++j) f.outputs.emplace_back(fmt::format("out({}, {})", a, j), row[j]);
  }
  return f;
}

// Row `axis` of the Jacobian of a point's acceleration J q'' + J' q' over (q, q', q'').
std::vector<GiNaC::ex> acceleration_jacobian_row(const ConstraintMechanics& con, const ModelKinematics& k, unsigned axis) {
  const size_t n = k.q.size();
  GiNaC::ex acceleration = con.Jdot_qd(axis, 0);
  for (size_t j = 0; j < n; ++j) acceleration += con.J(axis, static_cast<unsigned>(j)) * k.q[j].qdd;
  return k.state_partials(k.ring->reduce(acceleration));
}

// The point's acceleration J q'' + J' q' over (q, q', q''): held at zero in double support, so
// the closed chain's constraint rows need its third derivatives in q, which only the generator has.
FunctionSpec acceleration_jacobian_function(const ConstraintMechanics& con, const ModelKinematics& k) {
  const std::string type = "Eigen::Matrix<S, 2, 3 * kDof>";
  FunctionSpec f{"Jacobian of the acceleration J q'' + J' q' of point " + con.name + " with respect to (q, q', q''), in that column order.",
                 type,
                 con.name + "_acceleration_jacobian",
                 {vq, vqd, vqdd},
                 type + " out;",
                 {},
                 {}};
  for (unsigned a = 0; a < 2; ++a) {
    const std::vector<GiNaC::ex> row = acceleration_jacobian_row(con, k, a);
    for (size_t j = 0; j < row.size(); ++j) f.outputs.emplace_back(fmt::format("out({}, {})", a, j), row[j]);
  }
  return f;
}

// Every contact by index (rows 2i, 2i + 1: contact i's x and y), for code written once for any
// robot: positions, Jacobians, J' q' and the Jacobian of the acceleration over (q, q', q'').
std::vector<FunctionSpec> contact_functions(const Mechanics& m) {
  const ModelKinematics& k = m.kinematics;
  const size_t n = m.dof();
  const std::string rows = "2 * kContacts";
  FunctionSpec r{"Positions of the contacts (columns in kContactNames order).",
                 "ContactPoints<S>",
                 "contact_positions",
                 {vq},
                 "ContactPoints<S> out;",
                 {},
                 {}};
  FunctionSpec J{"Jacobians of the contacts: rows 2i, 2i + 1 are contact i's x and y.",
                 "ContactJacobian<S>",
                 "contact_jacobians",
                 {vq},
                 "ContactJacobian<S> out;",
                 {},
                 {}};
  const std::string vec = "Eigen::Matrix<S, " + rows + ", 1>", acc = "Eigen::Matrix<S, " + rows + ", 3 * kDof>";
  FunctionSpec Jd{
      "J'(q, q') q' of the contacts (rows as contact_jacobians).", vec, "contact_jacobians_dot_qd", {vq, vqd}, vec + " out;", {}, {}};
  FunctionSpec Ja{"Jacobian of the contacts' accelerations J q'' + J' q' with respect to (q, q', q''), in that column order.",
                  acc,
                  "contact_acceleration_jacobians",
                  {vq, vqd, vqdd},
                  acc + " out;",
                  {},
                  {}};
  for (size_t i = 0; i < m.contacts.size(); ++i) {
    const ConstraintMechanics& con = m.contacts[i];
    for (unsigned a = 0; a < 2; ++a) {
      const size_t row = 2 * i + a;
      r.outputs.emplace_back(fmt::format("out({}, {})", a, i), con.r(a, 0));
      Jd.outputs.emplace_back(fmt::format("out({})", row), con.Jdot_qd(a, 0));
      for (size_t j = 0; j < n; ++j) J.outputs.emplace_back(fmt::format("out({}, {})", row, j), con.J(a, static_cast<unsigned>(j)));
      const std::vector<GiNaC::ex> jacobian = acceleration_jacobian_row(con, k, a);
      for (size_t j = 0; j < jacobian.size(); ++j) Ja.outputs.emplace_back(fmt::format("out({}, {})", row, j), jacobian[j]);
    }
  }
  return {r, J, Jd, Ja};
}

// The joint limits in this model's coordinates (each value >= 0) and their Jacobian.
std::vector<FunctionSpec> limit_functions(const ModelKinematics& k) {
  FunctionSpec v{"The limits' values (kLimitNames order); each must stay >= 0.",
                 "Eigen::Matrix<S, kLimits, 1>",
                 "limits",
                 {vq},
                 "Eigen::Matrix<S, kLimits, 1> out;",
                 {},
                 {}};
  FunctionSpec J{
      "Jacobian of limits(q).", "Eigen::Matrix<S, kLimits, kDof>", "limits_jacobian", {vq}, "Eigen::Matrix<S, kLimits, kDof> out;", {}, {}};
  for (size_t i = 0; i < k.limits.size(); ++i) {
    v.outputs.emplace_back(fmt::format("out({})", i), k.limits[i].second);
    const std::vector<GiNaC::ex> row = k.partials(k.limits[i].second);
    for (size_t j = 0; j < k.q.size(); ++j) J.outputs.emplace_back(fmt::format("out({}, {})", i, j), row[j]);
  }
  return {v, J};
}

void append(std::vector<FunctionSpec>& to, std::vector<FunctionSpec> more) {
  for (FunctionSpec& f : more) to.push_back(std::move(f));
}

}  // namespace

ModelFunctions model_functions(const Mechanics& m) {
  const ModelKinematics& k = m.kinematics;
  ModelFunctions out;
  out.functions = dynamics_functions(m);
  out.functions.push_back(inverse_dynamics_jacobians_function(m));
  append(out.functions, kinematics_functions(k));
  if (k.origin_fixed_to_ground()) {
    const ZmpExpression z = zmp_first_principles(k);
    if (!k.balance.empty()) {
      out.zmp_split = zmp_split(z, k);
      out.functions.push_back(zmp_split_function(*out.zmp_split, k));
    }
    append(out.functions, zmp_functions(z));
    append(out.functions, ground_reaction_functions(k, z));
    out.has_zmp = true;
  }
  if (!m.contacts.empty()) append(out.functions, contact_functions(m));
  if (!k.limits.empty()) append(out.functions, limit_functions(k));
  for (const ConstraintMechanics& con : m.constraints) {
    append(out.functions, constraint_functions(con, m.dof()));
    out.functions.push_back(velocity_jacobian_function(con, k));
    out.functions.push_back(acceleration_jacobian_function(con, k));
  }
  return out;
}

}  // namespace bipedgen::codegen
