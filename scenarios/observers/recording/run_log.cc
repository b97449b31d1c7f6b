#include "scenarios/observers/recording/run_log.h"

#include "scenarios/observers/recording/csv_writer.h"
#include "scenarios/observers/recording/mat_table_writer.h"

namespace forcesim::scenarios::recording {

RunLog::RunLog(const std::string& output_dir, LogFormat format, const std::string& robot_name,
               const std::vector<std::string>& joints, int deflate_level)
    : output_dir_(output_dir), format_(format), deflate_level_(deflate_level) {
  if (!mat()) return;
  mat_ = std::make_shared<MatFile>(mat_path());
  root_ = mat_->AddStruct(mat_->root(), "robot_logger_device");
  mat_->AddTextCell(root_, "description_list", joints);
  mat_->AddText(root_, "yarp_robot_name", robot_name);
  description_ = mat_->AddStruct(root_, "description");
}

RunLog::~RunLog() = default;

std::unique_ptr<TableWriter> RunLog::Table(const std::string& stem, const std::vector<std::string>& columns,
                                           bool csv_too) {
  std::unique_ptr<TableWriter> csv_table, mat_table;
  if (csv() || csv_too) csv_table = std::make_unique<CsvWriter>(output_dir_ + "/" + stem + ".csv", columns);
  if (mat()) {
    const bool lab = stem == "sensors";
    const MatFile::Node parent = lab ? root_ : mat_->AddStruct(root_, MatFieldName(stem));
    mat_table = std::make_unique<MatTableWriter>(mat_, parent, columns, lab ? PlanSensorChannels : PlanChannels,
                                                 kMatBlockSamples, deflate_level_);
  }
  if (csv_table && mat_table) return std::make_unique<TeeTableWriter>(std::move(csv_table), std::move(mat_table));
  return csv_table ? std::move(csv_table) : std::move(mat_table);
}

void RunLog::AddDescription(const std::string& name, const std::string& text) {
  if (mat_) mat_->AddText(description_, MatFieldName(name), text);
}

void RunLog::Close() {
  if (mat_) mat_->Close();
}

void RunLogObserver::Finish(const session::Session&, observer::RunSummary& summary) {
  log_->Close();  // a file that could not be written is the run's error
  if (log_->mat()) summary.files.push_back(log_->mat_path());
}

}  // namespace forcesim::scenarios::recording
