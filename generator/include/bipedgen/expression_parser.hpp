#pragma once
// Parses one scalar expression with GiNaC's parser against a symbol table.
#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace bipedgen {

struct ExpressionSource {
  std::string file;
  std::string key;
  int line = 0;
};

// strict: an unknown name is an InputError. Non-strict parsing (used for the
// paper's printed formulas, which contain symbols the model does not know)
// creates new symbols, adds them to `table` (so a name means one symbol across
// formulas) and reports their names through `unknown`.
GiNaC::ex parse_expression(const std::string& text, const GiNaC::symtab& table, const ExpressionSource& where);
GiNaC::ex parse_expression_lenient(const std::string& text, GiNaC::symtab& table, const ExpressionSource& where,
                                   std::vector<std::string>& unknown);

}  // namespace bipedgen
