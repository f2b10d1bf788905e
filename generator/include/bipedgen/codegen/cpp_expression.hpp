#pragma once
// GiNaC expressions as C++: into the DAG (with sharing, for the optimised
// code and the constants) or as plain text (no sharing at all: the "plain"
// mode the benchmarks compare against). Operands are taken in text order, so
// the output does not depend on GiNaC's internal ordering.
#include <ginac/ginac.h>

#include <map>
#include <string>

#include "bipedgen/codegen/expression_dag.hpp"

namespace bipedgen::codegen {

// symbol name -> C++ text (e.g. "m1" -> "p.m1", "d1L" -> "q(0)")
using SymbolNames = std::map<std::string, std::string>;

int to_dag(const GiNaC::ex& e, Dag& dag, const SymbolNames& names);
std::string to_plain_cpp(const GiNaC::ex& e, const SymbolNames& names, OpCount& ops);

}  // namespace bipedgen::codegen
