// Draws a run's PNG plots (scenarios/run_plots.h) from its CSV files once the run is over: the
// six joints whose true torque varies most and every sub-graph whose external wrench was graded.
#pragma once

#include "scenarios/observers/grading_observer.h"
#include "scenarios/run_observer.h"

namespace forcesim::scenarios {

class PlotObserver : public RunObserver {
 public:
  // Needs the CSV files of the run in output_dir (its CSV observer finishes first).
  PlotObserver(std::string output_dir, const GradingObserver& grading)
      : output_dir_(std::move(output_dir)), grading_(grading) {}
  void OnTick(const Session&) override {}
  void Finish(const Session& session, RunSummary& summary) override;

 private:
  std::string output_dir_;
  const GradingObserver& grading_;
};

}  // namespace forcesim::scenarios
