// The command line's vector arguments (--q, --qd, --qdd: comma-separated, CLI11) into
// `biped eval`'s evaluation, on the bundled robot. The input is the three
// option values separated by newlines, and the model name first.
#include <CLI/CLI.hpp>

#include <sstream>

#include "biped/cli/eval_command.hpp"
#include "biped/io/parameter_file.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const biped::ParameterSet robot = biped::load_parameters(BIPEDGEN_ROBOT_FILE);
  return fuzz::accept_or_reject(data, size, [](const std::string& text) {
    std::istringstream lines(text);
    std::vector<std::string> args = {"biped", "--model", "", "--q", "", "--qd", "", "--qdd", ""};
    for (size_t i = 2; i < args.size(); i += 2) std::getline(lines, args[i]);
    CLI::App app{"eval", "biped"};
    biped::EvalRequest request;
    std::vector<double> qdd;
    app.add_option("--model", request.model);
    app.add_option("--q", request.q)->delimiter(',');
    app.add_option("--qd", request.qd)->delimiter(',');
    app.add_option("--qdd", qdd)->delimiter(',');
    std::vector<char*> argv;
    argv.reserve(args.size());
    for (std::string& a : args) argv.push_back(a.data());
    try {
      app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {  // a usage error: exit 2 in the real command line, as bad input
      throw bipedgen::InputError(std::string("usage: ") + e.what());
    }
    request.parameters = robot;
    if (!qdd.empty()) request.qdd = qdd;
    (void)biped::evaluate(request).dump();
  });
}
