// bipedgen: the generator's command line. `verify` checks the paper's printed
// formulas against the derivation.
#include <CLI/CLI.hpp>

#include <iostream>

#include "bipedgen/input_error.hpp"
#include "bipedgen/model_file.hpp"
#include "bipedgen/paper_check.hpp"
#include "bipedgen/printed_formulas.hpp"
#include "bipedgen/verify_report.hpp"

#ifndef BIPEDGEN_DATA_DIR
#define BIPEDGEN_DATA_DIR "."
#endif

namespace {

int run_verify(const std::string& model_path, const std::string& printed_path, bool json) {
  const bipedgen::RobotDescription robot = bipedgen::load_robot(model_path);
  const bipedgen::PrintedPaper paper = bipedgen::load_printed_formulas(printed_path, robot);
  const std::vector<bipedgen::CheckResult> checks = bipedgen::check_paper(robot, paper);
  for (const bipedgen::CheckResult& c : checks) {
    if (!c.numeric_agrees) {
      std::cerr << "bipedgen verify: internal error: the exact and the numeric verdicts disagree on " << c.id << "\n";
      return 3;
    }
  }
  if (json) {
    std::cout << bipedgen::verify_json(checks).dump(2) << "\n";
  } else {
    std::cout << bipedgen::verify_table(checks);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bipedgen: derives the rolling-foot biped's dynamics, checks the paper, emits C++"};
  app.require_subcommand(1);
  std::string model = std::string(BIPEDGEN_DATA_DIR) + "/models/paper_biped.yaml";
  std::string printed = std::string(BIPEDGEN_DATA_DIR) + "/paper/printed_formulas.yaml";
  bool json = false;
  CLI::App* verify = app.add_subcommand("verify", "check every printed formula of the paper by derivation");
  verify->add_option("--model", model, "model file (YAML)")->capture_default_str();
  verify->add_option("--printed", printed, "the paper's printed formulas (YAML)")->capture_default_str();
  verify->add_flag("--json", json, "print JSON instead of a table");
  CLI11_PARSE(app, argc, argv);
  try {
    if (verify->parsed()) return run_verify(model, printed, json);
  } catch (const bipedgen::InputError& e) {
    std::cerr << "bipedgen: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "bipedgen: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
