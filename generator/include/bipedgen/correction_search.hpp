#pragma once
// Looks for one edit of a printed formula that makes it agree with the
// derivation: a misprinted symbol, one term with the wrong sign, one term too
// many, one term replaced by a simpler one, or one term missing. Every
// candidate is accepted only when the judge says the edited formula matches.
#include <ginac/ginac.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace bipedgen {

struct Correction {
  std::string description;  // e.g. "term I1 should be I1*R^(-2)"
  GiNaC::ex corrected;      // the printed formula with the edit applied
};

struct CorrectionSearch {
  // Does a candidate (in the printed formula's own symbols) match the derivation?
  std::function<bool(const GiNaC::ex&)> matches;
  // Optional: the value a term must take for the formula to match, given the
  // formula with that term replaced by `z`; empty when no single term works.
  std::function<std::optional<GiNaC::ex>(const GiNaC::ex& with_z, const GiNaC::symbol& z)> solve_term;
  // Optional: the whole difference derived - printed, as one readable term
  // when it is one (for "a term is missing").
  std::function<std::optional<GiNaC::ex>(const GiNaC::ex& printed)> missing_term;
  // Optional: how expressions are shown in descriptions (e.g. d1L -> R*th1L).
  std::function<GiNaC::ex(const GiNaC::ex&)> display;
  // Printed names the model does not know, with the model symbols they may stand for.
  std::vector<std::pair<GiNaC::ex, GiNaC::ex>> symbol_candidates;

  [[nodiscard]] std::optional<Correction> run(const GiNaC::ex& printed) const;

 private:
  [[nodiscard]] std::string shown(const GiNaC::ex& e) const;
  [[nodiscard]] std::string in_context(const GiNaC::ex& printed, const std::vector<size_t>& path, const GiNaC::ex& replacement) const;
  [[nodiscard]] std::optional<Correction> symbol_fix(const GiNaC::ex& printed) const;
  [[nodiscard]] std::optional<Correction> term_edit(const GiNaC::ex& printed) const;
};

// Paths to every operand of every sum in e, depth first, in operand order.
std::vector<std::vector<size_t>> term_paths(const GiNaC::ex& e);
GiNaC::ex term_at(const GiNaC::ex& e, const std::vector<size_t>& path);
GiNaC::ex replace_at(const GiNaC::ex& e, const std::vector<size_t>& path, const GiNaC::ex& with);
size_t term_count(const GiNaC::ex& e);
// GiNaC's factor() works on polynomials only: factor with every function
// call (sin, cos) standing in as a symbol.
GiNaC::ex factor_over_functions(const GiNaC::ex& e);

}  // namespace bipedgen
