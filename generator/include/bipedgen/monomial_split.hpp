#pragma once
// Splits an expanded polynomial into monomials in chosen variables and their
// coefficients: sum_m coefficient_m * monomial_m. Used to match coefficients
// (implied A_k) and to convert ring polynomials monomial by monomial.
#include <ginac/ginac.h>

#include <map>

namespace bipedgen {

using MonomialMap = std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less>;

// `variables`: a factor belongs to the monomial when it contains any of them.
MonomialMap split_monomials(const GiNaC::ex& e, const GiNaC::lst& variables);

}  // namespace bipedgen
