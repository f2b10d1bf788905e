#pragma once
// What the runtime's YAML inputs (parameter and gait files) share: reading the
// file, the "file:line: key 'k'" prefix of every message, and strict numbers.
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace biped {

// "file:line: key 'k'" (the line when the node has one, the key when given).
std::string input_location(const std::string& file, const std::string& key, const YAML::Node& node);
// The whole text is one finite number, or nothing.
std::optional<double> finite_number(const std::string& text);

template <class Error>
std::string read_input_file(const std::string& path, const char* what) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open the " + what);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

template <class Error>
YAML::Node parse_input_yaml(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(name + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
}

}  // namespace biped
