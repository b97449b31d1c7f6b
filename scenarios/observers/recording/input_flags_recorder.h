// With sensor faults in the scenario, the estimator's input flags at every published update
// (estimator/input_checks.h): `input_flags.csv` (or the run log's table of that name), one column
// per channel, the F/T sensors, the joint encoders and the IMU, coded 0 valid, 1 not finite,
// 2 saturated, 3 stale; and `all_flagged` 1 where the IMU's flag made every estimate NaN.
#pragma once

#include <memory>
#include <string>

#include "scenarios/observers/recording/run_log.h"
#include "scenarios/observers/run_observer.h"

namespace forcesim::scenarios::recording {

class InputFlagsRecorder : public observer::RunObserver {
 public:
  // log: the run's log (its format), or null for a CSV file in output_dir.
  InputFlagsRecorder(const session::Session& session, const std::string& output_dir, RunLog* log);
  void OnTick(const session::Session& session) override;
  void Finish(const session::Session& session, observer::RunSummary& summary) override;

 private:
  std::string file_;  // the CSV file written, or empty
  std::unique_ptr<TableWriter> table_;
};

}  // namespace forcesim::scenarios::recording
