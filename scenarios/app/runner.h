// Runs one scenario headless: a Session stepped to the end, watched by the observers the run
// asks for (CSV streams, grading, plots, video, progress, statistics), then the summary.
#pragma once

#include <atomic>
#include <chrono>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "scenarios/config/scenario.h"
#include "scenarios/observers/plots/gnuplot_jobs.h"
#include "scenarios/observers/run_observer.h"
#include "scenarios/session/session.h"

namespace forcesim::scenarios::app {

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
observer::RunSummary RunSession(session::Session& session, const std::vector<observer::RunObserver*>& observers,
                                const std::atomic<bool>* stop = nullptr);

// The two halves of RunSession: steps to the end (or a stop or a failure, noted in the summary)
// calling the observers after each tick; then Finish() on each, and the summary's tick counts.
observer::RunSummary StepToTheEnd(session::Session& session, const std::vector<observer::RunObserver*>& observers,
                                  const std::atomic<bool>* stop = nullptr);
void FinishObservers(const session::Session& session, const std::vector<observer::RunObserver*>& observers,
                     observer::RunSummary& summary);

// The files of a run around a session that someone else steps (RunScenario below, or the Python
// module): the output folder (an earlier run's outputs in it removed) and the observers the
// options and the scenario ask for; OnTick() after each step, Finish() once at the end.
class RunRecording {
 public:
  RunRecording(const session::Session& session, const RunOptions& options,
               std::chrono::steady_clock::time_point wall_start = std::chrono::steady_clock::now());
  ~RunRecording();
  RunRecording(const RunRecording&) = delete;
  RunRecording& operator=(const RunRecording&) = delete;

  const std::string& output_dir() const { return output_dir_; }
  const std::vector<observer::RunObserver*>& observers() const { return observers_; }
  void OnTick();
  // The observers finish (files complete, plots drawn), then the summary's table, summary.txt and
  // metrics.csv; `summary` carries why the run stopped early, if it did. Rethrows its failure.
  observer::RunSummary Finish(observer::RunSummary summary);

 private:
  const session::Session& session_;
  RunOptions options_;
  std::string output_dir_;
  std::chrono::steady_clock::time_point wall_start_;
  plots::GnuplotJobs plot_jobs_;  // before the observers: they start jobs on it
  std::vector<std::unique_ptr<observer::RunObserver>> owned_;
  std::vector<observer::RunObserver*> observers_;
};

// The names of the files a run writes into its folder (beside plots/): what a new run of the
// same name removes first, so that nothing of an earlier run stays beside its outputs.
const std::vector<std::string>& RunOutputFileNames();

// Throws InputError / sim::SimError with a clear message. A run that fails or is stopped
// part-way still writes its files up to the last tick and a summary.txt that says why it stopped,
// then rethrows the failure (a stop returns, with summary.stopped set).
observer::RunSummary RunScenario(const config::Scenario& scenario, const RunOptions& options);

}  // namespace forcesim::scenarios::app