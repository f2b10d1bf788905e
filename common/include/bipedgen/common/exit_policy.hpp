#pragma once
// One exit-code policy for both command lines (bipedgen and biped):
//   0 success
//   2 bad input: a file, key or option (InputError, or a command-line usage
//     error); the message on stderr names it
//   3 internal inconsistency (InternalError): a bug, please report it
//   1 anything else (e.g. a file that cannot be written)
#include <CLI/CLI.hpp>

#include <exception>
#include <functional>
#include <string>

namespace bipedgen {

enum ExitCode : int { kExitSuccess = 0, kExitFailure = 1, kExitBadInput = 2, kExitInternal = 3 };

[[nodiscard]] int exit_code_of(const std::exception& e);

// Parses the command line and runs `command`: a usage error exits 2 with
// CLI11's message, an exception is reported on stderr as "<program>: ..." and
// exits by exit_code_of; --help exits 0.
[[nodiscard]] int run_command_line(CLI::App& app, int argc, char** argv, const std::function<int()>& command);

// What main returns: `body` run so that no exception leaves main (that would be std::terminate,
// an abort without a message). run_command_line reports the command's own failures; this catches
// what is thrown while the command line is still being set up, reported the same way.
[[nodiscard]] int guard_main(const char* program, const std::function<int()>& body) noexcept;

}  // namespace bipedgen
