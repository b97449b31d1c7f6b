// Draws a run's PNG plots (scenarios/observers/plots/run_plots.h) once the run is over: the six joints whose
// true torque varies most and every sub-graph whose external wrench was graded. While the run
// goes, it keeps the plotted series min/max-decimated (scenarios/observers/plots/plot_decimation.h) to about
// 2000 rows, so that gnuplot reads two small files instead of every CSV stream.
#pragma once

#include <vector>

#include "scenarios/observers/grading/grading_observer.h"
#include "scenarios/observers/plots/gnuplot_jobs.h"
#include "scenarios/observers/plots/plot_decimation.h"
#include "scenarios/observers/run_observer.h"

namespace forcesim::scenarios::plots {

class PlotObserver : public observer::RunObserver {
 public:
  // After the grading observer (it reads that tick's truth in the estimate's frame).
  PlotObserver(const session::Session& session, std::string output_dir, const grading::GradingObserver& grading,
               GnuplotJobs* jobs = nullptr);
  void OnTick(const session::Session& session) override;
  void Finish(const session::Session& session, observer::RunSummary& summary) override;

 private:
  std::string output_dir_;
  const grading::GradingObserver& grading_;
  GnuplotJobs* jobs_ = nullptr;  // null: the plots are drawn in Finish()
  MinMaxDecimator streams_;      // every tick: RunPlotStreamColumns
  MinMaxDecimator estimates_;    // ticks the estimator published: RunPlotEstimateColumns
  long estimate_count_ = 0;
  std::vector<double> stream_row_, estimate_row_;
};

}  // namespace forcesim::scenarios::plots