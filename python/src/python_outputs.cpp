#include "python_outputs.hpp"

#include <pybind11/stl.h>

namespace bipedgen_python {

namespace py = pybind11;

py::array_t<double> array_of(const std::vector<double>& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

py::dict columns_dict(const std::vector<biped::GaitColumn>& columns) {
  py::dict out;
  for (const biped::GaitColumn& c : columns)
    out[py::str(c.name)] = c.is_text() ? py::array(py::cast(c.labels)) : py::array(array_of(c.numbers));
  return out;
}

}  // namespace bipedgen_python
