#include "bipedgen/compiled_expressions.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "bipedgen/common/input_error.hpp"
#include "bipedgen/expression_text.hpp"

namespace bipedgen {
using namespace GiNaC;

CompiledExpressions::CompiledExpressions(const std::vector<ex>& outputs, const std::vector<symbol>& inputs) {
  for (size_t i = 0; i < inputs.size(); ++i) input_slot_.emplace(inputs[i], static_cast<int>(i));
  for (const ex& e : outputs) outputs_.push_back(compile(e));
  values_.resize(steps_.size());
  results_.resize(outputs_.size());
}

namespace {
// splitmix64's finaliser over the running key: a structural key independent of addresses.
std::uint64_t mix(std::uint64_t key, std::uint64_t value) {
  std::uint64_t z = key ^ (value + 0x9E3779B97F4A7C15ULL + (key << 6) + (key >> 2));
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }
}  // namespace

int CompiledExpressions::push(const Step& s, const ex& e, std::uint64_t key) {
  steps_.push_back(s);
  keys_.push_back(mix(key, static_cast<std::uint64_t>(s.op)));
  const int id = static_cast<int>(steps_.size()) - 1;
  step_of_.emplace(e, id);
  return id;
}

int CompiledExpressions::compile(const ex& e) {
  if (auto hit = step_of_.find(e); hit != step_of_.end()) return hit->second;
  if (is_a<symbol>(e)) {
    const auto slot = input_slot_.find(e);
    if (slot == input_slot_.end()) throw InternalError("compiled expressions: '" + to_text(e) + "' is not an input");
    return push({Op::input, slot->second, 0, 0}, e, static_cast<std::uint64_t>(slot->second));
  }
  if (is_a<numeric>(e) || is_a<constant>(e)) {
    const ex v = evalf(e);
    if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) throw InternalError("compiled expressions: not a real number: " + to_text(e));
    const double value = ex_to<numeric>(v).to_double();
    return push({Op::constant, 0, 0, value}, e, bits(value));
  }
  if (is_a<add>(e) || is_a<mul>(e)) {
    std::vector<int> operands;
    for (const ex& term : e) operands.push_back(compile(term));
    const auto key_of = [&](int step) { return keys_[static_cast<size_t>(step)]; };
    std::ranges::sort(operands, {}, key_of);  // the summation order: the same on every run
    std::uint64_t key = operands.size();
    for (int step : operands) key = mix(key, key_of(step));
    const int first = static_cast<int>(operands_.size());
    operands_.insert(operands_.end(), operands.begin(), operands.end());
    return push({is_a<add>(e) ? Op::add : Op::mul, first, static_cast<int>(operands.size()), 0}, e, key);
  }
  if (is_a<power>(e) && is_a<numeric>(e.op(1))) {
    const auto& exponent = ex_to<numeric>(e.op(1));
    const int base = compile(e.op(0));
    const std::uint64_t base_key = keys_[static_cast<size_t>(base)];
    if (exponent.is_integer() && abs(exponent) <= 64) {
      return push({Op::integer_power, base, exponent.to_int(), 0}, e, mix(base_key, static_cast<std::uint64_t>(exponent.to_int())));
    }
    if (!exponent.is_real()) throw InternalError("compiled expressions: a complex exponent in " + to_text(e));
    return push({Op::power, base, 0, exponent.to_double()}, e, mix(base_key, bits(exponent.to_double())));
  }
  if (is_ex_the_function(e, sin) || is_ex_the_function(e, cos)) {
    const int argument = compile(e.op(0));
    return push({is_ex_the_function(e, sin) ? Op::sin : Op::cos, argument, 0, 0}, e, keys_[static_cast<size_t>(argument)]);
  }
  throw InternalError("compiled expressions: cannot evaluate " + to_text(e));
}

namespace {
double integer_power(double x, int n) {
  double result = 1, factor = n < 0 ? 1 / x : x;
  for (auto k = static_cast<unsigned>(n < 0 ? -n : n); k != 0; k >>= 1) {
    if ((k & 1U) != 0) result *= factor;
    factor *= factor;
  }
  return result;
}
}  // namespace

const std::vector<double>& CompiledExpressions::operator()(const std::vector<double>& inputs) const {
  if (inputs.size() != input_slot_.size()) throw InternalError("compiled expressions: wrong number of inputs");
  for (size_t i = 0; i < steps_.size(); ++i) {
    const Step& s = steps_[i];
    double& v = values_[i];
    switch (s.op) {
      case Op::input:
        v = inputs[static_cast<size_t>(s.a)];
        break;
      case Op::constant:
        v = s.value;
        break;
      case Op::add:
        v = 0;
        for (int k = s.a; k < s.a + s.b; ++k) v += values_[static_cast<size_t>(operands_[static_cast<size_t>(k)])];
        break;
      case Op::mul:
        v = 1;
        for (int k = s.a; k < s.a + s.b; ++k) v *= values_[static_cast<size_t>(operands_[static_cast<size_t>(k)])];
        break;
      case Op::integer_power:
        v = integer_power(values_[static_cast<size_t>(s.a)], s.b);
        break;
      case Op::power:
        v = std::pow(values_[static_cast<size_t>(s.a)], s.value);
        break;
      case Op::sin:
        v = std::sin(values_[static_cast<size_t>(s.a)]);
        break;
      case Op::cos:
        v = std::cos(values_[static_cast<size_t>(s.a)]);
        break;
    }
  }
  for (size_t i = 0; i < outputs_.size(); ++i) results_[i] = values_[static_cast<size_t>(outputs_[i])];
  return results_;
}

}  // namespace bipedgen
