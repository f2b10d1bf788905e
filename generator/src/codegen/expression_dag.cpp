#include "bipedgen/codegen/expression_dag.hpp"

#include <algorithm>

#include <functional>
#include <stdexcept>
#include <utility>

namespace bipedgen::codegen {

int Dag::intern(Op op, int a, int b, const std::string& text) {
  const auto key = std::make_tuple(static_cast<int>(op), a, b, text);
  if (auto hit = index_.find(key); hit != index_.end()) return hit->second;
  nodes_.push_back({op, a, b, text});
  const int id = static_cast<int>(nodes_.size()) - 1;
  index_.emplace(key, id);
  return id;
}

int Dag::leaf(const std::string& text) { return intern(Op::leaf, -1, -1, text); }
// commutative: order the operands so that a*b and b*a are one node
int Dag::add(int a, int b) { return a < b ? intern(Op::add, a, b, "") : intern(Op::add, b, a, ""); }
int Dag::mul(int a, int b) { return a < b ? intern(Op::mul, a, b, "") : intern(Op::mul, b, a, ""); }
int Dag::sub(int a, int b) { return intern(Op::sub, a, b, ""); }
int Dag::neg(int a) { return intern(Op::neg, a, -1, ""); }
int Dag::div(int a, int b) { return intern(Op::div, a, b, ""); }
int Dag::sin(int a) { return intern(Op::sin, a, -1, ""); }
int Dag::cos(int a) { return intern(Op::cos, a, -1, ""); }

namespace {

int precedence(Op op) {
  switch (op) {
    case Op::add:
    case Op::sub:
      return 1;
    case Op::mul:
    case Op::div:
      return 2;
    case Op::neg:
      return 3;
    default:
      return 4;
  }
}

class BodyWriter {
 public:
  BodyWriter(const Dag& dag, std::string scalar, const std::map<int, std::string>& given)
      : dag_(dag), scalar_(std::move(scalar)), uses_(dag.size(), 0), name_(dag.size()) {
    for (const auto& [id, text] : given) {
      name_[static_cast<size_t>(id)] = text;
      given_.push_back(id);
    }
  }

  EmittedBody write(const std::vector<Output>& outputs) {
    std::vector<bool> seen(dag_.size(), false);
    for (const Output& o : outputs) count(o.node, seen);
    // every sine and cosine first, so that nothing computed is live across their calls
    std::vector<bool> visited(dag_.size(), false);
    for (const Output& o : outputs) hoist_trig(o.node, visited);
    for (const Output& o : outputs) materialize(o.node);
    for (const Output& o : outputs) body_.lines.push_back(o.target + " = " + text(o.node, 0) + ";");
    return body_;
  }

 private:
  [[nodiscard]] bool is_given(int id) const { return std::find(given_.begin(), given_.end(), id) != given_.end(); }

  void count(int id, std::vector<bool>& seen) {
    ++uses_[static_cast<size_t>(id)];
    if (seen[static_cast<size_t>(id)]) return;
    seen[static_cast<size_t>(id)] = true;
    if (is_given(id)) {  // an argument: no work, and nothing below it
      body_.given_used.push_back(id);
      return;
    }
    const Node& n = dag_.node(id);
    switch (n.op) {
      case Op::leaf:
        break;
      case Op::add:
      case Op::sub:
        ++body_.ops.add;
        break;
      case Op::mul:
        ++body_.ops.mul;
        break;
      case Op::neg:
        ++body_.ops.add;
        break;
      case Op::div:
        ++body_.ops.div;
        break;
      case Op::sin:
      case Op::cos:
        ++body_.ops.trig;
        break;
    }
    if (n.a >= 0) count(n.a, seen);
    if (n.b >= 0) count(n.b, seen);
  }

  [[nodiscard]] bool shared(int id) const {
    const Node& n = dag_.node(id);
    if (n.op == Op::leaf) return false;
    return uses_[static_cast<size_t>(id)] > 1 || n.op == Op::sin || n.op == Op::cos;
  }

  void hoist_trig(int id, std::vector<bool>& visited) {
    if (visited[static_cast<size_t>(id)]) return;
    visited[static_cast<size_t>(id)] = true;
    if (is_given(id)) return;
    const Node& n = dag_.node(id);
    if (n.op == Op::sin || n.op == Op::cos) {
      materialize(id);
      return;
    }
    if (n.a >= 0) hoist_trig(n.a, visited);
    if (n.b >= 0) hoist_trig(n.b, visited);
  }

  // temporaries first, children before parents (post-order)
  void materialize(int id) {
    const Node& n = dag_.node(id);
    if (!name_[static_cast<size_t>(id)].empty()) return;
    if (n.a >= 0) materialize(n.a);
    if (n.b >= 0) materialize(n.b);
    if (shared(id)) {
      const std::string name = "t" + std::to_string(temporaries_++);
      body_.lines.push_back("const " + scalar_ + " " + name + " = " + text(id, 0, true) + ";");
      name_[static_cast<size_t>(id)] = name;
    } else if (n.op == Op::leaf) {
      name_[static_cast<size_t>(id)] = n.text;
    }
  }

  [[nodiscard]] std::string text(int id, int context, bool define = false) const {
    const Node& n = dag_.node(id);
    if (!define && !name_[static_cast<size_t>(id)].empty()) return name_[static_cast<size_t>(id)];
    const int p = precedence(n.op);
    std::string s;
    switch (n.op) {
      case Op::leaf:
        return n.text;
      case Op::add:
        s = text(n.a, 1) + " + " + text(n.b, 1);
        break;
      case Op::sub:
        s = text(n.a, 1) + " - " + text(n.b, 2);
        break;
      case Op::mul:
        s = text(n.a, 2) + " * " + text(n.b, 2);
        break;
      case Op::div:
        s = text(n.a, 2) + " / " + text(n.b, 3);
        break;
      case Op::neg:
        s = "-" + text(n.a, 3);
        break;
      case Op::sin:
        return "sin(" + text(n.a, 0) + ")";
      case Op::cos:
        return "cos(" + text(n.a, 0) + ")";
    }
    return p < context ? "(" + s + ")" : s;
  }

  const Dag& dag_;
  std::string scalar_;
  std::vector<int> uses_;
  std::vector<std::string> name_;
  EmittedBody body_;
  int temporaries_ = 0;
  std::vector<int> given_;
};

}  // namespace

EmittedBody emit_body(const Dag& dag, const std::vector<Output>& outputs, const std::string& scalar) {
  return BodyWriter(dag, scalar, {}).write(outputs);
}

EmittedBody emit_body(const Dag& dag, const std::vector<Output>& outputs, const std::string& scalar,
                      const std::map<int, std::string>& given) {
  return BodyWriter(dag, scalar, given).write(outputs);
}

}  // namespace bipedgen::codegen
