#include "bipedgen/codegen/constant_pool.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "bipedgen/expression_text.hpp"

namespace bipedgen::codegen {
using namespace GiNaC;

std::string numeric_literal(const numeric& n) {
  if (!n.is_rational()) throw std::invalid_argument("only rational literals are emitted");
  const auto integer = [](const numeric& v) {
    std::ostringstream out;
    out << v;
    return "S(" + out.str() + ")";
  };
  if (n.is_integer()) return integer(n);
  return "(" + integer(n.numer()) + " / " + integer(n.denom()) + ")";
}

Signed ConstantPool::intern(const ex& parameter_expression, Dag& dag) {
  auto known = interned_.find(parameter_expression);
  if (known == interned_.end()) known = interned_.emplace(parameter_expression, interned(parameter_expression)).first;
  const Interned& i = known->second;
  return {i.sign, i.leaf.empty() ? -1 : dag.leaf(i.leaf)};
}

ConstantPool::Interned ConstantPool::interned(const ex& parameter_expression) {
  ex e = expand(parameter_expression);
  if (is_a<numeric>(e)) {
    const numeric n = ex_to<numeric>(e);
    const int sign = n.is_negative() ? -1 : 1;
    const numeric magnitude = abs(n);
    if (magnitude == 1) return {sign, ""};
    return {sign, numeric_literal(magnitude)};
  }
  std::string text = to_text(e);
  int sign = 1;
  if (!text.empty() && text[0] == '-') {  // keep constants with a positive leading term
    e = expand(-e);
    text = to_text(e);
    sign = -1;
  }
  auto hit = by_text_.find(text);
  if (hit == by_text_.end()) {
    hit = by_text_.emplace(text, constants_.size()).first;
    constants_.push_back({"k" + std::to_string(constants_.size()), e});
  }
  return {sign, "k." + constants_[hit->second].name};
}

int ConstantPool::negated(const std::string& leaf, Dag& dag) {
  // constant i is named "k<i>", its leaf "k.k<i>": found by its number, not by a search
  const std::string prefix = "k.k";
  if (leaf.rfind(prefix, 0) != 0 || leaf.size() == prefix.size()) return -1;
  if (!std::all_of(leaf.begin() + static_cast<std::ptrdiff_t>(prefix.size()), leaf.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
    return -1;
  const size_t index = std::stoul(leaf.substr(prefix.size()));
  if (index >= constants_.size()) return -1;
  const auto named = constants_.begin() + static_cast<std::ptrdiff_t>(index);
  const ex e = expand(-named->value);
  const std::string text = to_text(e);  // leads with '-' where intern() keeps none: no clash
  auto hit = by_text_.find(text);
  if (hit == by_text_.end()) {
    hit = by_text_.emplace(text, constants_.size()).first;
    constants_.push_back({"k" + std::to_string(constants_.size()), e});
  }
  return dag.leaf("k." + constants_[hit->second].name);
}

}  // namespace bipedgen::codegen
