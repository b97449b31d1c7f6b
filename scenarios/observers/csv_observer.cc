#include "scenarios/observers/csv_observer.h"

namespace forcesim::scenarios {

CsvObserver::CsvObserver(const Session& session, const std::string& output_dir, int every_ticks,
                         const GradingObserver* grading)
    : output_dir_(output_dir), every_ticks_(every_ticks), grading_(grading) {
  const std::vector<std::string> no_motors;
  streams_ = std::make_unique<RunRecorder>(
      output_dir, session.layout(), session.simulator().has_motors() ? session.simulator().motors().motor_names() : no_motors);
  has_motors_ = session.simulator().has_motors();
  if (session.has_estimator()) {
    estimates_ = std::make_unique<EstimateRecorder>(output_dir, session.estimator_model());
    if (grading_) grading_csv_ = std::make_unique<GradingRecorder>(output_dir, session.estimator_model());
  }
}

void CsvObserver::OnTick(const Session& session) {
  if ((session.tick() - 1) % every_ticks_ != 0) return;
  streams_->Record(session.sensors(), session.truth());
  if (!estimates_ || !session.estimated_this_tick()) return;
  const double t = session.truth().time;
  estimates_->Record(t, session.estimator().measurements(), session.estimator().data());
  if (grading_csv_)
    grading_csv_->Record(t, grading_->grader().last_truth_valid(), grading_->grader().last_truth_in_estimate_frame());
}

void CsvObserver::Finish(const Session&, RunSummary& summary) {
  streams_->Close();  // a file that could not be written is the run's error
  streams_.reset();
  for (const char* f : {"sensors.csv", "skin.csv", "truth.csv", "truth_contacts.csv", "truth_external_wrenches.csv",
                        "truth_joint_wrenches.csv"})
    summary.files.push_back(output_dir_ + "/" + f);
  if (has_motors_) summary.files.push_back(output_dir_ + "/truth_motors.csv");
  if (estimates_) {
    estimates_->Close();
    estimates_.reset();
    summary.files.push_back(output_dir_ + "/estimates.csv");
    summary.files.push_back(output_dir_ + "/estimates_joint_wrenches.csv");
  }
  if (grading_csv_) {
    grading_csv_->Close();
    grading_csv_.reset();
    summary.files.push_back(output_dir_ + "/grading.csv");
  }
}

}  // namespace forcesim::scenarios
