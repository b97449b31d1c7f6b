// Runs one scenario headless: a Session stepped to the end, watched by the observers the run
// asks for (CSV streams, grading, plots, video, progress, statistics), then the summary.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/run_observer.h"
#include "scenarios/scenario.h"
#include "scenarios/session.h"

namespace forcesim::scenarios {

struct RunOptions {
  std::string output_root = "runs";  // the run goes to <output_root>/<scenario name>/
  bool video = true;                 // false overrides the scenario's video setting
  bool csv = true;                   // false overrides the scenario's csv setting
  bool plots = true;                 // PNG plots (gnuplot) of estimates vs truth, needs csv
  std::ostream* progress = nullptr;  // progress lines on long runs (nullptr: silent)
};

// Steps `session` from its current state to the end, calling every observer after each tick and
// Finish() on each once at the end, in order. Returns the summary without its table.
RunSummary RunSession(Session& session, const std::vector<RunObserver*>& observers);

// Throws ScenarioError / sim::SimError with a clear message; on a divergence the files
// written so far are kept.
RunSummary RunScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace forcesim::scenarios
