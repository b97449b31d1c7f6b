// Where a run's streams go: CSV files in the run's folder, one MATLAB v7.3 file (run.mat), or both
// (the scenario's output.format). The MAT file is laid out as the iCub lab's YarpRobotLoggerDevice
// logs are (root struct robot_logger_device, description_list, yarp_robot_name, joints_state,
// FTs, ...), so that robot-log-visualizer, MATLAB's load and h5py read it; every other stream is a
// struct of its own under the root, named as its CSV file (scenarios/OUTPUTS.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scenarios/config/scenario.h"
#include "scenarios/observers/recording/mat_file.h"
#include "scenarios/observers/recording/table_writer.h"
#include "scenarios/observers/run_observer.h"

namespace forcesim::scenarios::recording {

using LogFormat = config::OutputSettings::Format;

// The samples of a MAT channel per HDF5 chunk (and per block a table appends).
constexpr int kMatBlockSamples = 1000;

class RunLog {
 public:
  // robot_name: yarp_robot_name; joints: description_list (the joints of joints_state);
  // deflate_level: 0 stores the chunks as they are, 1-9 shuffles and deflates them (the
  // scenario's output.mat_deflate; the costs are in benchmarks/README.md).
  RunLog(const std::string& output_dir, LogFormat format, const std::string& robot_name,
         const std::vector<std::string>& joints, int deflate_level = 0);
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  // The stream `stem` ("sensors", "truth", ...): <output_dir>/<stem>.csv, its channels in run.mat,
  // or both. "sensors" is laid out in the lab's names at the root (mat_channels.h). csv_too: the
  // CSV file whatever the format (a gnuplot script reads it).
  std::unique_ptr<TableWriter> Table(const std::string& stem, const std::vector<std::string>& columns,
                                     bool csv_too = false);
  // A text of the run's description (robot_logger_device.description.<name>), e.g. the scenario.
  void AddDescription(const std::string& name, const std::string& text);
  // Completes run.mat (after every table's Close); throws std::runtime_error naming it.
  void Close();

  LogFormat format() const { return format_; }
  bool csv() const { return format_ != LogFormat::kMat; }
  bool mat() const { return format_ != LogFormat::kCsv; }
  std::string mat_path() const { return output_dir_ + "/run.mat"; }

 private:
  std::string output_dir_;
  LogFormat format_;
  int deflate_level_;
  std::shared_ptr<MatFile> mat_;  // shared with its tables
  MatFile::Node root_ = -1, description_ = -1;
};

// Owns a run's log and completes run.mat once every table is closed: the runner adds it as the
// last observer (the last to finish and to be destroyed).
class RunLogObserver : public observer::RunObserver {
 public:
  explicit RunLogObserver(std::unique_ptr<RunLog> log) : log_(std::move(log)) {}
  RunLog& log() { return *log_; }
  void OnTick(const session::Session&) override {}
  void Finish(const session::Session& session, observer::RunSummary& summary) override;

 private:
  std::unique_ptr<RunLog> log_;
};

}  // namespace forcesim::scenarios::recording
