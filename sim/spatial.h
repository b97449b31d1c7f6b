// The simulator uses the project's one wrench vocabulary (estimator/spatial.h).
#pragma once

#include "estimator/spatial.h"

namespace forcesim::sim {
using forcesim::ChildOnParentFromFtReading;
using forcesim::ExpressIn;
using forcesim::FtMeasureDirection;
using forcesim::FtReadingFromParentOnChild;
using forcesim::Reaction;
using forcesim::ShiftWrench;
using forcesim::Wrench;
}  // namespace forcesim::sim
