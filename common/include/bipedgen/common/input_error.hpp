#pragma once
// The two kinds of failure the command lines tell apart (exit_policy.hpp):
//   InputError    the input is wrong and the user can fix it: a file, a key,
//                 an option, or a request the robot cannot meet. The message
//                 names what: "file:line: key 'k': problem".
//   InternalError the program contradicts itself (two routes disagree, a
//                 model lacks what the code was built for): a bug to report.
#include <stdexcept>
#include <string>

namespace bipedgen {

class InputError : public std::runtime_error {
 public:
  // line 0: unknown; key "": the whole file.
  InputError(const std::string& file, const std::string& key, int line, const std::string& problem);
  // A message that already names its input (an option, a gait the robot cannot walk).
  explicit InputError(const std::string& message);
};

// "file:line: key 'k'", the prefix of every InputError about a file.
std::string input_location(const std::string& file, const std::string& key, int line);

class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace bipedgen
