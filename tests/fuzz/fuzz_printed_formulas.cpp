// The printed-formulas file parser, against the bundled model.
#include "bipedgen/model_file.hpp"
#include "bipedgen/printed_formulas.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bipedgen::RobotDescription robot = bipedgen::load_robot(BIPEDGEN_MODEL_FILE);
  return fuzz::accept_or_reject(data, size,
                                [](const std::string& text) { (void)bipedgen::parse_printed_formulas(text, "printed.yaml", robot); });
}
