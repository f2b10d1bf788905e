#include "bipedgen/common/exit_policy.hpp"

#include <iostream>

#include "bipedgen/common/input_error.hpp"

namespace bipedgen {

int exit_code_of(const std::exception& e) {
  if (dynamic_cast<const InputError*>(&e) != nullptr) return kExitBadInput;
  if (dynamic_cast<const InternalError*>(&e) != nullptr) return kExitInternal;
  return kExitFailure;
}

namespace {
int report(const std::string& program, const std::exception& e) {
  const int code = exit_code_of(e);
  const char* kind = code == kExitBadInput ? "" : code == kExitInternal ? "internal error: " : "error: ";
  std::cerr << program << ": " << kind << e.what() << "\n";
  return code;
}
}  // namespace

int run_command_line(CLI::App& app, int argc, char** argv, const std::function<int()>& command) {
  const std::string program = app.get_name();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitSuccess : kExitBadInput;  // --help and --version are "errors" with code 0
  }
  try {
    return command();
  } catch (const std::exception& e) {
    return report(program, e);
  }
}

int guard_main(const char* program, const std::function<int()>& body) noexcept {
  try {
    try {
      return body();
    } catch (const std::exception& e) {
      return report(program, e);
    }
  } catch (...) {  // not a std::exception, or the report itself failed
    return kExitFailure;
  }
}

}  // namespace bipedgen
