#pragma once
// A hash-consed expression DAG for code generation. Every distinct
// subexpression exists once, so common-subexpression elimination across all
// outputs of a function is the DAG itself. Nodes are numbered in creation
// order, which the emitter controls, so the output is deterministic (GiNaC's
// own operand order is not).
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace bipedgen::codegen {

enum class Op { leaf, add, sub, mul, neg, div, sin, cos };

struct Node {
  Op op;
  int a = -1, b = -1;
  std::string text;  // leaf: C++ text (an input such as "q(1)", a constant "k.k3", a literal "S(2)")
};

struct OpCount {
  int add = 0, mul = 0, div = 0, trig = 0;
  [[nodiscard]] int total() const { return add + mul + div + trig; }
};

class Dag {
 public:
  int leaf(const std::string& text);
  int add(int a, int b);
  int sub(int a, int b);
  int mul(int a, int b);
  int neg(int a);
  int div(int a, int b);
  int sin(int a);
  int cos(int a);
  [[nodiscard]] const Node& node(int id) const { return nodes_.at(static_cast<size_t>(id)); }
  [[nodiscard]] size_t size() const { return nodes_.size(); }

 private:
  int intern(Op op, int a, int b, const std::string& text);
  std::vector<Node> nodes_;
  std::map<std::tuple<int, int, int, std::string>, int> index_;
};

struct Output {
  std::string target;  // C++ lvalue, e.g. "H(0, 1)"
  int node;
};

struct EmittedBody {
  std::vector<std::string> lines;  // statements, without indentation
  OpCount ops;
  std::vector<int> given_used;  // the given nodes the statements read, in first-use order
};

// Statements computing every output: nodes used more than once (and every
// sin/cos) become `const S tN = ...;`, the rest are written inline; the sines
// and cosines come first, so that no other temporary is live across their calls.
EmittedBody emit_body(const Dag& dag, const std::vector<Output>& outputs, const std::string& scalar);
// The same with some nodes given as text (e.g. a sine passed in as an argument): they are
// neither computed nor counted, nor is anything only they use.
EmittedBody emit_body(const Dag& dag, const std::vector<Output>& outputs, const std::string& scalar,
                      const std::map<int, std::string>& given);

}  // namespace bipedgen::codegen
