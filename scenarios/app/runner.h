// Runs one scenario headless: a Session stepped to the end, watched by the observers the run
// asks for (CSV streams, grading, plots, video, progress, statistics), then the summary.
#pragma once

#include <atomic>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/config/scenario.h"
#include "scenarios/observers/run_observer.h"
#include "scenarios/session/session.h"

namespace forcesim::scenarios {

struct RunOptions {
  std::string output_root = "runs";  // the run goes to <output_root>/<scenario name>/
  bool video = true;                 // false overrides the scenario's video setting
  bool csv = true;                   // false overrides the scenario's csv setting
  bool plots = true;                 // PNG plots (gnuplot) of estimates vs truth, needs csv
  std::ostream* progress = nullptr;  // progress lines on long runs (nullptr: silent)
  // Set from outside the run (main's SIGINT/SIGTERM handler): the run ends after the current tick,
  // its files complete to that tick and its summary saying why (nullptr: runs to the end).
  const std::atomic<bool>* stop = nullptr;
};

// Steps `session` from its current state to the end, calling every observer after each tick and
// Finish() on each once at the end, in order. Returns the summary without its table. A step that
// throws (a divergence, a non-finite measurement) or a set `stop` ends the run early: the
// observers still finish (their files complete to the last whole tick), summary.stopped says why
// and summary.failure holds the exception.
RunSummary RunSession(Session& session, const std::vector<RunObserver*>& observers,
                      const std::atomic<bool>* stop = nullptr);

// The names of the files a run writes into its folder (beside plots/): what a new run of the
// same name removes first, so that nothing of an earlier run stays beside its outputs.
const std::vector<std::string>& RunOutputFileNames();

// Throws InputError / sim::SimError with a clear message. A run that fails or is stopped
// part-way still writes its files up to the last tick and a summary.txt that says why it stopped,
// then rethrows the failure (a stop returns, with summary.stopped set).
RunSummary RunScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace forcesim::scenarios
