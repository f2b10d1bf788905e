#pragma once
// Reading a YAML input file strictly: every problem is an InputError naming
// the file, the key path (e.g. "bodies.torso.mass") and the line. The model
// file, the printed formulas, the parameter file and the gait file all read
// through this.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>

#include "bipedgen/common/input_error.hpp"

namespace bipedgen {

// The whole text of a file; InputError "cannot open the <what>".
std::string read_text_file(const std::string& path, const std::string& what);
// YAML text parsed, one document; InputError "malformed YAML: ..." at its line, or at a second document's.
YAML::Node parse_yaml(const std::string& text, const std::string& name);
// The whole text read as one normal, finite double; or what it is instead (a word, a
// number too large for a double, a denormal or one that underflows to zero, inf, nan).
struct NumberReading {
  std::optional<double> value;
  std::string problem;  // when there is no value: "expected a number, got 'x'", "'1e400' is out of range: ..."
};
NumberReading read_number(const std::string& text);
// 1-based line of a node, 0 when it has none (an absent node).
int line_of(const YAML::Node& node);

// A yaml-cpp error as bad input in `name`, at its line.
InputError yaml_input_error(const std::string& name, const YAML::Exception& e);
// The text parsed and read by read(root). A yaml-cpp error that escapes read (a key or a value
// of the wrong node type, e.g. a sequence where a name belongs) is bad input at its line too.
template <class Read>
auto read_yaml(const std::string& text, const std::string& name, Read&& read) {
  const YAML::Node root = parse_yaml(text, name);
  try {
    return read(root);
  } catch (const YAML::Exception& e) {
    throw yaml_input_error(name, e);
  }
}

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}
  [[nodiscard]] const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& key, const YAML::Node& node, const std::string& problem) const;
  // "a.b" from path "a" and key "b" (just "b" at the top).
  static std::string join(const std::string& path, const std::string& key);

  // parent[key], or "missing required key" naming path.key at the parent's line.
  [[nodiscard]] YAML::Node required(const YAML::Node& parent, const std::string& key, const std::string& path = "") const;
  // parent[key] as one scalar value (a null one, "key:" alone, "has no value" at the key's line).
  [[nodiscard]] std::string scalar(const YAML::Node& parent, const std::string& key, const std::string& path = "") const;
  // A node that must be one finite number (key names it in messages).
  [[nodiscard]] double number(const YAML::Node& node, const std::string& key) const;
  // parent[key] as a finite number (a null one as scalar()'s); positive() also > 0.
  [[nodiscard]] double number(const YAML::Node& parent, const std::string& key, const std::string& path) const;
  [[nodiscard]] double positive(const YAML::Node& parent, const std::string& key, const std::string& path = "") const;
  // Every key of the mapping a name, given once (yaml-cpp keeps both of a repeated key, and
  // parent[key] reads the first: the second would be ignored silently).
  void unique_keys(const YAML::Node& mapping, const std::string& path = "") const;
  // unique_keys, and every key one of known, else "unknown key".
  void only_keys(const YAML::Node& mapping, const std::set<std::string>& known, const std::string& path = "") const;

 private:
  std::string file_;
};

}  // namespace bipedgen
