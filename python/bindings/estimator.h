// The estimator alone on numpy arrays (icub_forcesim.Estimator).
#pragma once

#include <pybind11/pybind11.h>

namespace forcesim::python {

void BindEstimator(pybind11::module_& m);

}  // namespace forcesim::python
