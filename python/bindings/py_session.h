// What the Python Session holds: the C++ session and, when it records, the run's files around it
// (the command line's observers: CSV streams, plots, video, summary).
#pragma once

#include <memory>

#include "scenarios/app/runner.h"
#include "scenarios/session/session.h"

namespace forcesim::python {

struct PySession {
  explicit PySession(const scenarios::config::Scenario& scenario) : session(scenario) {}
  scenarios::session::Session session;
  std::unique_ptr<scenarios::app::RunRecording> recording;  // null: records nothing (the default)
};

}  // namespace forcesim::python
