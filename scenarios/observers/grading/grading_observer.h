// Grades the estimator against the simulator's truth at every tick the estimator updates
// (from kGradingStart on, when the differentiators' windows are full) and adds the estimate
// error tables, in the thesis' Table 4.1 layout, to the summary.
#pragma once

#include <memory>
#include <ostream>

#include "scenarios/observers/grading/estimate_grading.h"
#include "scenarios/observers/run_observer.h"

namespace forcesim::scenarios::grading {

// Grading starts once the adaptive windows are full: their longest window times the estimator's
// period, and not before kGradingStart [s].
constexpr double kGradingStart = 0.05;
double GradingStart(const session::Session& session);

class GradingObserver : public observer::RunObserver {
 public:
  explicit GradingObserver(const session::Session& session);
  void OnTick(const session::Session& session) override;
  void Finish(const session::Session& session, observer::RunSummary& summary) override;
  const EstimateGrader& grader() const { return grader_; }

 private:
  static void RecalibrationTables(const session::Session& session, std::ostream& out, observer::RunSummary& summary);
  static void OffsetTable(const session::Session& session, const estimator::FtOffsetCalibration& calibration,
                          std::ostream& out, observer::RunSummary& summary);
  EstimateGrader grader_;
};

}  // namespace forcesim::scenarios::grading