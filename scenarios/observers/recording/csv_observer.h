// Records a run's streams into its RunLog (CSV files, run.mat or both): sensors, skin and truth
// every `every_ticks` ticks; with the estimator, its estimates and the matching truth (grading) at
// the ticks it updated; sensors.yaml beside them (and inside run.mat).
#pragma once

#include <memory>

#include "scenarios/observers/grading/grading_observer.h"
#include "scenarios/observers/recording/run_recorder.h"
#include "scenarios/observers/run_observer.h"

namespace forcesim::scenarios::recording {

class CsvObserver : public observer::RunObserver {
 public:
  // grading: the run's grading observer (for grading.csv), or nullptr without the estimator;
  // it must see each tick before this observer.
  CsvObserver(const session::Session& session, RunLog& log, const std::string& output_dir, int every_ticks,
              const grading::GradingObserver* grading);
  void OnTick(const session::Session& session) override;
  void Finish(const session::Session& session, observer::RunSummary& summary) override;

 private:
  RunLog& log_;
  std::string output_dir_;
  int every_ticks_;
  bool has_motors_ = false, session_has_estimator_ = false, has_grading_ = false;
  const grading::GradingObserver* grading_;
  std::unique_ptr<RunRecorder> streams_;
  std::unique_ptr<EstimateRecorder> estimates_;
  std::unique_ptr<GradingRecorder> grading_csv_;
};

}  // namespace forcesim::scenarios::recording