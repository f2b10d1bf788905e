#pragma once
// The paper's printed formulas (a data file of the project, typos kept),
// parsed against a robot description.
#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "bipedgen/robot_description.hpp"

namespace bipedgen {

struct PrintedCoefficient {
  std::string id;        // A1, B7, ...
  std::string text;      // as printed
  GiNaC::symbol symbol;  // the coefficient as an unknown in the formulas
  GiNaC::ex definition;  // the printed definition, parsed
};

// x_zmp formulas contain sum(...) over bodies: each becomes a placeholder.
struct BodySum {
  GiNaC::symbol placeholder;
  std::string body_text;  // the summand, in per-body symbols
};

struct PrintedFormula {
  std::string id;                                             // eq13, H, Cswing, eq20, ...
  std::string quantity;                                       // T, P, H, C, G or x_zmp
  std::string text;                                           // as printed (rows joined for matrices)
  GiNaC::matrix value;                                        // scalar: 1x1; vector: n x 1; matrix: n x n
  std::vector<BodySum> sums;                                  // x_zmp only
  std::vector<std::pair<std::string, std::string>> per_body;  // x_zmp only
};

struct PrintedGroup {
  std::string name;
  std::string model;
  std::vector<PrintedCoefficient> coefficients;
  std::vector<std::string> judged_in;  // formula ids that judge the coefficients
  std::vector<PrintedFormula> formulas;
  std::vector<std::string> unknown_symbols;  // printed names the model does not know
  GiNaC::symtab table;                       // paper name -> expression
};

struct PrintedPaper {
  std::string file;
  std::string source;
  std::vector<PrintedGroup> groups;
};

PrintedPaper load_printed_formulas(const std::string& path, const RobotDescription& robot);
// The same from the file's text (`name` is named in messages).
PrintedPaper parse_printed_formulas(const std::string& yaml_text, const std::string& name, const RobotDescription& robot);

}  // namespace bipedgen
