#include "scenarios/observers/recording/input_flags_recorder.h"

#include "scenarios/observers/recording/csv_writer.h"

namespace forcesim::scenarios::recording {

InputFlagsRecorder::InputFlagsRecorder(const session::Session& session, const std::string& output_dir, RunLog* log) {
  const estimator::EogModel& model = session.estimator_model();
  const std::string code = " {0 valid; 1 not finite; 2 saturated; 3 stale}";
  std::vector<std::string> columns{"time [s]"};
  for (const auto& s : model.ft_sensors()) columns.push_back("ft." + s.name + code);
  for (const std::string& j : model.joint_names()) columns.push_back("encoder." + j + code);
  columns.push_back("imu" + code);
  columns.push_back("all_flagged {1: every estimate NaN; the IMU flagged}");
  table_ =
      log ? log->Table("input_flags", columns) : std::make_unique<CsvWriter>(output_dir + "/input_flags.csv", columns);
  if (!log || log->csv()) file_ = output_dir + "/input_flags.csv";
}

void InputFlagsRecorder::OnTick(const session::Session& session) {
  if (!session.estimated_this_tick()) return;
  const estimator::InputFlags& flags = session.estimator().data().input_flags;
  table_->Add(session.truth().time);
  for (estimator::InputFlag f : flags.ft) table_->Add(static_cast<double>(f));
  for (estimator::InputFlag f : flags.joints) table_->Add(static_cast<double>(f));
  table_->Add(static_cast<double>(flags.imu)).Add(flags.all_flagged ? 1.0 : 0.0);
  table_->EndRow();
}

void InputFlagsRecorder::Finish(const session::Session&, observer::RunSummary& summary) {
  table_->Close();
  if (!file_.empty()) summary.files.push_back(file_);
}

}  // namespace forcesim::scenarios::recording
