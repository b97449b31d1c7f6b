#include "scenarios/offline/offline_estimation.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "estimator/estimation_loop.h"
#include "models/robot_config/input_error.h"
#include "models/robot_config/robot_config.h"
#include "models/robot_config/yaml_fields.h"
#include "scenarios/observers/grading/estimate_grading.h"
#include "scenarios/observers/grading/grading_observer.h"
#include "scenarios/observers/plots/plot_decimation.h"
#include "scenarios/observers/plots/run_plots.h"
#include "scenarios/observers/recording/csv_reader.h"
#include "scenarios/observers/recording/run_recorder.h"
#include "scenarios/observers/recording/sensor_log_description.h"
#include "scenarios/offline/ft_offset_window.h"
#include "scenarios/offline/offline_setup.h"
#include "scenarios/offline/reference_comparison.h"
#include "scenarios/session/estimator_bridge.h"
#include "sim/files.h"

namespace forcesim::scenarios::offline {
namespace {

namespace fs = std::filesystem;

// sensor_value: NaN and infinities accepted (nan, NaN, inf): a fault of the robot's sensor, which
// the estimator's input checks flag, not bad input.
double ParseNumber(const std::string& text, const std::string& file, long line, const std::string& column,
                   bool sensor_value = false) {
  double value = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  const auto result = std::from_chars(begin, end, value);
  if (result.ec != std::errc() || result.ptr != end || (!sensor_value && !std::isfinite(value)))
    throw std::runtime_error(file + ": line " + std::to_string(line) + ": " + column + ": expected a " +
                             (sensor_value ? "number (nan for a sensor's missing value)" : "finite number") +
                             ", got '" + text + "'");
  return value;
}

// What an earlier estimation wrote into `dir`, removed so that no file of it stays beside this
// one's (a log that fails part-way would otherwise leave the old summary and plots). The inputs
// are never removed, wherever they lie.
void RemoveEarlierOutputs(const std::string& dir, const std::vector<std::string>& inputs) {
  std::error_code ec;
  auto is_input = [&](const fs::path& p) {
    for (const std::string& in : inputs)
      if (!in.empty() && fs::equivalent(p, in, ec)) return true;
    return false;
  };
  for (const char* name : {"summary.txt", "estimates.csv", "estimates_joint_wrenches.csv",
                           "estimates_contact_forces.csv", "plots.gp", "plots.log", "ft_offsets.yaml"}) {
    const fs::path p = fs::path(dir) / name;
    if (!is_input(p)) fs::remove(p, ec);
  }
  const fs::path plots = fs::path(dir) / "plots";
  if (!fs::is_directory(plots, ec)) return;
  for (const auto& entry : fs::directory_iterator(plots, ec)) {
    const std::string ext = entry.path().extension().string();
    if ((ext == ".png" || ext == ".csv") && !is_input(entry.path())) fs::remove(entry.path(), ec);
  }
}

// Thrown out of the row callback when a stop is requested.
struct StopReading {};
// ... and when the F/T offset window's pass has what it needs.
struct WindowDone {};

// ", then r_sole from 12.5 s, ..." for --base-link-switch.
std::string SwitchesText(const std::vector<std::pair<double, std::string>>& switches) {
  std::string text;
  for (const auto& [from, link] : switches) text += ", then " + link + " from " + robot::NumberText(from) + " s";
  return text;
}

// The F/T offset window's first pass (ft_offset_window.h), or the estimation of the whole log.
enum class Pass { kEstimate, kOffsetWindow };

struct SkinRow {
  int link;
  Eigen::Vector3d centroid;
  double time;
  long line;
};

// The estimation itself, with the log's description (if any) already read.
OfflineSummary Estimate(const OfflineOptions& o, const robot::RobotConfig& robot, const estimator::EogModel& model,
                        const std::optional<recording::SensorLogDescription>& described);

}  // namespace

OfflineSummary RunOfflineEstimation(const OfflineOptions& o) {
  const robot::RobotConfig robot =
      robot::LoadRobotConfig(o.robot_config.empty() ? robot::DefaultRobotConfigFile() : o.robot_config);
  const std::optional<recording::SensorLogDescription> described = FindSensorLogDescription(o);  // its own errors
  const std::unique_ptr<estimator::EogModel> model = MakeOfflineModel(o, robot, described);
  return Estimate(o, robot, *model, described);
}

OfflineSummary RunOfflineEstimation(const OfflineOptions& o, const robot::RobotConfig& robot,
                                    const estimator::EogModel& model) {
  return Estimate(o, robot, model, FindSensorLogDescription(o));
}

namespace {

// The sample time of a log, from its time column: the differentiators need uniform sampling.
struct LogSampling {
  std::vector<double> times;  // [s], one per row
  double dt = 0;              // [s], on a nanosecond grid
};

LogSampling ReadLogSampling(const std::string& csv) {
  LogSampling sampling;
  int time_index = -1;
  recording::ReadCsvRows(csv, [&](const std::vector<std::string>& f, long line) {
    if (line == 1) {
      for (size_t i = 0; i < f.size(); ++i)
        if (recording::ColumnQuantity(f[i]) == "time") time_index = static_cast<int>(i);
      if (time_index < 0) throw std::runtime_error(csv + ": header: missing column 'time'");
      return;
    }
    if (time_index >= static_cast<int>(f.size())) return;  // reported with the row in the main pass
    sampling.times.push_back(ParseNumber(f[time_index], csv, line, "time"));
  });
  sampling.dt = UniformSampleTime(sampling.times, csv, [](size_t row) { return "line " + std::to_string(row + 2); });
  return sampling;
}

// Skin contacts in time order (skin.csv format); empty without a skin log.
std::vector<SkinRow> ReadSkinLog(const std::string& skin_csv, const estimator::EogModel& model,
                                 const std::string& urdf) {
  std::vector<SkinRow> skin;
  recording::ReadCsvRows(skin_csv, [&](const std::vector<std::string>& f, long line) {
    if (line == 1) return;
    if (f.size() != 6)
      throw std::runtime_error(skin_csv + ": line " + std::to_string(line) +
                               ": expected 6 fields (time, link, centroid x y z, points)");
    const int link = model.FindLink(f[1]);
    if (link < 0)
      throw std::runtime_error(skin_csv + ": line " + std::to_string(line) + ": link: unknown link '" + f[1] + "' in " +
                               urdf);
    const double t = ParseNumber(f[0], skin_csv, line, "time");
    if (!skin.empty() && t < skin.back().time)
      throw std::runtime_error(skin_csv + ": line " + std::to_string(line) + ": time: expected non-decreasing times");
    skin.push_back({link,
                    {ParseNumber(f[2], skin_csv, line, "centroid.x"), ParseNumber(f[3], skin_csv, line, "centroid.y"),
                     ParseNumber(f[4], skin_csv, line, "centroid.z")},
                    t,
                    line});
  });
  return skin;
}

// The column of every quantity the estimator reads, found by name in the log's header.
struct LogColumns {
  struct Column {
    std::string quantity;
    int index = -1;
    double min = std::numeric_limits<double>::infinity(), max = -std::numeric_limits<double>::infinity();
  };
  std::vector<Column> q, ft, imu;
  int time = -1;
  size_t fields = 0;  // in the header, and so in every row

  explicit LogColumns(const estimator::EogModel& model) {
    for (const auto& j : model.joint_names()) q.push_back({"q." + j});
    for (const auto& s : model.ft_sensors())
      for (const char* part : {"force", "torque"})
        for (const char* axis : {"x", "y", "z"}) ft.push_back({"ft." + s.name + "." + part + "." + axis});
    for (const char* part : {"angular_velocity", "linear_acceleration", "angular_acceleration"})
      for (const char* axis : {"x", "y", "z"}) imu.push_back({std::string("imu.") + part + "." + axis});
  }

  // Finds every column in the header; throws naming a missing or repeated one.
  void Find(const std::vector<std::string>& header, const std::string& csv, bool imu_has_angular_acceleration) {
    std::map<std::string, int> by_quantity;
    for (size_t i = 0; i < header.size(); ++i) {
      const auto [it, added] = by_quantity.emplace(recording::ColumnQuantity(header[i]), static_cast<int>(i));
      if (!added)  // which one the estimator should read is not known
        throw std::runtime_error(csv + ": header: column '" + it->first + "' appears twice (columns " +
                                 std::to_string(it->second + 1) + " and " + std::to_string(i + 1) +
                                 "); expected each quantity once");
    }
    auto find = [&](Column& c, bool required) {
      const auto it = by_quantity.find(c.quantity);
      if (it != by_quantity.end()) c.index = it->second;
      if (c.index < 0 && required)
        throw std::runtime_error(csv + ": header: missing column '" + c.quantity +
                                 "' (expected the columns of the runner's sensors.csv)");
    };
    Column t{"time"};
    find(t, true);
    time = t.index;
    for (auto& c : q) find(c, true);
    for (auto& c : ft) find(c, true);
    for (size_t k = 0; k < imu.size(); ++k) find(imu[k], k < 6 || imu_has_angular_acceleration);
    fields = header.size();
  }
};

// The plots' series (run_plots.h), without the truth: NaN where a run has it; and what picks
// the joints and sub-graphs they show.
struct OfflinePlotSeries {
  static constexpr long kMaxPlotRows = 2000;
  plots::MinMaxDecimator streams, estimates;
  std::vector<double> stream_row, estimate_row;
  std::vector<double> torque_min, torque_max;
  std::vector<bool> subgraph_touched;

  OfflinePlotSeries(const estimator::EogModel& model, long rows)
      : streams(static_cast<int>(plots::RunPlotStreamColumns(model).size()),
                plots::MinMaxDecimator::TicksPerBucket(rows, kMaxPlotRows)),
        estimates(static_cast<int>(plots::RunPlotEstimateColumns(model).size()),
                  plots::MinMaxDecimator::TicksPerBucket(rows, kMaxPlotRows)),
        stream_row(streams.num_series()),
        estimate_row(estimates.num_series()),
        torque_min(model.num_joints(), 1e300),
        torque_max(model.num_joints(), -1e300),
        subgraph_touched(model.subgraphs().size(), false) {}

  void Add(long row, double t, const estimator::EogMeasurements& in, const estimator::EogData& e) {
    size_t k = 0;
    for (const auto& w : in.ft)
      for (int a = 0; a < 3; ++a) stream_row[k++] = w.force(a);
    for (size_t j = 0; j < torque_min.size(); ++j) stream_row[k++] = std::nan("");  // no truth
    streams.Add(row, t, stream_row.data());
    plots::RunPlotEstimateRow(e, nullptr, nullptr, estimate_row);  // no truth
    for (size_t j = 0; j < torque_min.size(); ++j) {
      torque_min[j] = std::min(torque_min[j], e.joint_torques(j));
      torque_max[j] = std::max(torque_max[j], e.joint_torques(j));
    }
    for (size_t g = 0; g < e.subgraphs.size(); ++g)
      subgraph_touched[g] = subgraph_touched[g] || e.subgraphs[g].num_contacts > 0;
    estimates.Add(row, t, estimate_row.data());
  }

  // As a run's plots: the six joints whose (estimated) torque varies most, every touched sub-graph.
  plots::PlotSelection Selection() const {
    plots::PlotSelection selection;
    std::vector<int> order(torque_min.size());
    for (size_t j = 0; j < order.size(); ++j) order[j] = static_cast<int>(j);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return torque_max[a] - torque_min[a] > torque_max[b] - torque_min[b]; });
    selection.joints.assign(order.begin(), order.begin() + std::min<size_t>(6, order.size()));
    for (size_t g = 0; g < subgraph_touched.size(); ++g)
      if (subgraph_touched[g]) selection.subgraphs.push_back(static_cast<int>(g));
    return selection;
  }
};

// One offline estimation: the log read row by row into the estimation loop (as the run's
// estimator scheduled it), its estimates recorded, plotted and graded as Table 4.1.
class OfflineEstimation {
 public:
  OfflineEstimation(const OfflineOptions& o, const robot::RobotConfig& robot, const estimator::EogModel& model,
                    const std::optional<recording::SensorLogDescription>& described, Pass pass = Pass::kEstimate,
                    std::string offsets_note = "")
      : o_(o),
        robot_(robot),
        model_(model),
        described_(described),
        pass_(pass),
        offsets_note_(std::move(offsets_note)),
        urdf_(o.urdf.empty() ? robot.estimator_urdf : o.urdf),
        columns_(model) {}

  OfflineSummary Run();
  const estimator::EstimationLoop& loop() const { return *active_; }

 private:
  void ScheduleOffsetWindow();
  void MakeSwitchLoops();
  bool UpdateLoops(double time_since_start);
  void ReadLog();
  void ReadRow(const std::vector<std::string>& f, long line);
  void FillMeasurements(const std::vector<std::string>& f, long line, double t);
  void GradeFtPrediction(double t);
  void FindReferenceColumns(const std::vector<std::string>& header);
  void ReadFtOffsets();
  void CompareWithReference(const std::vector<std::string>& f, long line);
  std::string ReferenceTable() const;
  std::string ConstantStreamWarnings() const;
  void CountInputFlags(double t);
  std::string FrontEndLine() const;
  std::string InputFlagsLine() const;
  void NoteStop();
  bool CloseEstimates();
  std::string DrawOfflinePlots();
  std::string SummaryTable(bool wrote_estimates, const std::string& plots_line) const;

  const OfflineOptions& o_;
  const robot::RobotConfig& robot_;
  const estimator::EogModel& model_;
  const std::optional<recording::SensorLogDescription>& described_;
  const Pass pass_;
  const std::string offsets_note_;  // the summary's line on the window's offsets, or empty
  const std::string urdf_;
  LogSampling sampling_;
  OfflineEstimatorSetup setup_;
  std::unique_ptr<estimator::EstimationLoop> loop_;  // the model's: kinematics from base_link, or the IMU
  // --base-link-switch: per switch, the model with that link fixed and its loop, fed alike
  std::vector<std::unique_ptr<estimator::EogModel>> switch_models_;
  std::vector<std::unique_ptr<estimator::EstimationLoop>> switch_loops_;
  const estimator::EstimationLoop* active_ = nullptr;  // the loop whose estimates are published
  double grading_start_ = 0;                           // [s] from the first row
  std::string skin_csv_;
  std::vector<SkinRow> skin_;
  size_t next_skin_ = 0;
  LogColumns columns_;
  std::unique_ptr<recording::RunLog> run_log_;  // CSV (before recorder_: outlives its tables)
  std::unique_ptr<recording::EstimateRecorder> recorder_;
  std::unique_ptr<OfflinePlotSeries> plots_;
  std::vector<observer::SixAxisStatistics> prediction_;
  // --reference-prefix: per compared joint, its index in the model and column in the log
  std::vector<std::pair<int, int>> reference_columns_;
  std::unique_ptr<ReferenceComparison> reference_;
  std::vector<double> estimate_row_, reference_row_;
  std::vector<spatial::Wrench> ft_offsets_;  // per sensor, subtracted from each reading (zero: none)
  OfflineSummary summary_;
  double first_time_ = 0, last_time_ = -1e300;
  long log_rows_ = 0;           // data rows begun (the index of the next one)
  long last_line_ = 0;          // of the last row read whole (estimated or not)
  double last_read_time_ = 0;   // its time
  long rows_read_ = 0;          // rows read whole
  std::string stopped_;         // why the log was not read to its end
  std::exception_ptr failure_;  // rethrown once the files and summary are written
  std::vector<long> flagged_;   // per channel, the updates its input was flagged (CountInputFlags)
  double first_flag_time_ = -1;
};

OfflineSummary OfflineEstimation::Run() {
  RemoveEarlierOutputs(o_.output_dir, {o_.sensors_csv, o_.skin_csv, o_.ft_offsets});
  sampling_ = ReadLogSampling(o_.sensors_csv);
  setup_ = SetUpOfflineEstimator(o_, described_, sampling_.dt);
  if (o_.ft_offset_window) ScheduleOffsetWindow();
  loop_ = std::make_unique<estimator::EstimationLoop>(model_, setup_.settings, setup_.schedule);
  active_ = loop_.get();
  MakeSwitchLoops();
  grading_start_ = OfflineGradingStart(setup_);
  // Skin contacts in time order; each row joins the sensor row within half a sample of it.
  skin_csv_ = !o_.skin_csv.empty() ? o_.skin_csv : (fs::path(o_.sensors_csv).parent_path() / "skin.csv").string();
  if (!o_.skin_csv.empty() || sim::IsRegularFile(skin_csv_)) skin_ = ReadSkinLog(skin_csv_, model_, urdf_);
  fs::create_directories(o_.output_dir);
  prediction_.resize(model_.ft_sensors().size());
  ReadFtOffsets();
  const long rows_per_estimate = setup_.schedule.period_samples;
  plots_ = std::make_unique<OfflinePlotSeries>(
      model_, (static_cast<long>(sampling_.times.size()) + rows_per_estimate - 1) / rows_per_estimate);
  ReadLog();
  NoteStop();
  const bool wrote_estimates = CloseEstimates();
  summary_.stopped = stopped_;
  summary_.duration = rows_read_ ? last_read_time_ - first_time_ : 0;
  const std::string plots_line = o_.plots && summary_.rows > 0 ? DrawOfflinePlots() : "";
  if (wrote_estimates) summary_.estimates_csv = (fs::path(o_.output_dir) / "estimates.csv").string();
  summary_.table = SummaryTable(wrote_estimates, plots_line);
  if (described_) summary_.sensor_description = described_->source;
  std::ofstream(fs::path(o_.output_dir) / "summary.txt") << summary_.table;
  if (failure_) std::rethrow_exception(failure_);
  return summary_;
}

// The window's pass calibrates over the window (and stops there); the whole log's has its
// offsets from that pass, so no start-up calibration.
void OfflineEstimation::ScheduleOffsetWindow() {
  estimator::EstimationSchedule& schedule = setup_.schedule;
  schedule.ft_offset_calibration_samples = 0;
  if (pass_ != Pass::kOffsetWindow) return;
  const auto [from, to] = *o_.ft_offset_window;
  schedule.ft_offset_calibration_start = from;
  schedule.ft_offset_calibration_samples =
      WindowSamples(from, to, setup_.period, sampling_.times.back() - sampling_.times.front());
  schedule.ft_offset_calibration_contact_subgraphs = WindowContactSubgraphs(model_, o_.window_contacts, urdf_);
}

// --base-link-switch: a model and loop per switch, the link assumed fixed changed.
void OfflineEstimation::MakeSwitchLoops() {
  double last = 0;
  for (const auto& [from, link] : o_.base_link_switches) {
    if (!(from > last))
      throw robot::InputError("--base-link-switch: " + robot::NumberText(from) + ":" + link +
                              ": expected times that increase from after 0 s");
    if (!FixedBaseKinematics(o_, described_))
      throw robot::InputError("--base-link-switch: expected kinematics from a fixed link, not --fixed-base=false");
    last = from;
    OfflineOptions with_link = o_;
    with_link.base_link = link;
    try {
      switch_models_.push_back(MakeOfflineModel(with_link, robot_, described_));
    } catch (const robot::InputError& e) {
      throw robot::InputError("--base-link-switch " + robot::NumberText(from) + ":" + link + ": " + e.what());
    }
    switch_loops_.push_back(
        std::make_unique<estimator::EstimationLoop>(*switch_models_.back(), setup_.settings, setup_.schedule));
  }
}

// Every loop on the row's measurements (their differentiators alike), the one whose link is fixed
// at this time published; returns whether it publishes.
bool OfflineEstimation::UpdateLoops(double time_since_start) {
  active_ = loop_.get();
  for (size_t k = 0; k < switch_loops_.size(); ++k) {
    switch_loops_[k]->input() = loop_->input();
    if (time_since_start >= o_.base_link_switches[k].first - 1e-9) active_ = switch_loops_[k].get();
  }
  bool published = loop_->Update(time_since_start);
  for (const auto& l : switch_loops_) {
    const bool p = l->Update(time_since_start);
    if (l.get() == active_) published = p;
  }
  return published;
}

// The main pass; a stop or an error after the header leaves the files complete to the last row.
void OfflineEstimation::ReadLog() {
  try {
    recording::ReadCsvRows(o_.sensors_csv, [&](const std::vector<std::string>& f, long line) {
      if (o_.stop && o_.stop->load()) throw StopReading{};
      if (pass_ == Pass::kOffsetWindow && active_ && active_->ft_offset_calibration()->done()) throw WindowDone{};
      if (line == 1) {
        columns_.Find(f, o_.sensors_csv, setup_.imu_has_angular_acceleration);
        if (!o_.reference_prefix.empty()) FindReferenceColumns(f);
        run_log_ = std::make_unique<recording::RunLog>(o_.output_dir, recording::LogFormat::kCsv, "",
                                                       std::vector<std::string>{});
        recorder_ = std::make_unique<recording::EstimateRecorder>(*run_log_, model_);
        return;
      }
      ReadRow(f, line);
    });
    if (next_skin_ < skin_.size())
      throw std::runtime_error(skin_csv_ + ": line " + std::to_string(skin_[next_skin_].line) +
                               ": time: " + std::to_string(skin_[next_skin_].time) + " s is after the last row of " +
                               o_.sensors_csv);
  } catch (const WindowDone&) {
  } catch (const StopReading&) {
    stopped_ = "stopped by a signal after line " + std::to_string(last_line_) + " of " + o_.sensors_csv;
  } catch (const std::exception& e) {
    if (!recorder_) throw;  // nothing written yet: the error alone
    stopped_ = std::string("stopped by an error after line ") + std::to_string(last_line_) + ": " + e.what();
    failure_ = std::current_exception();
  }
}

void OfflineEstimation::ReadRow(const std::vector<std::string>& f, long line) {
  if (f.size() != columns_.fields)
    throw std::runtime_error(o_.sensors_csv + ": line " + std::to_string(line) + ": expected " +
                             std::to_string(columns_.fields) + " fields like the header, got " +
                             std::to_string(f.size()));
  const double t = ParseNumber(f[columns_.time], o_.sensors_csv, line, "time");
  if (!(t > last_time_))
    throw std::runtime_error(o_.sensors_csv + ": line " + std::to_string(line) + ": time: expected increasing times");
  const long row = log_rows_++;
  if (row == 0) first_time_ = t;
  last_time_ = t;
  FillMeasurements(f, line, t);
  last_line_ = line;
  last_read_time_ = t;
  ++rows_read_;
  if (!loop_->IsDue(row)) return;  // between the run's estimator updates
  bool published = false;          // not while the F/T offsets are calibrated, as in the run
  try {
    published = UpdateLoops(t - first_time_);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(o_.sensors_csv + ": line " + std::to_string(line) + ": " + e.what());
  }
  CountInputFlags(t);
  if (!published) return;
  const estimator::WholeBodyEstimator& estimator = active_->estimator();
  recorder_->Record(t, estimator.measurements(), estimator.data());
  if (o_.plots) plots_->Add(summary_.rows, t, estimator.measurements(), estimator.data());
  GradeFtPrediction(t);
  if (reference_) CompareWithReference(f, line);
  ++summary_.rows;
}

// The input checks' flags of this update (a sensor's NaN in the log, a reading at the full scale),
// per channel: F/T sensors, then joints, then the IMU.
void OfflineEstimation::CountInputFlags(double t) {
  const estimator::InputFlags& flags = active_->estimator().data().input_flags;
  if (flagged_.empty()) flagged_.assign(flags.ft.size() + flags.joints.size() + 1, 0);
  size_t k = 0;
  bool any = false;
  auto count = [&](estimator::InputFlag f) {
    const bool flagged = f != estimator::InputFlag::kValid;
    flagged_[k++] += flagged;
    any = any || flagged;
  };
  for (estimator::InputFlag f : flags.ft) count(f);
  for (estimator::InputFlag f : flags.joints) count(f);
  count(flags.imu);
  if (any && first_flag_time_ < 0) first_flag_time_ = t;
}

// Today's front end, when the run had it (low_pass_front_end.h), or empty.
std::string OfflineEstimation::FrontEndLine() const {
  const estimator::EstimatorSettings& settings = setup_.settings;
  if (settings.front_end != estimator::EstimatorSettings::FrontEnd::kWholeBodyDynamics) return "";
  const estimator::LowPassFrontEndSettings& lp = settings.low_pass;
  return "front end: wholeBodyDynamics' low-pass filters, F/T " + robot::NumberText(lp.ft_cutoff) + " Hz, IMU " +
         robot::NumberText(lp.imu_cutoff) + " Hz, joint velocities " + robot::NumberText(lp.joint_velocity_cutoff) +
         " Hz, joint accelerations " +
         (lp.use_joint_acceleration ? robot::NumberText(lp.joint_acceleration_cutoff) + " Hz" : std::string("zero")) +
         " (as the run's)\n";
}

// "input flags: ft.l_arm_ft at 3 updates, ... from t = ... s", or empty.
std::string OfflineEstimation::InputFlagsLine() const {
  std::string channels;
  for (size_t k = 0; k < flagged_.size(); ++k) {
    if (flagged_[k] == 0) continue;
    const size_t sensors = model_.ft_sensors().size(), joints = model_.joint_names().size();
    const std::string name = k < sensors            ? "ft." + model_.ft_sensors()[k].name
                             : k < sensors + joints ? "encoder." + model_.joint_names()[k - sensors]
                                                    : std::string("imu");
    channels += (channels.empty() ? "" : ", ") + name + " at " + std::to_string(flagged_[k]) + " updates";
  }
  if (channels.empty()) return "";
  return "input flags: " + channels + ", the first at t = " + robot::NumberText(first_flag_time_) +
         " s (not finite or at the full scale: not used, estimator/input_checks.h)\n";
}

// --ft-offsets: <sensor>: {force, torque}, each sensor one of the model's.
void OfflineEstimation::ReadFtOffsets() {
  ft_offsets_.assign(model_.ft_sensors().size(), spatial::Wrench{});
  if (o_.ft_offsets.empty()) return;
  const YAML::Node root =
      robot::LoadYamlFile(o_.ft_offsets, "F/T offsets: <sensor>: {force: [x, y, z], torque: [x, y, z]}");
  if (!root.IsMap()) throw robot::InputError(o_.ft_offsets + ": document: expected a map <sensor>: {force, torque}");
  robot::Fields f(root, o_.ft_offsets, "");
  for (const auto& kv : root) {
    const std::string sensor = kv.first.as<std::string>();
    int i = -1;
    for (size_t k = 0; k < model_.ft_sensors().size(); ++k)
      if (model_.ft_sensors()[k].name == sensor) i = static_cast<int>(k);
    if (i < 0) f.Fail(sensor, "unknown F/T sensor in " + urdf_);
    robot::Fields s(kv.second, o_.ft_offsets, sensor);
    ft_offsets_[i].force = s.Vector3("force", Eigen::Vector3d::Zero());
    ft_offsets_[i].torque = s.Vector3("torque", Eigen::Vector3d::Zero());
    s.RejectUnknown();
  }
}

// The log's columns <prefix><joint>, one per joint that has one; none is an error.
void OfflineEstimation::FindReferenceColumns(const std::vector<std::string>& header) {
  std::vector<std::string> joints;
  for (int j = 0; j < model_.num_joints(); ++j)
    for (size_t c = 0; c < header.size(); ++c)
      if (recording::ColumnQuantity(header[c]) == o_.reference_prefix + model_.joint_names()[j]) {
        reference_columns_.emplace_back(j, static_cast<int>(c));
        joints.push_back(model_.joint_names()[j]);
      }
  if (joints.empty())
    throw std::runtime_error(o_.sensors_csv + ": header: no column '" + o_.reference_prefix + "<joint>' for any of " +
                             std::to_string(model_.num_joints()) + " joints (--reference-prefix)");
  reference_ = std::make_unique<ReferenceComparison>(joints);
  estimate_row_.resize(joints.size());
  reference_row_.resize(joints.size());
}

void OfflineEstimation::CompareWithReference(const std::vector<std::string>& f, long line) {
  const estimator::EogData& data = active_->estimator().data();
  for (size_t k = 0; k < reference_columns_.size(); ++k) {
    const auto [joint, column] = reference_columns_[k];
    estimate_row_[k] = data.joint_torques(joint);
    reference_row_[k] = ParseNumber(f[column], o_.sensors_csv, line, o_.reference_prefix + model_.joint_names()[joint]);
  }
  reference_->Add(estimate_row_, reference_row_);
}

// Per joint: the estimated torque against the log's own, with the lag that best aligns them
// (searched over +-0.5 s).
// The streams the estimator used that never changed over the log: a joint not logged, a sensor
// that is off, a fake stream put in its place. The IMU's only where it gave the kinematics.
std::string OfflineEstimation::ConstantStreamWarnings() const {
  if (rows_read_ < 2) return "";
  std::vector<const LogColumns::Column*> used;
  for (const auto& c : columns_.q) used.push_back(&c);
  for (const auto& c : columns_.ft) used.push_back(&c);
  if (!FixedBaseKinematics(o_, described_))
    for (size_t k = 0; k < 6; ++k) used.push_back(&columns_.imu[k]);
  std::ostringstream w;
  for (const LogColumns::Column* c : used)
    if (c->min == c->max)
      w << "warning: " << c->quantity << " is constant over the log (" << robot::NumberText(c->min)
        << "): a stream not logged or stood in for, a sensor that is off, or a joint held still\n";
  return w.str();
}

std::string OfflineEstimation::ReferenceTable() const {
  if (!reference_) return "";
  const double period = setup_.period;
  std::ostringstream t;
  t << "joint torques against the log's " << o_.reference_prefix << "* columns [N m]\n"
    << "joint                   RMS      corr   RMS-mean   best lag [s]  corr there  samples\n";
  for (const ReferenceAgreement& a : reference_->Agreements(std::lround(0.5 / period))) {
    char row[200];
    std::snprintf(row, sizeof row, "%-20s %8.4f %8.4f %10.4f %14.3f %11.4f %8ld\n", a.joint.c_str(), a.rms,
                  a.correlation, a.rms_centred, a.best_lag * period, a.best_correlation, a.samples);
    t << row;
  }
  return t.str();
}

// The row's encoders, F/T readings, IMU and the skin contacts within half a sample of it.
void OfflineEstimation::FillMeasurements(const std::vector<std::string>& f, long line, double t) {
  auto value = [&](LogColumns::Column& c) {
    const double x = ParseNumber(f[c.index], o_.sensors_csv, line, c.quantity, true);
    c.min = std::min(c.min, x), c.max = std::max(c.max, x);  // for the constant-stream warning
    return x;
  };
  estimator::EogMeasurements& in = loop_->input();
  for (size_t j = 0; j < columns_.q.size(); ++j) in.q(j) = value(columns_.q[j]);
  auto& ft = columns_.ft;
  for (size_t i = 0; i < model_.ft_sensors().size(); ++i) {
    in.ft[i].force << value(ft[6 * i]), value(ft[6 * i + 1]), value(ft[6 * i + 2]);
    in.ft[i].torque << value(ft[6 * i + 3]), value(ft[6 * i + 4]), value(ft[6 * i + 5]);
    in.ft[i].force -= ft_offsets_[i].force;  // --ft-offsets (zero without)
    in.ft[i].torque -= ft_offsets_[i].torque;
  }
  auto& imu = columns_.imu;
  in.imu_angular_velocity << value(imu[0]), value(imu[1]), value(imu[2]);
  in.imu_linear_acceleration << value(imu[3]), value(imu[4]), value(imu[5]);
  if (setup_.imu_has_angular_acceleration) in.imu_angular_acceleration << value(imu[6]), value(imu[7]), value(imu[8]);
  in.contacts.clear();
  const double dt = sampling_.dt;
  for (; next_skin_ < skin_.size() && skin_[next_skin_].time <= t + dt / 2; ++next_skin_) {
    const SkinRow& c = skin_[next_skin_];
    if (c.time < t - dt / 2)
      throw std::runtime_error(skin_csv_ + ": line " + std::to_string(c.line) + ": time: " + std::to_string(c.time) +
                               " s matches no row of " + o_.sensors_csv + " (within half a sample)");
    in.contacts.push_back({c.link, c.centroid});
  }
}

// Table 4.1 from the log alone: predicted minus measured where the skin feels nothing.
void OfflineEstimation::GradeFtPrediction(double t) {
  const estimator::WholeBodyEstimator& estimator = active_->estimator();
  const estimator::EogMeasurements& in = estimator.measurements();
  for (size_t i = 0; i < model_.ft_sensors().size() && t - first_time_ >= grading_start_ - 1e-9; ++i) {
    const std::vector<int>& beyond = model_.ft_sensors()[i].subgraphs_beyond;
    if (std::any_of(beyond.begin(), beyond.end(), [&](int g) { return estimator.data().subgraphs[g].contact; }))
      continue;
    const estimator::InputFlags& flags = estimator.data().input_flags;
    if (flags.ft[i] != estimator::InputFlag::kValid || flags.all_flagged) continue;  // not read
    Eigen::Matrix<double, 6, 1> e;
    e << estimator.data().predicted_ft[i].force - in.ft[i].force,
        estimator.data().predicted_ft[i].torque - in.ft[i].torque;
    prediction_[i].Add(e);
  }
}

void OfflineEstimation::NoteStop() {
  if (stopped_.empty()) return;
  std::ostringstream at;
  at << " (" << rows_read_ << " rows read, " << summary_.rows << " estimated";
  if (rows_read_ > 0) at << ", up to t = " << last_read_time_ << " s";
  at << ")";
  stopped_ += at.str();
}

// Completes estimates*.csv; false when none was begun. A file that cannot be written is an error
// here, unless the log has failed already (then it joins the STOPPED line).
bool OfflineEstimation::CloseEstimates() {
  if (!recorder_) return false;
  try {
    recorder_->Close();
  } catch (const std::exception& e) {
    if (!failure_) throw;
    stopped_ += std::string("; ") + e.what();
  }
  recorder_.reset();
  return true;
}

// The plots, and the summary's line about them.
std::string OfflineEstimation::DrawOfflinePlots() {
  try {
    const plots::PlotScript plots = plots::WriteRunPlots(o_.output_dir, model_, plots_->Selection(), plots_->streams,
                                                         plots_->estimates, /*with_truth=*/false);
    plots::DrawPlots(plots);
    summary_.plots = plots.pngs;
    return "plots: " + (fs::path(o_.output_dir) / "plots").string() + "/ (gnuplot script plots.gp)\n";
  } catch (const std::runtime_error& e) {
    return std::string("plots: not drawn: ") + e.what() + "\n";
  }
}

std::string OfflineEstimation::SummaryTable(bool wrote_estimates, const std::string& plots_line) const {
  const estimator::EstimatorSettings& settings = setup_.settings;
  const estimator::EstimationSchedule& schedule = setup_.schedule;
  std::vector<std::string> names;
  for (const auto& s : model_.ft_sensors()) names.push_back(s.name);
  std::ostringstream table;
  const bool fixed_base = FixedBaseKinematics(o_, described_);
  table << "offline estimation of " << o_.sensors_csv << "\n"
        << rows_read_ << " rows over " << summary_.duration << " s (every " << sampling_.dt << " s), " << summary_.rows
        << " estimates (every " << setup_.period << " s"
        << (loop_->ft_offset_calibration()
                ? ", F/T offsets calibrated over " + std::to_string(schedule.ft_offset_calibration_samples) +
                      " samples from t = " + robot::NumberText(first_time_ + schedule.ft_offset_calibration_start) +
                      " s"
                : std::string())
        << "); model " << urdf_ << "; kinematics from "
        << (!fixed_base
                ? std::string("the IMU")
                : "the fixed " + std::string(o_.base_link.empty() ? "base link" : "link " + o_.base_link) +
                      SwitchesText(o_.base_link_switches) + ", gravity " + robot::NumberText(o_.gravity_in_base.x()) +
                      " " + robot::NumberText(o_.gravity_in_base.y()) + " " +
                      robot::NumberText(o_.gravity_in_base.z()) + " m/s^2 in its frame")
        << "; IMU angular acceleration "
        << (setup_.imu_has_angular_acceleration ? "from the log" : "differentiated from the gyro") << "\n";
  table << "sensors: "
        << (described_                  ? "as " + described_->source + " describes them"
            : o_.use_sensor_description ? std::string("offline mode's defaults (no sensors.yaml beside the log)")
                                        : std::string("offline mode's defaults (--no-sensors-yaml)"))
        << (o_.encoder_ticks_per_revolution || o_.gyro_sigma || o_.imu_has_angular_acceleration || o_.window_search ||
                    o_.fixed_base_kinematics
                ? ", with the options given"
                : "")
        << ": encoders " << setup_.encoder_ticks << " ticks/rev (0: unquantised), gyro sigma " << setup_.gyro_sigma
        << " rad/s; differentiator windows " << settings.joint_velocity.max_window << "/"
        << settings.joint_acceleration.max_window << "/" << settings.imu_angular_acceleration.max_window
        << " samples, thresholds " << settings.joint_velocity.threshold << "/" << settings.joint_acceleration.threshold
        << " rad, " << settings.imu_angular_acceleration.threshold << " rad/s, "
        << (setup_.search == estimator::AdaptiveWindowSettings::Search::kIcub ? "iCub's" : "the full")
        << " window search; Table 4.1 graded from t = " << first_time_ + grading_start_ << " s\n"
        << FrontEndLine();
  if (o_.log_start_stamp)
    table << "time 0 is the log's time stamp " << std::fixed << std::setprecision(6) << *o_.log_start_stamp
          << std::defaultfloat << std::setprecision(6) << " s\n";
  if (!offsets_note_.empty()) table << offsets_note_ << "\n";
  for (const std::string& u : setup_.unlike_the_run) table << "unlike the run's estimator: " << u << "\n";
  if (!stopped_.empty()) table << "STOPPED: " << stopped_ << "\n";
  table << ConstantStreamWarnings() << InputFlagsLine();
  table << grading::FormatPredictionErrorTable(robot_, names, prediction_);
  table << ReferenceTable();
  if (wrote_estimates) table << "estimates: " << summary_.estimates_csv << "\n";
  table << plots_line;
  return table.str();
}

OfflineSummary Estimate(const OfflineOptions& o, const robot::RobotConfig& robot, const estimator::EogModel& model,
                        const std::optional<recording::SensorLogDescription>& described) {
  if (!o.ft_offset_window) return OfflineEstimation(o, robot, model, described).Run();
  if (!o.ft_offsets.empty())
    throw robot::InputError("--ft-offsets-window: expected either it or --ft-offsets " + o.ft_offsets + ", not both");
  OfflineOptions window = o;  // the first pass: over the window only, nothing drawn or graded
  window.output_dir = (fs::path(o.output_dir) / "ft_offset_window").string();
  window.plots = false;
  window.reference_prefix.clear();
  OfflineEstimation first(window, robot, model, described, Pass::kOffsetWindow);
  const OfflineSummary first_summary = first.Run();
  fs::remove_all(window.output_dir);
  if (!first_summary.stopped.empty()) return first_summary;
  if (!first.loop().ft_offset_calibration()->done())
    throw std::runtime_error(o.sensors_csv + ": --ft-offsets-window: the log ends before the window's updates do");
  OfflineOptions whole = o;
  whole.ft_offsets = (fs::path(o.output_dir) / "ft_offsets.yaml").string();
  const std::string note = WriteWindowOffsets(o, model, first.loop(), whole.ft_offsets);
  return OfflineEstimation(whole, robot, model, described, Pass::kEstimate, note).Run();
}

}  // namespace
}  // namespace forcesim::scenarios::offline