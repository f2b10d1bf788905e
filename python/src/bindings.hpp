#pragma once
// The parts of the module, one file each; bipedgen_module.cpp calls them in order.
#include <pybind11/pybind11.h>

namespace bipedgen_python {

void bind_parameters(pybind11::module_& m);  // bipedgen.Parameters, load_parameters
void bind_models(pybind11::module_& m);      // bipedgen.models.<model>
void bind_walk(pybind11::module_& m);        // plan_gait, gait_summary
void bind_optimize(pybind11::module_& m);    // optimize (IPOPT)
void bind_passive(pybind11::module_& m);     // passive (the compass gait's passive walk)
void bind_simulation(pybind11::module_& m);  // simulate (MuJoCo)
void bind_verify(pybind11::module_& m);      // verify (the generator's paper check)

}  // namespace bipedgen_python
