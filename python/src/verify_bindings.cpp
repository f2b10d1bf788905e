// bipedgen.verify: the generator's paper check (check_paper), the verdict table as a list of dicts.
// The derivation takes tens of milliseconds: the GIL is released.
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "bipedgen/common/input_error.hpp"
#include "bipedgen/model_file.hpp"
#include "bipedgen/paper_check.hpp"
#include "bipedgen/printed_formulas.hpp"
#include "bipedgen/verify_report.hpp"
#include "python_inputs.hpp"

namespace bipedgen_python {

void bind_verify(py::module_& m) {
  m.def(
      "verify",
      [](const std::optional<std::string>& model, const std::optional<std::string>& printed) {
        const std::string model_path = model.value_or(BIPEDGEN_DATA_DIR "/models/paper_biped.yaml");
        const std::string printed_path = printed.value_or(BIPEDGEN_DATA_DIR "/paper/printed_formulas.yaml");
        std::vector<bipedgen::CheckResult> checks;
        {
          const py::gil_scoped_release unlocked;
          const bipedgen::RobotDescription robot = bipedgen::load_robot(model_path);
          checks = bipedgen::check_paper(robot, bipedgen::load_printed_formulas(printed_path, robot));
        }
        for (const bipedgen::CheckResult& c : checks) {  // as `bipedgen verify`: the two routes must agree
          if (!c.numeric_agrees) throw bipedgen::InternalError("verify: the exact and the numeric verdicts disagree on " + c.id);
        }
        return python_of(bipedgen::verify_json(checks)["checks"]);
      },
      py::arg("model") = py::none(), py::arg("printed") = py::none(),
      "Derives the model (GiNaC) and judges every formula the paper prints, as `bipedgen verify`: a list of dicts {id, verdict "
      "('match' or 'mismatch'), printed, derived, difference (derived - printed, exactly), group, numeric_agrees (the 50-digit "
      "numeric check), notes}. model: the model file (default: the paper's robot); printed: the printed-formulas file.");
}

}  // namespace bipedgen_python
