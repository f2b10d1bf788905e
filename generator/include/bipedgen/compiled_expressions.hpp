#pragma once
// Fast double evaluation of GiNaC expressions, for checks that evaluate the
// same formulas thousands of times (a simulation): the expressions are
// compiled once into a flat program over numbered inputs, every distinct
// subexpression computed once per evaluation. Handles what the mechanics
// contains after TrigRing::to_trig: sums, products, powers, sin and cos of
// symbols and rationals; anything else is an InternalError. GiNaC's operand
// order changes from run to run (its hashes depend on addresses), so the
// operands of a sum or product are put in an order of their own (a structural
// key), and the doubles come out the same, bit for bit, on every run.
#include <ginac/ginac.h>

#include <cstdint>
#include <map>
#include <vector>

namespace bipedgen {

class CompiledExpressions {
 public:
  // `outputs` in the symbols `inputs` only.
  CompiledExpressions(const std::vector<GiNaC::ex>& outputs, const std::vector<GiNaC::symbol>& inputs);

  // The outputs at the input values (in the constructor's order of inputs and outputs).
  // Not thread-safe: the result and the scratch space are the object's.
  const std::vector<double>& operator()(const std::vector<double>& inputs) const;

 private:
  enum class Op { input, constant, add, mul, integer_power, power, sin, cos };
  struct Step {
    Op op = Op::constant;
    int a = 0, b = 0;  // input: slot a; add/mul: operands_[a, a + b); power/sin/cos: step a (power: exponent b)
    double value = 0;  // constant: the value; power: the exponent
  };
  int compile(const GiNaC::ex& e);
  int push(const Step& s, const GiNaC::ex& e, std::uint64_t key);

  std::map<GiNaC::ex, int, GiNaC::ex_is_less> input_slot_;
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> step_of_;
  std::vector<Step> steps_;
  std::vector<std::uint64_t> keys_;  // per step: from its operation and operands' keys, not from GiNaC
  std::vector<int> operands_;
  std::vector<int> outputs_;
  mutable std::vector<double> values_;
  mutable std::vector<double> results_;
};

}  // namespace bipedgen
