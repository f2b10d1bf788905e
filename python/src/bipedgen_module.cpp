// bipedgen._bipedgen: the compiled half of `import bipedgen`.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "bipedgen/common/input_error.hpp"

PYBIND11_MODULE(_bipedgen, m) {
  m.doc() = "bipedgen: the generated dynamics of the paper's 5-DOF rolling-foot biped, its walk, MuJoCo replay and paper check";
  // Bad input (a file, a key, an option) is the user's to fix: ValueError with the runtime's message.
  pybind11::register_exception<bipedgen::InputError>(m, "InputError", PyExc_ValueError);
  bipedgen_python::bind_parameters(m);
  bipedgen_python::bind_models(m);
  bipedgen_python::bind_walk(m);
  bipedgen_python::bind_optimize(m);
  bipedgen_python::bind_passive(m);
#ifdef BIPEDGEN_HAVE_MUJOCO
  bipedgen_python::bind_simulation(m);
#endif
#ifdef BIPEDGEN_HAVE_GENERATOR
  bipedgen_python::bind_verify(m);
#endif
  m.attr("has_mujoco") =
#ifdef BIPEDGEN_HAVE_MUJOCO
      true;
#else
      false;
#endif
}
