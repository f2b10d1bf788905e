#include "bipedgen/codegen/cpp_expression.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "bipedgen/codegen/constant_pool.hpp"
#include "bipedgen/expression_text.hpp"

namespace bipedgen::codegen {
using namespace GiNaC;

namespace {

std::vector<ex> operands_in_text_order(const ex& e) {
  std::vector<std::pair<std::string, ex>> keyed;
  for (const ex& op : e) keyed.emplace_back(to_text(op), op);
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<ex> out;
  out.reserve(keyed.size());
  for (auto& k : keyed) out.push_back(k.second);
  return out;
}

const std::string& symbol_text(const ex& e, const SymbolNames& names) {
  const std::string& name = ex_to<symbol>(e).get_name();
  const auto hit = names.find(name);
  if (hit == names.end()) throw std::invalid_argument("no C++ name for symbol '" + name + "'");
  return hit->second;
}

int integer_power(Dag& dag, int base, int n) {
  int result = base;
  for (int i = 1; i < n; ++i) result = dag.mul(result, base);
  return result;
}

}  // namespace

int to_dag(const ex& e, Dag& dag, const SymbolNames& names) {
  if (is_a<symbol>(e)) return dag.leaf(symbol_text(e, names));
  if (is_a<numeric>(e)) {
    const numeric n = ex_to<numeric>(e);
    const int magnitude = dag.leaf(numeric_literal(abs(n)));
    return n.is_negative() ? dag.neg(magnitude) : magnitude;
  }
  if (is_a<add>(e)) {
    int acc = -1;
    for (const ex& op : operands_in_text_order(e)) {
      const bool negative = to_text(op)[0] == '-';
      const int term = to_dag(negative ? ex(-op) : op, dag, names);
      if (acc < 0)
        acc = negative ? dag.neg(term) : term;
      else
        acc = negative ? dag.sub(acc, term) : dag.add(acc, term);
    }
    return acc;
  }
  if (is_a<mul>(e)) {
    int top = -1, bottom = -1;
    bool negative = false;
    for (const ex& f : operands_in_text_order(e)) {
      if (is_a<numeric>(f) && ex_to<numeric>(f).is_negative()) {
        negative = !negative;
        if (ex_to<numeric>(f) == -1) continue;
      }
      const bool inverse = is_a<power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_negative();
      const ex factor = inverse ? pow(f.op(0), -f.op(1)) : (is_a<numeric>(f) ? ex(abs(ex_to<numeric>(f))) : f);
      int& slot = inverse ? bottom : top;
      const int node = to_dag(factor, dag, names);
      slot = slot < 0 ? node : dag.mul(slot, node);
    }
    int value = top < 0 ? dag.leaf("S(1)") : top;
    if (bottom >= 0) value = dag.div(value, bottom);
    return negative ? dag.neg(value) : value;
  }
  if (is_a<power>(e)) {
    if (!is_a<numeric>(e.op(1)) || !ex_to<numeric>(e.op(1)).is_integer()) {
      throw std::invalid_argument("only integer powers are emitted: " + to_text(e));
    }
    const int n = ex_to<numeric>(e.op(1)).to_int();
    const int base = to_dag(e.op(0), dag, names);
    if (n > 0) return integer_power(dag, base, n);
    return dag.div(dag.leaf("S(1)"), integer_power(dag, base, -n));
  }
  if (is_ex_the_function(e, sin)) return dag.sin(to_dag(e.op(0), dag, names));
  if (is_ex_the_function(e, cos)) return dag.cos(to_dag(e.op(0), dag, names));
  throw std::invalid_argument("cannot emit '" + to_text(e) + "' as C++");
}

std::string to_plain_cpp(const ex& e, const SymbolNames& names, OpCount& ops) {
  if (is_a<symbol>(e)) return symbol_text(e, names);
  if (is_a<numeric>(e)) {
    const numeric n = ex_to<numeric>(e);
    return n.is_negative() ? "(-" + numeric_literal(abs(n)) + ")" : numeric_literal(n);
  }
  if (is_a<add>(e)) {
    std::string out;
    for (const ex& op : operands_in_text_order(e)) {
      if (!out.empty()) ++ops.add;
      out += (out.empty() ? "" : " + ") + to_plain_cpp(op, names, ops);
    }
    return "(" + out + ")";
  }
  if (is_a<mul>(e)) {
    std::string out;
    for (const ex& f : operands_in_text_order(e)) {
      if (!out.empty()) ++ops.mul;
      out += (out.empty() ? "" : " * ") + to_plain_cpp(f, names, ops);
    }
    return "(" + out + ")";
  }
  if (is_a<power>(e) && is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_integer()) {
    const int n = ex_to<numeric>(e.op(1)).to_int();
    const std::string base = to_plain_cpp(e.op(0), names, ops);
    std::string product = base;
    for (int i = 1; i < std::abs(n); ++i) {
      product += " * " + base;
      ++ops.mul;
    }
    if (n > 0) return "(" + product + ")";
    ++ops.div;
    return "(S(1) / (" + product + "))";
  }
  if (is_ex_the_function(e, sin) || is_ex_the_function(e, cos)) {
    ++ops.trig;
    return std::string(is_ex_the_function(e, sin) ? "sin(" : "cos(") + to_plain_cpp(e.op(0), names, ops) + ")";
  }
  throw std::invalid_argument("cannot emit '" + to_text(e) + "' as C++");
}

}  // namespace bipedgen::codegen
