#include "bipedgen/expression_parser.hpp"

#include "bipedgen/common/input_error.hpp"
#include "bipedgen/zero_divisor_guard.hpp"

namespace bipedgen {

namespace {
GiNaC::ex run_parser(GiNaC::parser& reader, const GiNaC::symtab& table, const std::string& text, const ExpressionSource& where) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(where.file, where.key, where.line, "empty expression");
  }
  if (const auto problem = find_zero_divisor(text, table)) {
    throw InputError(where.file, where.key, where.line, "cannot parse expression '" + text + "': " + *problem);
  }
  try {
    return reader(text);
  } catch (const std::exception& e) {
    throw InputError(where.file, where.key, where.line, "cannot parse expression '" + text + "': " + e.what());
  }
}
}  // namespace

GiNaC::ex parse_expression(const std::string& text, const GiNaC::symtab& table, const ExpressionSource& where) {
  GiNaC::parser reader(table, /*strict=*/true);
  return run_parser(reader, table, text, where);
}

GiNaC::ex parse_expression_lenient(const std::string& text, GiNaC::symtab& table, const ExpressionSource& where,
                                   std::vector<std::string>& unknown) {
  GiNaC::parser reader(table, /*strict=*/false);
  GiNaC::ex e = run_parser(reader, table, text, where);
  for (const auto& [name, value] : reader.get_syms()) {
    if (!table.contains(name)) {
      unknown.push_back(name);
      table.emplace(name, value);
    }
  }
  return e;
}

}  // namespace bipedgen
