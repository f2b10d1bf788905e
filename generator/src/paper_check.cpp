#include "bipedgen/paper_check.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "bipedgen/correction_search.hpp"
#include "bipedgen/expression_parser.hpp"
#include "bipedgen/expression_text.hpp"
#include "bipedgen/kinematics.hpp"
#include "bipedgen/lagrange.hpp"
#include "bipedgen/monomial_split.hpp"
#include "bipedgen/numeric_probe.hpp"
#include "bipedgen/zmp_symbolic.hpp"

namespace bipedgen {
using namespace GiNaC;

namespace {

std::string matrix_text(const matrix& m, const std::function<ex(const ex&)>& show) {
  if (m.rows() == 1 && m.cols() == 1) return to_text(show(m(0, 0)));
  std::string out = "[";
  for (unsigned i = 0; i < m.rows(); ++i) {
    if (i > 0) out += ", ";
    if (m.cols() > 1) out += "[";
    for (unsigned j = 0; j < m.cols(); ++j) out += (j > 0 ? ", " : "") + to_text(show(m(i, j)));
    if (m.cols() > 1) out += "]";
  }
  return out + "]";
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// One derivation per model, shared by the groups that check it.
struct DerivedModel {
  TrigRing ring;
  ModelKinematics kinematics;
  Mechanics mechanics;
  DerivedModel(const RobotDescription& robot, const std::string& model)
      : ring(robot.ring()), kinematics(build_kinematics(robot, model, ring)), mechanics(derive_mechanics(kinematics)) {}
  DerivedModel(const DerivedModel&) = delete;
  DerivedModel& operator=(const DerivedModel&) = delete;
  ~DerivedModel() = default;
};

class GroupCheck {
 public:
  GroupCheck(const RobotDescription& robot, const PrintedGroup& group, const DerivedModel& model)
      : group_(group), ring_(model.ring), kinematics_(model.kinematics), mechanics_(model.mechanics) {
    for (const ex& s : ring_.ring_variables()) state_.append(s);
    for (const Coordinate& c : robot.coordinates) state_.append(c.q).append(c.qd).append(c.qdd);
    for (const PrintedCoefficient& c : group.coefficients) printed_defs_[c.symbol] = c.definition;
    for (const std::string& name : group.unknown_symbols) {
      for (const Parameter& p : robot.parameters) {
        if (lower(p.name) == lower(name)) symbol_candidates_.emplace_back(group.table.at(name), p.symbol);
      }
    }
    implied_ = implied_coefficients(judged_formulas());
  }
  GroupCheck(const GroupCheck&) = delete;
  GroupCheck& operator=(const GroupCheck&) = delete;
  ~GroupCheck() = default;

  std::vector<CheckResult> run() const {
    std::vector<CheckResult> out;
    for (const PrintedCoefficient& c : group_.coefficients) out.push_back(check_coefficient(c));
    for (const PrintedFormula& f : group_.formulas) {
      out.push_back(f.quantity == "x_zmp" ? check_zmp(f) : check_formula(f));
    }
    return out;
  }

 private:
  // ---- values -------------------------------------------------------------
  matrix derived_of(const PrintedFormula& f) const {
    if (f.quantity == "T") return matrix{{mechanics_.T}};
    if (f.quantity == "P") return matrix{{mechanics_.P}};
    if (f.quantity == "H") return mechanics_.H;
    if (f.quantity == "C") return mechanics_.c;
    if (f.quantity == "G") return mechanics_.G;
    throw std::invalid_argument("printed formula " + f.id + ": unknown quantity '" + f.quantity + "'");
  }

  // The printed value with coefficients substituted; C is judged as C q'.
  matrix printed_of(const PrintedFormula& f, const exmap& coefficients) const {
    matrix p = ex_to<matrix>(f.value.subs(coefficients));
    if (f.quantity != "C") return p;
    matrix qd(p.cols(), 1);
    for (unsigned j = 0; j < p.cols(); ++j) qd(j, 0) = kinematics_.q.at(j).qd;
    return p.mul(qd);
  }

  ex entry_difference(const ex& derived, const ex& printed) const { return ring_.reduce(derived - ring_.from_expression(printed)); }

  bool same(const ex& derived, const ex& printed) const { return ring_.is_zero(entry_difference(derived, printed)); }

  bool matches(const matrix& derived, const matrix& printed) const {
    if (derived.rows() != printed.rows() || derived.cols() != printed.cols()) return false;
    for (unsigned i = 0; i < derived.rows(); ++i)
      for (unsigned j = 0; j < derived.cols(); ++j)
        if (!same(derived(i, j), printed(i, j))) return false;
    return true;
  }

  bool numeric_matches(const matrix& derived, const matrix& printed) const {
    for (unsigned i = 0; i < derived.rows(); ++i)
      for (unsigned j = 0; j < derived.cols(); ++j)
        if (!probe_.equal(ring_.to_trig(derived(i, j)), printed(i, j))) return false;
    return true;
  }

  ex show(const ex& e) const { return ring_.to_harmonic(ring_.reduce(e)); }

  // ---- coefficients -------------------------------------------------------
  std::vector<const PrintedFormula*> judged_formulas() const {
    std::vector<const PrintedFormula*> fs;
    for (const PrintedFormula& f : group_.formulas) {
      if (std::find(group_.judged_in.begin(), group_.judged_in.end(), f.id) != group_.judged_in.end()) fs.push_back(&f);
    }
    return fs;
  }

  // The coefficient values that make the printed formulas equal to the
  // derivation, found by matching coefficients of the state monomials.
  std::optional<exmap> implied_coefficients(const std::vector<const PrintedFormula*>& fs) const {
    lst equations, unknowns;
    for (const PrintedCoefficient& c : group_.coefficients) unknowns.append(c.symbol);
    if (unknowns.nops() == 0 || fs.empty()) return std::nullopt;
    for (const PrintedFormula* f : fs) {
      const matrix d = derived_of(*f), p = printed_of(*f, {});
      for (unsigned i = 0; i < d.rows(); ++i)
        for (unsigned j = 0; j < d.cols(); ++j)
          for (const auto& [mono, coef] : split_monomials(entry_difference(d(i, j), p(i, j)), state_)) equations.append(coef == 0);
    }
    ex solution;
    try {
      solution = lsolve(equations, unknowns);
    } catch (const std::exception&) {
      return std::nullopt;
    }
    if (solution.nops() == 0) return std::nullopt;
    exmap values;
    for (const ex& rel : solution) {
      bool free = false;
      for (const ex& u : unknowns) free = free || rel.rhs().has(u);
      if (!free) values[rel.lhs()] = normal(rel.rhs());
    }
    return values;
  }

  CheckResult check_coefficient(const PrintedCoefficient& c) const {
    CheckResult r{c.id, group_.name, false, c.text, "", "", {}, true};
    if (!implied_ || !implied_->contains(c.symbol)) {
      r.derived = "(not determined)";
      r.difference = "(not determined)";
      r.notes.push_back("no value of " + c.id + " makes the printed formulas that use it agree with the derivation");
      return r;
    }
    const ex implied = implied_->at(c.symbol);
    const ex diff = normal(implied - c.definition);
    r.match = diff.is_zero();
    r.derived = to_text(implied);
    r.difference = to_text(diff);
    r.numeric_agrees = coefficient_numeric_verdict(c) == r.match;
    if (!r.match) {
      CorrectionSearch search;
      search.matches = [&](const ex& candidate) { return normal(implied - candidate).is_zero(); };
      search.solve_term = [&](const ex& with_z, const symbol& z) -> std::optional<ex> {
        const ex slope = with_z.diff(z);
        if (slope.is_zero() || !slope.diff(z).is_zero()) return std::nullopt;
        return normal((implied - with_z.subs(z == 0)) / slope);
      };
      search.symbol_candidates = symbol_candidates_;
      add_correction(r, search, c.definition, "");
      r.notes.push_back(c.id + " is judged where the printed " + join(group_.judged_in) + " use it");
    }
    return r;
  }

  // Independent of the symbolic verdict: put the printed A_k (and the implied
  // values of the others) into the judging formulas and evaluate at random
  // points with 50 digits.
  bool coefficient_numeric_verdict(const PrintedCoefficient& c) const {
    exmap values = implied_ ? *implied_ : exmap{};
    values[c.symbol] = c.definition;
    return std::ranges::all_of(judged_formulas(), [&](const PrintedFormula* f) {
      return !f->value.has(c.symbol) || numeric_matches(derived_of(*f), printed_of(*f, values));
    });
  }

  // ---- formulas -----------------------------------------------------------
  CheckResult check_formula(const PrintedFormula& f) const {
    const matrix d = derived_of(f);
    const matrix p = printed_of(f, printed_defs_);
    matrix diff(d.rows(), d.cols());
    bool all_zero = true;
    for (unsigned i = 0; i < d.rows(); ++i)
      for (unsigned j = 0; j < d.cols(); ++j) {
        diff(i, j) = entry_difference(d(i, j), p(i, j));
        all_zero = all_zero && ring_.is_zero(diff(i, j));
      }
    CheckResult r{f.id, group_.name, all_zero, f.text, matrix_text(d, [&](const ex& e) { return show(e); }), "", {}, true};
    r.difference = matrix_text(diff, [&](const ex& e) { return ring_.to_harmonic(e); });
    r.numeric_agrees = numeric_matches(d, p) == r.match;
    if (!r.match) explain(f, d, r);
    if (f.quantity == "C") judge_c_matrix(f, r);
    return r;
  }

  // The printed C as a matrix, not only as C q' (a C matrix is not unique): is it the
  // Christoffel form, and is H' - 2C skew-symmetric with it (the property passivity-based
  // control relies on)? Judged with the coefficients H, C, G imply, so that a misprinted
  // coefficient does not hide the answer.
  void judge_c_matrix(const PrintedFormula& f, CheckResult& r) const {
    const matrix printed = ex_to<matrix>(f.value.subs(implied_ ? *implied_ : printed_defs_));
    const matrix& H = mechanics_.H;
    const matrix& christoffel = mechanics_.C;
    const size_t n = H.rows();
    if (printed.rows() != n || printed.cols() != n) {
      r.notes.emplace_back("as a matrix: not n x n, so neither the Christoffel form nor judged for skew-symmetry");
      return;
    }
    std::string differs, breaks;
    for (unsigned i = 0; i < n; ++i) {
      for (unsigned j = 0; j < n; ++j) {
        const std::string at = "(" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")";
        if (!same(christoffel(i, j), printed(i, j))) differs += (differs.empty() ? "" : ", ") + at;
        if (j < i) continue;
        // (H' - 2C)_ij + (H' - 2C)_ji = H'_ij + H'_ji - 2 (C_ij + C_ji)
        const ex sum =
            ring_.reduce(kinematics_.time_derivative(H(i, j) + H(j, i)) - 2 * ring_.from_expression(printed(i, j) + printed(j, i)));
        if (!ring_.is_zero(sum)) breaks += (breaks.empty() ? "" : ", ") + at;
      }
    }
    const std::string coefficients = implied_ ? "with the coefficients H, C, G imply" : "with the printed coefficients";
    r.notes.push_back(
        "as a matrix (" + coefficients +
        "): " + (differs.empty() ? std::string("the Christoffel form") : "not the Christoffel form (entries " + differs + " differ)") +
        "; H' - 2C " + (breaks.empty() ? std::string("is skew-symmetric") : "is not skew-symmetric (entries " + breaks + ")"));
  }

  std::vector<std::string> used_coefficients(const PrintedFormula& f) const {
    std::vector<std::string> used;
    for (const PrintedCoefficient& c : group_.coefficients)
      if (f.value.has(c.symbol)) used.push_back(c.id);
    return used;
  }

  void explain(const PrintedFormula& f, const matrix& d, CheckResult& r) const {
    const std::vector<std::string> used = used_coefficients(f);
    if (!used.empty() && implied_ && matches(d, printed_of(f, *implied_))) {
      std::vector<std::string> wrong;
      for (const PrintedCoefficient& c : group_.coefficients) {
        if (f.value.has(c.symbol) && implied_->contains(c.symbol) && !normal(implied_->at(c.symbol) - c.definition).is_zero())
          wrong.push_back(c.id);
      }
      r.notes.push_back("the formula itself is right; it differs only through the printed " + join(wrong) +
                        ": with the coefficients its H, C, G imply the difference is 0");
      return;
    }
    if (!used.empty() && explain_by_renumbering(f, d, r)) return;
    // One edit of the formula as printed (coefficients written out).
    bool found = false;
    const matrix p = printed_of(f, printed_defs_);
    for (unsigned i = 0; i < d.rows(); ++i)
      for (unsigned j = 0; j < d.cols(); ++j) {
        if (same(d(i, j), p(i, j))) continue;
        const ex printed_entry = f.quantity == "C" ? p(i, j) : f.value(i, j).subs(printed_defs_);
        CorrectionSearch search = entry_search(d(i, j));
        const std::string where = d.rows() * d.cols() == 1 ? "" : "entry (" + std::to_string(i + 1) + "," + std::to_string(j + 1) + "): ";
        found = add_correction(r, search, printed_entry, where) || found;
      }
    if (!found) r.notes.emplace_back("no single edit of the printed formula explains the difference");
  }

  CorrectionSearch entry_search(const ex& derived) const {
    CorrectionSearch search;
    const ex derived_value = probe_.value_at(ring_.to_trig(derived), 0);
    // a numeric value at one probe point rules most candidates out cheaply
    search.matches = [this, derived, derived_value](const ex& candidate) {
      return probe_.close(probe_.value_at(candidate, 0), derived_value) && same(derived, candidate);
    };
    search.solve_term = [this, derived](const ex& with_z, const symbol& z) -> std::optional<ex> {
      const ex slope = ring_.from_expression(with_z.diff(z));
      if (slope.is_zero() || !with_z.diff(z).diff(z).is_zero()) return std::nullopt;
      const ex value = normal((derived - ring_.from_expression(with_z.subs(z == 0))) / slope);
      if (ring_.depends_on_angles(denom(value))) return std::nullopt;
      return ring_.to_trig(value);
    };
    search.missing_term = [this, derived](const ex& printed) -> std::optional<ex> {
      const ex missing = factor_over_functions(ring_.to_harmonic(entry_difference(derived, printed)));
      if (is_a<add>(missing)) return std::nullopt;
      return missing.subs(angle_to_coordinates());
    };
    search.symbol_candidates = symbol_candidates_;
    search.display = [this](const ex& e) { return ring_.in_angles(e); };
    return search;
  }

  exmap angle_to_coordinates() const {
    exmap m;
    for (const BaseAngle& a : ring_.angles()) m[a.angle] = a.in_coordinates;
    return m;
  }

  // A formula whose own coefficients are consistent but numbered differently
  // from the printed definitions (each of its A_k equals another printed A_j).
  bool explain_by_renumbering(const PrintedFormula& f, const matrix& d, CheckResult& r) const {
    const std::optional<exmap> own = implied_coefficients({&f});
    if (!own) return false;
    exmap renumbered;
    std::string mapping, misprinted;
    for (const PrintedCoefficient& c : group_.coefficients) {
      if (!f.value.has(c.symbol) || !own->contains(c.symbol)) continue;
      const ex value = own->at(c.symbol);
      if (normal(value - c.definition).is_zero()) {
        renumbered[c.symbol] = c.definition;
        continue;
      }
      const PrintedCoefficient* other = nullptr;
      for (const PrintedCoefficient& o : group_.coefficients) {
        const ex reference = implied_ && implied_->contains(o.symbol) ? implied_->at(o.symbol) : o.definition;
        if (normal(value - reference).is_zero()) other = &o;
      }
      if (!other) return false;
      renumbered[c.symbol] = other->symbol;
      if (other == &c) {
        misprinted += (misprinted.empty() ? "" : ", ") + c.id;
        continue;
      }
      mapping += (mapping.empty() ? "" : ", ") + c.id + " stands where " + other->id + " belongs";
    }
    if (mapping.empty()) return false;
    if (!implied_) return false;  // no implied values to renumber with
    exmap corrected;
    for (const auto& [from, to] : renumbered) corrected[from] = to.subs(*implied_);
    if (!matches(d, printed_of(f, corrected))) return false;
    r.notes.push_back("the coefficients are numbered differently from their definitions: " + mapping +
                      (misprinted.empty() ? "" : "; and the printed " + misprinted + " is wrong (see " + misprinted + ")") +
                      "; renumbered, with the coefficients H, C, G imply, the difference is 0");
    return true;
  }

  bool add_correction(CheckResult& r, const CorrectionSearch& search, const ex& printed, const std::string& where) const {
    const std::optional<Correction> c = search.run(printed);
    if (!c) return false;
    r.notes.push_back(where + c->description + "; corrected: " + to_text(ring_.to_harmonic(ring_.from_expression(c->corrected))) +
                      " (difference with the correction: 0)");
    return true;
  }

  static std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
    return out;
  }

  // ---- ZMP (20)-(22) ------------------------------------------------------
  // The same bodies with their COM coordinates, accelerations and angular
  // accelerations as independent symbols ("atoms"). Two ZMP formulas equal as
  // functions of the atoms are equal as functions of q; the converse needs the
  // full check in q, which decides the verdict.
  ModelKinematics atom_kinematics() const {
    ModelKinematics atoms = kinematics_;
    for (BodyKinematics& b : atoms.bodies) {
      b.position = {symbol("x_" + b.name), symbol("y_" + b.name)};
      b.acceleration = {symbol("x_" + b.name + "_ddot"), symbol("y_" + b.name + "_ddot")};
      b.omega_dot = b.rotates ? ex(symbol("w_" + b.name + "_dot")) : ex(0);
    }
    return atoms;
  }

  // The atoms' values at the probe point (each body's COM coordinates, accelerations and
  // angular acceleration, evaluated once): a per-body sum at the point is then a sum of
  // numbers, not the evaluation of its whole expansion in q.
  exmap atom_values(const ModelKinematics& atoms) const {
    exmap values;
    for (size_t i = 0; i < atoms.bodies.size(); ++i) {
      const BodyKinematics &a = atoms.bodies[i], &b = kinematics_.bodies[i];
      for (int c = 0; c < 2; ++c) {
        values[a.position[static_cast<size_t>(c)]] = probe_.value_at(ring_.to_trig(b.position[static_cast<size_t>(c)]), 0);
        values[a.acceleration[static_cast<size_t>(c)]] = probe_.value_at(ring_.to_trig(b.acceleration[static_cast<size_t>(c)]), 0);
      }
      if (a.rotates) values[a.omega_dot] = probe_.value_at(ring_.to_trig(b.omega_dot), 0);
    }
    return values;
  }

  // An expression in the atoms (and the parameters) at the probe point.
  ex atoms_at_point(const ex& e, const exmap& values) const { return probe_.value_at(e.subs(values, subs_options::no_pattern), 0); }

  // Values of the printed per-body sums over the bodies of `k`. with_weight
  // reads (21) as inertia force plus weight.
  exmap zmp_sums(const PrintedFormula& f, const ModelKinematics& k, bool with_weight) const {
    exmap sums;
    for (const BodySum& s : f.sums) {
      ex total = 0;
      for (const BodyKinematics& b : k.bodies) total += body_term(f, b, s.body_text, with_weight);
      sums[s.placeholder] = ring_.reduce(total);
    }
    return sums;
  }

  ex body_term(const PrintedFormula& f, const BodyKinematics& b, const std::string& text, bool with_weight) const {
    symtab t;
    t["x"] = b.position[0];
    t["y"] = b.position[1];
    t["x_ddot"] = b.acceleration[0];
    t["y_ddot"] = b.acceleration[1];
    t["w"] = b.rotates ? b.omega : ex(0);
    t["w_dot"] = b.rotates ? b.omega_dot : ex(0);
    t["m_i"] = b.mass;
    t["I_i"] = b.inertia;
    t["g"] = kinematics_.gravity;
    const symtab base = t;
    for (const auto& [name, definition] : f.per_body) {
      ex value = parse_expression(definition, base, {"printed formula " + f.id, "per_body." + name, 0});
      if (with_weight && name == "Fy") value += -b.mass * kinematics_.gravity;
      t[name] = value;
    }
    return parse_expression(text, t, {"printed formula " + f.id, "sum", 0});
  }

  // derived.numerator * printed.denominator - printed.numerator * derived.denominator
  ex zmp_cross(const ZmpExpression& derived, const ex& top, const exmap& sums) const {
    const ex nd = numer_denom(top);
    const ex n = ring_.reduce(nd.op(0).subs(sums)), d = ring_.reduce(nd.op(1).subs(sums));
    return ring_.reduce(derived.numerator * d - n * derived.denominator);
  }

  // Exact, in q. A non-zero cross difference after replacing every symbol but
  // the sines and cosines by exact rationals proves a mismatch cheaply; only a
  // zero there needs the full symbolic product.
  bool zmp_equal_in_q(const ZmpExpression& derived, const ex& top, const exmap& sums) const {
    const ex nd = numer_denom(top);
    const lst keep = ring_.ring_variables();
    const auto special = [&](const ex& e) { return ring_.reduce(NumericProbe::specialize(e, 0, keep)); };
    const ex n = special(nd.op(0).subs(sums)), d = special(nd.op(1).subs(sums));
    if (!ring_.reduce(special(derived.numerator) * d - n * special(derived.denominator)).is_zero()) return false;
    return zmp_cross(derived, top, sums).is_zero();
  }

  static std::string fraction_text(const ex& numerator, const ex& denominator) {
    return "(" + to_text(numerator) + ") / (" + to_text(denominator) + ")";
  }

  CheckResult check_zmp(const PrintedFormula& f) const {
    const ZmpExpression z = zmp_first_principles(kinematics_);
    const ModelKinematics atoms = atom_kinematics();
    const ZmpExpression z_atoms = zmp_first_principles(atoms);
    const ex top = f.value(0, 0);
    const exmap literal = zmp_sums(f, kinematics_, false);
    const exmap literal_atoms = zmp_sums(f, atoms, false);
    CheckResult r{f.id, group_.name, zmp_equal_in_q(z, top, literal), f.text, fraction_text(z_atoms.numerator, z_atoms.denominator), "",
                  {},   true};
    // Shown in the per-body quantities, where it is readable.
    // (fractions are formed in the placeholders, where normal() is cheap, then filled in)
    const ex nd = numer_denom(top);
    r.difference =
        r.match ? "0" : fraction_text(zmp_cross(z_atoms, top, literal_atoms), expand(z_atoms.denominator * nd.op(1).subs(literal_atoms)));
    r.numeric_agrees = probe_.equal(ring_.to_trig(z.numerator) * ring_.to_trig(nd.op(1).subs(literal)),
                                    ring_.to_trig(nd.op(0).subs(literal)) * ring_.to_trig(z.denominator)) == r.match;
    if (r.match) return r;
    const exmap at_point = atom_values(atoms);
    const ex zmp_at_point = atoms_at_point(z_atoms.numerator / z_atoms.denominator, at_point);
    r.notes.emplace_back(
        "derived from first principles: the point on the ground about which the moment of the "
        "gravity-plus-inertia forces vanishes; shown in the per-body COM coordinates x_i, y_i, their "
        "accelerations and the angular accelerations w_i_dot");
    for (bool with_weight : {false, true}) {
      const exmap sums = zmp_sums(f, kinematics_, with_weight);
      const exmap sums_atoms = zmp_sums(f, atoms, with_weight);
      const std::string reading =
          with_weight ? "reading (21) as the inertia force plus the weight, F_i = -m_i (r_gi'' + g j)" : "with (21) as printed";
      exmap sums_at_point;
      for (const auto& [placeholder, value] : sums_atoms) sums_at_point[placeholder] = atoms_at_point(value, at_point);
      // Equal in the atoms proves equality. Otherwise a numeric value at a probe
      // point rules most candidates out, and the exact check in q decides the rest.
      const auto matches = [&](const ex& candidate) {
        if (zmp_cross(z_atoms, candidate, sums_atoms).is_zero()) return true;
        if (!probe_.close(evalf(candidate.subs(sums_at_point)), zmp_at_point)) return false;
        return zmp_equal_in_q(z, candidate, sums);
      };
      if (with_weight && matches(top)) {
        r.notes.push_back(reading + ", (20) is right: (21) as printed omits the weight");
        return r;
      }
      CorrectionSearch search;
      search.matches = matches;
      if (const std::optional<Correction> c = search.run(top)) {
        std::string desc = c->description;
        for (const BodySum& s : f.sums) {
          const std::string name = s.placeholder.get_name();
          for (size_t at = desc.find(name); at != std::string::npos; at = desc.find(name))
            desc.replace(at, name.size(), "sum(" + s.body_text + ")");
        }
        r.notes.push_back(fmt::format("{}: {} (difference with the correction: 0)", reading, desc));
        if (with_weight)
          r.notes.emplace_back(
              "with (21) as printed the denominator sum(Fy) = -sum(m_i y_gi'') vanishes for a robot at rest: (21) omits the weight");
        return r;
      }
      r.notes.push_back(reading + ": no single edit of (20) explains the difference");
    }
    return r;
  }

  const PrintedGroup& group_;
  const TrigRing& ring_;
  const ModelKinematics& kinematics_;
  const Mechanics& mechanics_;
  lst state_;
  exmap printed_defs_;
  std::vector<std::pair<ex, ex>> symbol_candidates_;
  std::optional<exmap> implied_;
  NumericProbe probe_;
};

}  // namespace

std::vector<CheckResult> check_paper(const RobotDescription& robot, const PrintedPaper& paper) {
  std::vector<CheckResult> out;
  std::map<std::string, std::unique_ptr<DerivedModel>> derived;
  for (const PrintedGroup& g : paper.groups) {
    auto& model = derived[g.model];
    if (!model) model = std::make_unique<DerivedModel>(robot, g.model);
    const GroupCheck check(robot, g, *model);
    for (CheckResult& r : check.run()) out.push_back(std::move(r));
  }
  return out;
}

}  // namespace bipedgen
