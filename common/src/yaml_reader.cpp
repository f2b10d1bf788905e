#include "bipedgen/common/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "bipedgen/common/input_error.hpp"

namespace bipedgen {

std::string read_text_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", 0, "cannot open the " + what);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

namespace {

// Where each document of a YAML stream starts, the documents parsed but not built.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& /*mark*/, YAML::anchor_t /*anchor*/) override {}
  void OnAlias(const YAML::Mark& /*mark*/, YAML::anchor_t /*anchor*/) override {}
  void OnScalar(const YAML::Mark& /*mark*/, const std::string& /*tag*/, YAML::anchor_t /*anchor*/, const std::string& /*value*/) override {}
  void OnSequenceStart(const YAML::Mark& /*mark*/, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                       YAML::EmitterStyle::value /*style*/) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& /*mark*/, const std::string& /*tag*/, YAML::anchor_t /*anchor*/,
                  YAML::EmitterStyle::value /*style*/) override {}
  void OnMapEnd() override {}
};

// The 1-based line where a second document starts, 0 when there is none. Only two are read:
// yaml-cpp 0.7's LoadAll loops forever, allocating, on text its parser cannot advance over (","
// alone: yaml-cpp issue 1040), one empty "document" after another at the same place; a
// document that starts where the first did is no second one.
int second_document_line(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts documents;
  if (!parser.HandleNextDocument(documents) || !parser.HandleNextDocument(documents) || documents.starts.size() < 2) return 0;
  const YAML::Mark& second = documents.starts[1];
  return second.pos > documents.starts[0].pos ? second.line + 1 : 0;
}

// parent's key node `key`: where a null value ("key:" and nothing) is reported, as yaml-cpp marks
// a null at the token after it, often the next line's.
YAML::Node key_node(const YAML::Node& parent, const std::string& key) {
  for (const auto& kv : parent)
    if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.first;
  return parent;
}

}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::string& name) {
  try {
    YAML::Node root = YAML::Load(text);  // the first document: the rest, even malformed, it ignores
    if (const int line = second_document_line(text); line > 0)
      throw InputError(name, "", line, "a second YAML document ('---'): expected one");
    return root;
  } catch (const YAML::Exception& e) {
    throw InputError(name, "", e.mark.line >= 0 ? e.mark.line + 1 : 0, "malformed YAML: " + e.msg);
  }
}

InputError yaml_input_error(const std::string& name, const YAML::Exception& e) {
  return {name, "", e.mark.line >= 0 ? e.mark.line + 1 : 0, e.msg};
}

NumberReading read_number(const std::string& text) {
  const std::string quoted = "'" + text + "'";
  if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())) != 0)
    return {std::nullopt, "expected a number, got " + quoted};
  std::string word;  // YAML's infinities and nan (.inf, -.Inf, .NaN) and C's (inf, nan)
  for (const char c : text.substr(text[0] == '-' || text[0] == '+' ? 1 : 0))
    word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (word == ".inf" || word == ".nan" || word == "inf" || word == "infinity" || word == "nan") {
    return {std::nullopt, "expected a finite number, got " + quoted};
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  const bool whole = end == text.c_str() + text.size();
  if (!whole) return {std::nullopt, "expected a number, got " + quoted};
  if (std::isnan(v) || (std::isinf(v) && errno != ERANGE)) return {std::nullopt, "expected a finite number, got " + quoted};
  if (errno == ERANGE && std::isinf(v)) {
    return {std::nullopt, quoted + " is out of range: its magnitude exceeds the largest double (1.8e308)"};
  }
  if (errno == ERANGE || (v != 0 && std::fpclassify(v) == FP_SUBNORMAL)) {
    return {std::nullopt, quoted + " is out of range: a nonzero magnitude below the smallest normal double (2.2e-308)"};
  }
  return {v, ""};
}

int line_of(const YAML::Node& node) { return node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

void YamlReader::fail(const std::string& key, const YAML::Node& node, const std::string& problem) const {
  throw InputError(file_, key, line_of(node), problem);
}

std::string YamlReader::join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

YAML::Node YamlReader::required(const YAML::Node& parent, const std::string& key, const std::string& path) const {
  YAML::Node n = parent[key];
  if (!n) fail(join(path, key), parent, "missing required key");
  return n;
}

std::string YamlReader::scalar(const YAML::Node& parent, const std::string& key, const std::string& path) const {
  const YAML::Node n = required(parent, key, path);
  if (n.IsNull()) fail(join(path, key), key_node(parent, key), "has no value");
  if (!n.IsScalar()) fail(join(path, key), n, "expected a single value");
  return n.as<std::string>();
}

double YamlReader::number(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) fail(key, node, "expected a number");
  const NumberReading reading = read_number(node.as<std::string>());
  if (!reading.value) fail(key, node, reading.problem);
  return *reading.value;
}

double YamlReader::number(const YAML::Node& parent, const std::string& key, const std::string& path) const {
  const YAML::Node n = required(parent, key, path);
  if (n.IsNull()) fail(join(path, key), key_node(parent, key), "has no value (expected a number)");
  return number(n, join(path, key));
}

double YamlReader::positive(const YAML::Node& parent, const std::string& key, const std::string& path) const {
  const double v = number(parent, key, path);
  if (!(v > 0)) fail(join(path, key), parent[key], "must be positive");
  return v;
}

void YamlReader::unique_keys(const YAML::Node& mapping, const std::string& path) const {
  std::map<std::string, int> first_line;
  for (const auto& kv : mapping) {
    if (!kv.first.IsScalar()) fail(path, kv.first, "expected a name as key, got a sequence or a mapping");
    const auto key = kv.first.as<std::string>();
    const auto [first, inserted] = first_line.emplace(key, line_of(kv.first));
    if (!inserted) fail(join(path, key), kv.first, "duplicate key (first at line " + std::to_string(first->second) + ")");
  }
}

void YamlReader::only_keys(const YAML::Node& mapping, const std::set<std::string>& known, const std::string& path) const {
  unique_keys(mapping, path);
  for (const auto& kv : mapping) {
    const auto key = kv.first.as<std::string>();
    if (!known.contains(key)) fail(join(path, key), kv.first, "unknown key");
  }
}

}  // namespace bipedgen
