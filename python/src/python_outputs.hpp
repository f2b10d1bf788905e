#pragma once
// The runtime's results as Python values: named columns as a dict of NumPy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

#include "biped/io/gait_columns.hpp"

namespace bipedgen_python {

pybind11::array_t<double> array_of(const std::vector<double>& values);
// {name: array}: numbers as float arrays, text columns (the phase) as arrays of str, in the columns' order.
pybind11::dict columns_dict(const std::vector<biped::GaitColumn>& columns);

}  // namespace bipedgen_python
