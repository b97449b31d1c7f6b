#include "scenarios/offline/offline_estimation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "estimator/estimation_loop.h"
#include "models/robot_config/robot_config.h"
#include "models/robot_config/yaml_fields.h"
#include "scenarios/observers/grading/estimate_grading.h"
#include "scenarios/observers/grading/grading_observer.h"
#include "scenarios/observers/plots/plot_decimation.h"
#include "scenarios/observers/plots/run_plots.h"
#include "scenarios/observers/recording/csv_reader.h"
#include "scenarios/observers/recording/run_recorder.h"
#include "scenarios/observers/recording/sensor_log_description.h"
#include "scenarios/session/estimator_bridge.h"
#include "sim/files.h"

namespace forcesim::scenarios {
namespace {

namespace fs = std::filesystem;

double ParseNumber(const std::string& text, const std::string& file, long line, const std::string& column) {
  double value = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  const auto result = std::from_chars(begin, end, value);
  if (result.ec != std::errc() || result.ptr != end || !std::isfinite(value))
    throw std::runtime_error(file + ": line " + std::to_string(line) + ": " + column +
                             ": expected a finite number, got '" + text + "'");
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
                           "estimates_contact_forces.csv", "plots.gp", "plots.log"}) {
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

// The description of the log: the one named, else sensors.yaml beside the log if there is one.
std::optional<SensorLogDescription> FindSensorLogDescription(const OfflineOptions& o) {
  if (!o.use_sensor_description) return std::nullopt;
  if (!o.sensor_description.empty()) return LoadSensorLogDescription(o.sensor_description);
  const std::string beside = (fs::path(o.sensors_csv).parent_path() / "sensors.yaml").string();
  if (!IsRegularFile(beside)) return std::nullopt;
  return LoadSensorLogDescription(beside);
}

bool FixedBaseKinematics(const OfflineOptions& o, const std::optional<SensorLogDescription>& d) {
  if (o.fixed_base_kinematics) return *o.fixed_base_kinematics;
  return d && d->estimator && d->estimator->fixed_base_kinematics;
}

// Thrown out of the row callback when a stop is requested.
struct StopReading {};

struct SkinRow {
  int link;
  Eigen::Vector3d centroid;
  double time;
  long line;
};

// The estimation itself, with the log's description (if any) already read.
OfflineSummary Estimate(const OfflineOptions& o, const robot::RobotConfig& robot, const estimator::EogModel& model,
                        const std::optional<SensorLogDescription>& described);

}  // namespace

OfflineSummary RunOfflineEstimation(const OfflineOptions& o) {
  const robot::RobotConfig robot =
      robot::LoadRobotConfig(o.robot_config.empty() ? robot::DefaultRobotConfigFile() : o.robot_config);
  const std::string urdf = o.urdf.empty() ? robot.estimator_urdf : o.urdf;
  const std::optional<SensorLogDescription> described = FindSensorLogDescription(o);  // its own errors
  const RobotDescription description = LoadRobotDescription(urdf);
  std::unique_ptr<estimator::EogModel> model;
  try {
    model = std::make_unique<estimator::EogModel>(
        description, robot::EstimatorOptions(robot, FixedBaseKinematics(o, described), o.gravity_in_base));
  } catch (const std::exception& e) {  // a URDF that loads but lacks the robot's frames
    throw std::runtime_error((o.urdf.empty() ? "estimator_urdf " : "--urdf ") + urdf + ": " + e.what() +
                             "; expected a model with the frames that " + robot.source +
                             " names (F/T sensors, IMU, default contacts)");
  }
  return Estimate(o, robot, *model, described);
}

OfflineSummary RunOfflineEstimation(const OfflineOptions& o, const robot::RobotConfig& robot,
                                    const estimator::EogModel& model) {
  return Estimate(o, robot, model, FindSensorLogDescription(o));
}

namespace {

OfflineSummary Estimate(const OfflineOptions& o, const robot::RobotConfig& robot, const estimator::EogModel& model,
                        const std::optional<SensorLogDescription>& described) {
  const std::string urdf = o.urdf.empty() ? robot.estimator_urdf : o.urdf;
  RemoveEarlierOutputs(o.output_dir, {o.sensors_csv, o.skin_csv});

  // The sample time, from the time column: the differentiators need uniform sampling.
  std::vector<double> times;
  int time_index = -1;
  ReadCsvRows(o.sensors_csv, [&](const std::vector<std::string>& f, long line) {
    if (line == 1) {
      for (size_t i = 0; i < f.size(); ++i)
        if (ColumnQuantity(f[i]) == "time") time_index = static_cast<int>(i);
      if (time_index < 0) throw std::runtime_error(o.sensors_csv + ": header: missing column 'time'");
      return;
    }
    if (time_index >= static_cast<int>(f.size())) return;  // reported with the row in the main pass
    times.push_back(ParseNumber(f[time_index], o.sensors_csv, line, "time"));
  });
  if (times.size() < 2) throw std::runtime_error(o.sensors_csv + ": document: expected a header and at least two rows");
  std::vector<double> steps;
  for (size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1]))
      throw std::runtime_error(o.sensors_csv + ": line " + std::to_string(i + 2) + ": time: expected increasing times");
    steps.push_back(times[i] - times[i - 1]);
  }
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  // on a nanosecond grid: printed times such as 0.049 differ from k * 0.001 in the last bits
  const double dt = std::round(sorted[sorted.size() / 2] * 1e9) / 1e9;
  for (size_t i = 0; i < steps.size(); ++i)
    if (std::abs(steps[i] - dt) > 0.1 * dt)
      throw std::runtime_error(o.sensors_csv + ": line " + std::to_string(i + 3) +
                               ": time: expected uniform sampling every " + std::to_string(dt) +
                               " s (the differentiators need it), got a step of " + std::to_string(steps[i]) +
                               " s; resample the log");
  // The estimator's settings: each from the options, else the log's description, else the
  // default; what the run's estimator did and this one cannot is listed in the summary.
  const SensorLogDescription::Estimator* run = described && described->estimator ? &*described->estimator : nullptr;
  const int encoder_ticks =
      o.encoder_ticks_per_revolution.value_or(described ? described->encoder_ticks_per_revolution : 200000);
  const bool imu_has_angular_acceleration =
      o.imu_has_angular_acceleration.value_or(described && described->imu_angular_acceleration);
  const double gyro_sigma = o.gyro_sigma.value_or(described ? described->gyro_sigma : 0.0055);
  std::vector<std::string> unlike_the_run;  // what the run's estimator did that this one does not
  // The run's estimator period, in rows of the log: the estimate of every k-th row from the first.
  long rows_per_estimate = 1;
  if (run) {
    rows_per_estimate = std::max(1L, std::lround(run->period / dt));
    if (std::abs(rows_per_estimate * dt - run->period) > 1e-9) {
      unlike_the_run.push_back("it ran every " + NumberText(run->period) + " s, not a multiple of the log's " +
                               NumberText(dt) + " s: this one estimates every row");
      rows_per_estimate = 1;
    }
  }
  const double estimator_period = rows_per_estimate * dt;
  estimator::EstimatorSettings settings =
      estimator::EstimatorSettings::ForSensors(encoder_ticks, described ? described->encoder_sigma : 0,
                                               imu_has_angular_acceleration, gyro_sigma, estimator_period);
  estimator::EstimationSchedule schedule;  // the run's period and F/T offset calibration, when it had them
  schedule.period_samples = rows_per_estimate;
  if (run) {
    settings.joint_velocity.max_window = run->velocity_window;
    settings.joint_acceleration.max_window = run->acceleration_window;
    settings.imu_angular_acceleration.max_window = run->imu_window;
    if (!o.encoder_ticks_per_revolution) {  // as the run set them (a scenario may have chosen them)
      settings.joint_velocity.threshold = run->velocity_threshold;
      settings.joint_acceleration.threshold = run->acceleration_threshold;
    }
    if (!o.gyro_sigma) settings.imu_angular_acceleration.threshold = run->imu_threshold;
    schedule.ft_offset_calibration_samples = run->ft_offset_calibration_samples;
    schedule.ft_offset_calibration_start = run->ft_offset_calibration_start;
    if (run->joint_positions != "joint_encoders")
      unlike_the_run.push_back("it read the joint angles from " + run->joint_positions +
                               ", the log has the joint encoders'");
    if (run->exact_derivatives) unlike_the_run.push_back("it had the simulator's exact dq and ddq");
  }
  if (described && std::abs(described->sample_time - dt) > 1e-9)
    unlike_the_run.push_back(described->source + " gives a sample time of " + NumberText(described->sample_time) +
                             " s, the log's rows are " + NumberText(dt) + " s apart");
  const estimator::AdaptiveWindowSettings::Search search =
      o.window_search.value_or(run ? run->window_search : estimator::AdaptiveWindowSettings::Search::kIcub);
  settings.SetWindowSearch(search);
  estimator::EstimationLoop loop(model, settings, schedule);
  const estimator::WholeBodyEstimator& estimator = loop.estimator();
  // Table 4.1 from when the longest window has filled, as a run grades (observers/grading_observer.h)
  const int longest_window = std::max({settings.joint_velocity.max_window, settings.joint_acceleration.max_window,
                                       settings.imu_angular_acceleration.max_window});
  const double grading_start = std::max(kGradingStart, longest_window * estimator_period);

  // Skin contacts in time order; each row joins the sensor row within half a sample of it.
  std::vector<SkinRow> skin;
  const std::string skin_csv =
      !o.skin_csv.empty() ? o.skin_csv : (fs::path(o.sensors_csv).parent_path() / "skin.csv").string();
  if (!o.skin_csv.empty() || IsRegularFile(skin_csv)) {
    ReadCsvRows(skin_csv, [&](const std::vector<std::string>& f, long line) {
      if (line == 1) return;
      if (f.size() != 6)
        throw std::runtime_error(skin_csv + ": line " + std::to_string(line) +
                                 ": expected 6 fields (time, link, centroid x y z, points)");
      const int link = model.FindLink(f[1]);
      if (link < 0)
        throw std::runtime_error(skin_csv + ": line " + std::to_string(line) + ": link: unknown link '" + f[1] +
                                 "' in " + urdf);
      const double t = ParseNumber(f[0], skin_csv, line, "time");
      if (!skin.empty() && t < skin.back().time)
        throw std::runtime_error(skin_csv + ": line " + std::to_string(line) + ": time: expected non-decreasing times");
      skin.push_back({link,
                      {ParseNumber(f[2], skin_csv, line, "centroid.x"), ParseNumber(f[3], skin_csv, line, "centroid.y"),
                       ParseNumber(f[4], skin_csv, line, "centroid.z")},
                      t,
                      line});
    });
  }

  // Column of every quantity the estimator needs, found by name in the header.
  struct Column {
    std::string quantity;
    int index = -1;
  };
  std::vector<Column> q_columns, ft_columns, imu_columns;
  for (const auto& j : model.joint_names()) q_columns.push_back({"q." + j});
  for (const auto& s : model.ft_sensors())
    for (const char* part : {"force", "torque"})
      for (const char* axis : {"x", "y", "z"}) ft_columns.push_back({"ft." + s.name + "." + part + "." + axis});
  for (const char* part : {"angular_velocity", "linear_acceleration", "angular_acceleration"})
    for (const char* axis : {"x", "y", "z"}) imu_columns.push_back({std::string("imu.") + part + "." + axis});
  int time_column = -1;

  fs::create_directories(o.output_dir);
  std::unique_ptr<EstimateRecorder> recorder;
  std::vector<SixAxisStatistics> prediction(model.ft_sensors().size());
  OfflineSummary summary;
  double first_time = 0, last_time = -1e300;
  long log_rows = 0;  // data rows begun (the index of the next one)
  size_t next_skin = 0;
  size_t expected_fields = 0;

  // The plots' series (run_plots.h), without the truth: NaN where a run has it.
  constexpr long kMaxPlotRows = 2000;
  const long plot_ticks = MinMaxDecimator::TicksPerBucket(
      (static_cast<long>(times.size()) + rows_per_estimate - 1) / rows_per_estimate, kMaxPlotRows);
  MinMaxDecimator plot_streams(static_cast<int>(RunPlotStreamColumns(model).size()), plot_ticks);
  MinMaxDecimator plot_estimates(static_cast<int>(RunPlotEstimateColumns(model).size()), plot_ticks);
  std::vector<double> stream_row(plot_streams.num_series()), estimate_row(plot_estimates.num_series());
  std::vector<double> torque_min(model.num_joints(), 1e300), torque_max(model.num_joints(), -1e300);
  std::vector<bool> subgraph_touched(model.subgraphs().size(), false);

  long last_line = 0;          // of the last row read whole (estimated or not)
  double last_read_time = 0;   // its time
  long rows_read = 0;          // rows read whole
  std::string stopped;         // why the log was not read to its end
  std::exception_ptr failure;  // rethrown once the files and summary are written
  try {
    ReadCsvRows(o.sensors_csv, [&](const std::vector<std::string>& f, long line) {
      if (o.stop && o.stop->load()) throw StopReading{};
      if (line == 1) {
        std::map<std::string, int> by_quantity;
        for (size_t i = 0; i < f.size(); ++i) {
          const auto [it, added] = by_quantity.emplace(ColumnQuantity(f[i]), static_cast<int>(i));
          if (!added)  // which one the estimator should read is not known
            throw std::runtime_error(o.sensors_csv + ": header: column '" + it->first + "' appears twice (columns " +
                                     std::to_string(it->second + 1) + " and " + std::to_string(i + 1) +
                                     "); expected each quantity once");
        }
        auto find = [&](Column& c, bool required) {
          const auto it = by_quantity.find(c.quantity);
          if (it != by_quantity.end()) c.index = it->second;
          if (c.index < 0 && required)
            throw std::runtime_error(o.sensors_csv + ": header: missing column '" + c.quantity +
                                     "' (expected the columns of the runner's sensors.csv)");
        };
        Column time{"time"};
        find(time, true);
        time_column = time.index;
        for (auto& c : q_columns) find(c, true);
        for (auto& c : ft_columns) find(c, true);
        for (size_t k = 0; k < imu_columns.size(); ++k) find(imu_columns[k], k < 6 || imu_has_angular_acceleration);
        expected_fields = f.size();
        recorder = std::make_unique<EstimateRecorder>(o.output_dir, model);
        return;
      }
      if (f.size() != expected_fields)
        throw std::runtime_error(o.sensors_csv + ": line " + std::to_string(line) + ": expected " +
                                 std::to_string(expected_fields) + " fields like the header, got " +
                                 std::to_string(f.size()));
      auto value = [&](const Column& c) { return ParseNumber(f[c.index], o.sensors_csv, line, c.quantity); };
      const double t = ParseNumber(f[time_column], o.sensors_csv, line, "time");
      if (!(t > last_time))
        throw std::runtime_error(o.sensors_csv + ": line " + std::to_string(line) +
                                 ": time: expected increasing times");
      const long row = log_rows++;
      if (row == 0) first_time = t;
      last_time = t;

      estimator::EogMeasurements& in = loop.input();
      for (size_t j = 0; j < q_columns.size(); ++j) in.q(j) = value(q_columns[j]);
      for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
        in.ft[i].force << value(ft_columns[6 * i]), value(ft_columns[6 * i + 1]), value(ft_columns[6 * i + 2]);
        in.ft[i].torque << value(ft_columns[6 * i + 3]), value(ft_columns[6 * i + 4]), value(ft_columns[6 * i + 5]);
      }
      in.imu_angular_velocity << value(imu_columns[0]), value(imu_columns[1]), value(imu_columns[2]);
      in.imu_linear_acceleration << value(imu_columns[3]), value(imu_columns[4]), value(imu_columns[5]);
      if (imu_has_angular_acceleration)
        in.imu_angular_acceleration << value(imu_columns[6]), value(imu_columns[7]), value(imu_columns[8]);
      in.contacts.clear();
      for (; next_skin < skin.size() && skin[next_skin].time <= t + dt / 2; ++next_skin) {
        const SkinRow& c = skin[next_skin];
        if (c.time < t - dt / 2)
          throw std::runtime_error(skin_csv + ": line " + std::to_string(c.line) + ": time: " + std::to_string(c.time) +
                                   " s matches no row of " + o.sensors_csv + " (within half a sample)");
        in.contacts.push_back({c.link, c.centroid});
      }
      last_line = line;
      last_read_time = t;
      ++rows_read;
      if (!loop.IsDue(row)) return;  // between the run's estimator updates
      bool published = false;  // not while the F/T offsets are calibrated, as in the run
      try {
        published = loop.Update(t - first_time);
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(o.sensors_csv + ": line " + std::to_string(line) + ": " + e.what());
      }
      if (!published) return;
      recorder->Record(t, estimator.measurements(), estimator.data());
      if (o.plots) {
        const estimator::EogData& e = estimator.data();
        size_t k = 0;
        for (const auto& w : in.ft)
          for (int a = 0; a < 3; ++a) stream_row[k++] = w.force(a);
        for (int j = 0; j < model.num_joints(); ++j) stream_row[k++] = std::nan("");  // no truth
        plot_streams.Add(summary.rows, t, stream_row.data());
        RunPlotEstimateRow(e, nullptr, nullptr, estimate_row);  // no truth
        for (int j = 0; j < model.num_joints(); ++j) {
          torque_min[j] = std::min(torque_min[j], e.joint_torques(j));
          torque_max[j] = std::max(torque_max[j], e.joint_torques(j));
        }
        for (size_t g = 0; g < e.subgraphs.size(); ++g)
          subgraph_touched[g] = subgraph_touched[g] || e.subgraphs[g].num_contacts > 0;
        plot_estimates.Add(summary.rows, t, estimate_row.data());
      }

      // Table 4.1 from the log alone: predicted minus measured where the skin feels nothing.
      for (size_t i = 0; i < model.ft_sensors().size() && t - first_time >= grading_start - 1e-9; ++i) {
        if (estimator.data().subgraphs[model.ft_sensors()[i].child_subgraph].contact) continue;
        Eigen::Matrix<double, 6, 1> e;
        e << estimator.data().predicted_ft[i].force - in.ft[i].force,
            estimator.data().predicted_ft[i].torque - in.ft[i].torque;
        prediction[i].Add(e);
      }
      ++summary.rows;
    });
    if (next_skin < skin.size())
      throw std::runtime_error(skin_csv + ": line " + std::to_string(skin[next_skin].line) + ": time: " +
                               std::to_string(skin[next_skin].time) + " s is after the last row of " + o.sensors_csv);
  } catch (const StopReading&) {
    stopped = "stopped by a signal after line " + std::to_string(last_line) + " of " + o.sensors_csv;
  } catch (const std::exception& e) {
    if (!recorder) throw;  // nothing written yet: the error alone
    stopped = std::string("stopped by an error after line ") + std::to_string(last_line) + ": " + e.what();
    failure = std::current_exception();
  }
  if (!stopped.empty()) {
    std::ostringstream at;
    at << " (" << rows_read << " rows read, " << summary.rows << " estimated";
    if (rows_read > 0) at << ", up to t = " << last_read_time << " s";
    at << ")";
    stopped += at.str();
  }
  const bool wrote_estimates = recorder != nullptr;
  if (recorder) {
    try {
      recorder->Close();  // a file that could not be written is an error here
    } catch (const std::exception& e) {
      if (!failure) throw;
      stopped += std::string("; ") + e.what();
    }
    recorder.reset();
  }
  summary.stopped = stopped;

  summary.duration = rows_read ? last_read_time - first_time : 0;
  std::string plots_line;
  if (o.plots && summary.rows > 0) {
    // As a run's plots: the six joints whose (estimated) torque varies most, every touched sub-graph.
    PlotSelection selection;
    std::vector<int> order(model.num_joints());
    for (int j = 0; j < model.num_joints(); ++j) order[j] = j;
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return torque_max[a] - torque_min[a] > torque_max[b] - torque_min[b]; });
    selection.joints.assign(order.begin(), order.begin() + std::min<size_t>(6, order.size()));
    for (size_t g = 0; g < subgraph_touched.size(); ++g)
      if (subgraph_touched[g]) selection.subgraphs.push_back(static_cast<int>(g));
    try {
      const PlotScript plots =
          WriteRunPlots(o.output_dir, model, selection, plot_streams, plot_estimates, /*with_truth=*/false);
      DrawPlots(plots);
      summary.plots = plots.pngs;
      plots_line = "plots: " + (fs::path(o.output_dir) / "plots").string() + "/ (gnuplot script plots.gp)\n";
    } catch (const std::runtime_error& e) {
      plots_line = std::string("plots: not drawn: ") + e.what() + "\n";
    }
  }
  if (wrote_estimates) summary.estimates_csv = (fs::path(o.output_dir) / "estimates.csv").string();
  std::vector<std::string> names;
  for (const auto& s : model.ft_sensors()) names.push_back(s.name);
  std::ostringstream table;
  const bool fixed_base = FixedBaseKinematics(o, described);
  table << "offline estimation of " << o.sensors_csv << "\n"
        << rows_read << " rows over " << summary.duration << " s (every " << dt << " s), " << summary.rows
        << " estimates (every " << estimator_period << " s"
        << (loop.ft_offset_calibration()
                ? ", F/T offsets calibrated over " + std::to_string(run->ft_offset_calibration_samples) +
                      " samples from t = " + NumberText(first_time + run->ft_offset_calibration_start) + " s"
                : std::string())
        << "); model " << urdf << "; kinematics from " << (fixed_base ? "the fixed base" : "the IMU")
        << "; IMU angular acceleration "
        << (imu_has_angular_acceleration ? "from the log" : "differentiated from the gyro") << "\n";
  table << "sensors: "
        << (described                  ? "as " + described->source + " describes them"
            : o.use_sensor_description ? std::string("offline mode's defaults (no sensors.yaml beside the log)")
                                       : std::string("offline mode's defaults (--no-sensors-yaml)"))
        << (o.encoder_ticks_per_revolution || o.gyro_sigma || o.imu_has_angular_acceleration || o.window_search ||
                    o.fixed_base_kinematics
                ? ", with the options given"
                : "")
        << ": encoders " << encoder_ticks << " ticks/rev (0: unquantised), gyro sigma " << gyro_sigma
        << " rad/s; differentiator windows " << settings.joint_velocity.max_window << "/"
        << settings.joint_acceleration.max_window << "/" << settings.imu_angular_acceleration.max_window
        << " samples, thresholds " << settings.joint_velocity.threshold << "/" << settings.joint_acceleration.threshold
        << " rad, " << settings.imu_angular_acceleration.threshold << " rad/s, "
        << (search == estimator::AdaptiveWindowSettings::Search::kIcub ? "iCub's" : "the full")
        << " window search; Table 4.1 graded from t = " << first_time + grading_start << " s\n";
  for (const std::string& u : unlike_the_run) table << "unlike the run's estimator: " << u << "\n";
  if (!stopped.empty()) table << "STOPPED: " << stopped << "\n";
  table << FormatPredictionErrorTable(robot, names, prediction);
  if (wrote_estimates) table << "estimates: " << summary.estimates_csv << "\n";
  table << plots_line;
  summary.table = table.str();
  if (described) summary.sensor_description = described->source;
  std::ofstream(fs::path(o.output_dir) / "summary.txt") << summary.table;
  if (failure) std::rethrow_exception(failure);
  return summary;
}

}  // namespace
}  // namespace forcesim::scenarios
