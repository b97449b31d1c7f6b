#include "scenarios/app/runner.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "models/robot_config/yaml_fields.h"
#include "scenarios/observers/experiments/contact_detection_observer.h"
#include "scenarios/observers/experiments/control_observer.h"
#include "scenarios/observers/experiments/external_ft_observer.h"
#include "scenarios/observers/experiments/limb_contact_observer.h"
#include "scenarios/observers/experiments/stiffness_observer.h"
#include "scenarios/observers/grading/fault_grading_observer.h"
#include "scenarios/observers/grading/grading_observer.h"
#include "scenarios/observers/grading/input_flags_observer.h"
#include "scenarios/observers/grading/sensor_statistics_observer.h"
#include "scenarios/observers/plots/gnuplot_jobs.h"
#include "scenarios/observers/plots/plot_observer.h"
#include "scenarios/observers/recording/csv_observer.h"
#include "scenarios/observers/recording/csv_writer.h"
#include "scenarios/observers/recording/input_flags_recorder.h"
#include "scenarios/observers/recording/progress_observer.h"
#include "scenarios/observers/recording/run_log.h"
#include "scenarios/observers/video/video_observer.h"

namespace forcesim::scenarios::app {

observer::RunSummary StepToTheEnd(session::Session& session, const std::vector<observer::RunObserver*>& observers,
                                  const std::atomic<bool>* stop) {
  observer::RunSummary summary;
  auto at = [&] {
    std::ostringstream t;
    t << "at t = " << session.tick() * session.timestep() << " s (" << session.tick() << " of " << session.num_ticks()
      << " ticks)";
    return t.str();
  };
  while (!session.finished()) {
    if (stop && stop->load()) {
      summary.stopped = "stopped by a signal " + at();
      break;
    }
    try {
      session.Step();
    } catch (const std::exception& e) {
      summary.stopped = "stopped by an error " + at() + ": " + e.what();
      summary.failure = std::current_exception();
      break;
    }
    for (observer::RunObserver* o : observers) o->OnTick(session);
  }
  return summary;
}

void FinishObservers(const session::Session& session, const std::vector<observer::RunObserver*>& observers,
                     observer::RunSummary& summary) {
  for (observer::RunObserver* o : observers) {
    if (summary.stopped.empty()) {
      o->Finish(session, summary);
      continue;
    }
    try {  // a short run may leave an observer nothing to draw: the stop's reason comes first
      o->Finish(session, summary);
    } catch (const std::exception& e) {
      summary.stopped += std::string("; an output could not be finished: ") + e.what();
    }
  }
  summary.ticks = session.tick();
  summary.simulated_seconds = session.tick() * session.timestep();
  summary.simulation_wall_seconds = session.physics_wall_seconds();
}

observer::RunSummary RunSession(session::Session& session, const std::vector<observer::RunObserver*>& observers,
                                const std::atomic<bool>* stop) {
  const auto start = std::chrono::steady_clock::now();
  observer::RunSummary summary = StepToTheEnd(session, observers, stop);
  FinishObservers(session, observers, summary);
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

namespace {

// What an earlier run of the same name left in `dir`, removed so that a run with fewer outputs
// (--no-video, --no-csv, no motors) leaves none of them beside its own: the files a run writes, by
// name (RunOutputFileNames), and the PNG and data files of plots/. Other files are left alone.
void RemoveEarlierRunOutputs(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const std::string& name : RunOutputFileNames()) fs::remove(dir / name, ec);
  const fs::path plots = dir / "plots";
  if (!fs::is_directory(plots, ec)) return;
  std::vector<fs::path> old;
  for (const auto& entry : fs::directory_iterator(plots, ec)) {
    const fs::path ext = entry.path().extension();
    if (entry.is_regular_file(ec) && (ext == ".png" || ext == ".csv" || ext == ".dat")) old.push_back(entry.path());
  }
  for (const fs::path& p : old) fs::remove(p, ec);
}

}  // namespace

const std::vector<std::string>& RunOutputFileNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {
        // streams (observers/csv_observer.cc, run_recorder.cc) and the optional observers' files
        "sensors.csv",
        "sensors.yaml",
        "run.mat",
        "skin.csv",
        "truth.csv",
        "truth_contacts.csv",
        "truth_external_wrenches.csv",
        "truth_joint_wrenches.csv",
        "truth_motors.csv",
        "estimates.csv",
        "estimates_joint_wrenches.csv",
        "estimates_contact_forces.csv",
        "grading.csv",
        "controllers.csv",
        "external_ft.csv",
        "contact_detection.csv",
        "limb_contacts.csv",
        "stiffness.csv",
        "metrics.csv",
        "summary.txt",
        "video.mp4"};
    for (const char* script : {"plots", "control_plots", "external_ft_plots", "joint_torque_sensor_plots",
                               "contact_detection_plots", "limb_contact_plots", "stiffness_plots"}) {
      n.push_back(std::string(script) + ".gp");  // gnuplot's scripts and their logs (gnuplot_jobs.h)
      n.push_back(std::string(script) + ".log");
    }
    return n;
  }();
  return names;
}

namespace {

// The scenario behind a run, inside its MAT log: the file's text (or the built-in default's) and
// the --set overrides applied to it.
void DescribeRun(const session::Session& session, recording::RunLog& log) {
  if (!log.mat()) return;
  const config::Scenario& scenario = session.scenario();
  std::string text = config::DefaultScenarioText(), overrides;
  if (std::filesystem::is_regular_file(scenario.source)) {
    std::ifstream in(scenario.source);
    std::stringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  for (const config::ScenarioOverride& o : scenario.overrides) overrides += o.path + " = " + o.value + "\n";
  log.AddDescription("scenario_source", scenario.source);
  log.AddDescription("scenario", text);
  log.AddDescription("overrides", overrides);
}

// The observers a run asks for, in the order they must see each tick: grading before the files
// that record its truth; the observers that draw plots before the CSV files, so that gnuplot
// draws (on `plot_jobs`, in the background) while the CSV writers finish (the plots read files of
// their own). The PNGs and the plots' lines therefore come last in the summary's files and footer.
std::vector<std::unique_ptr<observer::RunObserver>> MakeObservers(const session::Session& session,
                                                                  const RunOptions& options,
                                                                  const std::string& output_dir,
                                                                  plots::GnuplotJobs& plot_jobs) {
  const config::Scenario& scenario = session.scenario();
  const bool csv = options.csv && scenario.output.csv;
  const bool plots = csv && options.plots;
  const std::string csv_dir = csv ? output_dir : std::string();
  std::vector<std::unique_ptr<observer::RunObserver>> owned;
  auto add = [&](std::unique_ptr<observer::RunObserver> o) {
    owned.push_back(std::move(o));
    return owned.back().get();
  };
  std::unique_ptr<recording::RunLogObserver> log_owner;
  recording::RunLog* log = nullptr;
  if (csv) {
    log_owner = std::make_unique<recording::RunLogObserver>(
        std::make_unique<recording::RunLog>(output_dir, scenario.output.format, scenario.robot.name,
                                            session.layout().joint_names, scenario.output.mat_deflate));
    log = &log_owner->log();
    DescribeRun(session, *log);
  }
  add(std::make_unique<grading::SensorStatisticsObserver>(session));
  grading::GradingObserver* grading = nullptr;
  if (session.has_estimator())
    grading = static_cast<grading::GradingObserver*>(add(std::make_unique<grading::GradingObserver>(session)));
  if (session.has_estimator()) add(std::make_unique<grading::InputFlagsObserver>(session));
  if (session.contact_detector())
    add(std::make_unique<experiments::ContactDetectionObserver>(session, csv_dir, plots, &plot_jobs, log));
  if (grading && plots) add(std::make_unique<plots::PlotObserver>(session, output_dir, *grading, &plot_jobs));
  if (!scenario.controllers.empty())
    add(std::make_unique<experiments::ControlObserver>(session, csv_dir, scenario.output.csv_every_ticks, plots,
                                                       &plot_jobs, log));
  if (grading && !scenario.faults.empty()) add(std::make_unique<grading::FaultGradingObserver>(session, *grading));
  auto stiffness = std::make_unique<experiments::StiffnessObserver>(session, csv_dir, plots, &plot_jobs);
  if (!stiffness->empty()) add(std::move(stiffness));
  if (scenario.external_ft && session.has_estimator())
    add(std::make_unique<experiments::ExternalFtObserver>(session, csv_dir, plots, &plot_jobs, log));
  if (scenario.output.limb_contacts && session.has_estimator())
    add(std::make_unique<experiments::LimbContactObserver>(session, csv_dir, plots, &plot_jobs, log));
  if (log && session.has_estimator() && !scenario.faults.empty())
    add(std::make_unique<recording::InputFlagsRecorder>(session, output_dir, log));
  if (log)
    add(std::make_unique<recording::CsvObserver>(session, *log, output_dir, scenario.output.csv_every_ticks, grading));
  if (options.video && scenario.output.video.enabled) add(std::make_unique<video::VideoObserver>(session, output_dir));
  if (options.progress) add(std::make_unique<recording::ProgressObserver>(*options.progress));
  if (log_owner) add(std::move(log_owner));  // last: completes run.mat after every table
  return owned;
}

// "fault           ft.l_arm_ft.force.z saturation 25 from 1 s for 0.5 s", one line per fault.
std::string SensorFaultLines(const std::vector<sim::SensorFault>& faults) {
  std::ostringstream lines;
  for (const sim::SensorFault& f : faults) {
    lines << "fault           " << f.channel << " " << sim::SensorFaultKindNames()[static_cast<int>(f.kind)];
    if (f.kind == sim::SensorFault::Kind::kBurstLoss) lines << " " << f.lost << " of " << f.of << " frames";
    if (f.magnitude != 0) lines << " " << robot::NumberText(f.magnitude);
    lines << " from " << robot::NumberText(f.start) << " s"
          << (std::isinf(f.duration) ? std::string(" to the end") : " for " + robot::NumberText(f.duration) + " s")
          << "\n";
  }
  return lines.str();
}

// The summary's table: the run's header lines, then what the observers added.
std::string SummaryTable(const session::Session& session, const observer::RunSummary& summary, bool csv, bool video) {
  const config::Scenario& scenario = session.scenario();
  std::ostringstream table;
  table << std::fixed;
  table << "scenario        " << scenario.name << "  (" << scenario.source << ")\n";
  table << "scene           " << scenario.scene_file << "\n";
  table << "robot           " << scenario.robot.name << " (" << scenario.robot.source << ")\n";
  for (const config::ScenarioOverride& o : scenario.overrides)
    table << "--set           " << o.path << " = " << o.value << "\n";
  table << "noise           " << scenario.noise_preset << " (seed " << scenario.noise.seed << ")\n";
  table << SensorFaultLines(scenario.faults);
  table << std::setprecision(3) << "simulated       " << summary.simulated_seconds << " s in " << summary.ticks
        << " ticks of " << session.timestep() * 1e3 << " ms\n";
  table << "controllers    ";
  for (size_t i = 0; i < scenario.controllers.size(); ++i) {
    const config::ControllerSettings& c = scenario.controllers[i];
    table << (i ? "; " : " ") << c.law << " (";
    for (size_t g = 0; g < c.groups.size(); ++g) table << (g ? ", " : "") << c.groups[g];
    table << ") every " << std::setprecision(0) << c.setup.period * 1e3 << " ms";
  }
  table << "\n";
  table << std::setprecision(1) << "real-time factor " << summary.simulated_seconds / summary.simulation_wall_seconds
        << "x (simulation + sensors + truth), " << summary.simulated_seconds / summary.wall_seconds << "x (whole run"
        << (session.has_estimator() ? ", estimator" : "") << (csv ? ", CSV" : "") << (video ? ", video" : "") << ")\n";
  if (!summary.stopped.empty()) table << "STOPPED         " << summary.stopped << "\n";
  table << summary.header_lines << summary.sections << "\n"
        << summary.footer_lines << "output          " << summary.output_dir << "\n";
  return table.str();
}

// summary.txt and metrics.csv (what a sweep collects: the observers' numbers and the run's own).
void WriteSummaryFiles(observer::RunSummary& summary) {
  std::ofstream(summary.output_dir + "/summary.txt") << summary.table;
  summary.files.push_back(summary.output_dir + "/summary.txt");
  summary.metrics.emplace_back("run.real_time_factor", summary.simulated_seconds / summary.simulation_wall_seconds);
  summary.metrics.emplace_back("run.completed", summary.stopped.empty() ? 1.0 : 0.0);
  summary.metrics.emplace_back("run.noise_seed", static_cast<double>(summary.noise_seed));  // to rerun it
  recording::CsvWriter metrics(summary.output_dir + "/metrics.csv", {"metric", "value"});
  for (const auto& [name, value] : summary.metrics) metrics.Add(name).Add(value).EndRow();
  metrics.Close();
  summary.files.push_back(summary.output_dir + "/metrics.csv");
}

}  // namespace

RunRecording::RunRecording(const session::Session& session, const RunOptions& options,
                           std::chrono::steady_clock::time_point wall_start)
    : session_(session),
      options_(options),
      output_dir_((std::filesystem::path(options.output_root) / session.scenario().name).string()),
      wall_start_(wall_start) {
  std::filesystem::create_directories(output_dir_);
  RemoveEarlierRunOutputs(output_dir_);
  owned_ = MakeObservers(session, options, output_dir_, plot_jobs_);
  for (const auto& o : owned_) observers_.push_back(o.get());
}

RunRecording::~RunRecording() = default;

void RunRecording::OnTick() {
  for (observer::RunObserver* o : observers_) o->OnTick(session_);
}

observer::RunSummary RunRecording::Finish(observer::RunSummary summary) {
  FinishObservers(session_, observers_, summary);
  plot_jobs_.Finish(summary);
  const config::Scenario& scenario = session_.scenario();
  const bool csv = options_.csv && scenario.output.csv;
  const bool video = options_.video && scenario.output.video.enabled;
  // A signal after the last tick, while the files and plots were finished (a terminal's Ctrl-C
  // also reaches gnuplot, which is in its process group), is a stop as well.
  if (summary.stopped.empty() && options_.stop && options_.stop->load())
    summary.stopped =
        std::string("stopped by a signal after the simulation's last tick, while its outputs were finished") +
        (csv ? " (the CSV files are complete; see the plots' lines for what was not drawn)" : "");
  summary.output_dir = output_dir_;
  summary.noise_seed = scenario.noise.seed;
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
  summary.table = SummaryTable(session_, summary, csv, video);
  WriteSummaryFiles(summary);
  if (summary.failure) std::rethrow_exception(summary.failure);
  return summary;
}

observer::RunSummary RunScenario(const config::Scenario& scenario, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  session::Session session(scenario);  // first: a scenario its models reject leaves no folder behind
  RunRecording recording(session, options, wall_start);
  return recording.Finish(StepToTheEnd(session, recording.observers(), options.stop));
}

}  // namespace forcesim::scenarios::app