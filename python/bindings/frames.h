// A session's frames as dicts of numpy arrays (float64, C-contiguous, copies), with the names,
// units and frames of every array (the CSV headers' words: scenarios/OUTPUTS.md).
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "python/bindings/py_session.h"

namespace forcesim::python {

// Adds sensors(), truth(), estimates(), controls(), the name lists and describe() to the class.
void BindFrames(pybind11::class_<PySession>& session);

std::string JoinNames(const std::vector<std::string>& names);

}  // namespace forcesim::python
