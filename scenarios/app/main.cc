// icub_forcesim_run: runs a scenario headless and writes its streams, summary and video.
#include <CLI/CLI.hpp>
#include <atomic>
#include <charconv>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>

#include "scenarios/app/runner.h"
#include "scenarios/app/sweep.h"
#include "scenarios/config/scenario.h"
#include "scenarios/offline/offline_estimation.h"
#include "scenarios/offline/yarp_dumper_log.h"
#include "sim/files.h"
#include "sim/robot_layout.h"

namespace {
// Ctrl-C or a scheduler's SIGTERM: the run ends after the current tick, its files complete and its
// summary saying so.
std::atomic<bool> stop_requested{false};
extern "C" void RequestStop(int) { stop_requested = true; }
}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, RequestStop);  // from the start: a signal while loading stops before the first tick
  std::signal(SIGTERM, RequestStop);
  using namespace forcesim::scenarios;
  CLI::App app{
      "icub_forcesim_run: simulate the MuJoCo iCub at 1 kHz on a scenario and record what its\n"
      "sensors read (proximal F/T, head IMU, encoders, skin) beside the simulator's ground truth.\n\n"
      "Without a scenario file it runs the built-in default: the fixed-base iCub moves its left\n"
      "arm while its left hand is pushed (see --print-default). A run writes into\n"
      "<output>/<scenario name>/: sensors.csv, skin.csv, truth*.csv (headers give quantity,\n"
      "unit and frame), summary.txt and video.mp4 (off-screen, green arrows = true external\n"
      "forces, orange arrows = estimated ones, red dots = contact points), with the estimator's\n"
      "estimates.csv and error tables. Scenario format: scenarios/README.md.\n\n"
      "With --offline it runs only the estimator on a recorded sensor log in the format of\n"
      "sensors.csv (+ skin.csv), from the simulator or the real robot, and writes estimates.csv\n"
      "and the thesis' Table 4.1 (predicted minus measured F/T) into <output>/offline/. Given a\n"
      "folder instead, it reads iCub's own yarpdatadumper logs through --yarp-mapping."};
  std::string scenario_file;
  std::string output = "runs";
  bool no_video = false, no_csv = false, no_plots = false, quiet = false, print_default = false;
  double duration = 0;
  auto* scenario_option =
      app.add_option("scenario", scenario_file, "scenario YAML file (default: the built-in scenario)");
  auto* output_option = app.add_option(
      "-o,--output", output,
      "folder that receives <scenario name>/ (default: runs; with --sweep or --collect: the sweep file's output)");
  // CLI11's PositiveNumber lets NaN through (every comparison with it is false) and names DBL_MAX in full
  const CLI::Validator positive_seconds(
      [](std::string& text) -> std::string {
        double value = 0;
        const char* begin = text.data() + (!text.empty() && text[0] == '+');  // from_chars takes no '+'
        const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), value);
        if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value) || !(value > 0))
          return "expected a positive, finite number of seconds, got '" + text + "'";
        return "";
      },
      "SECONDS > 0");
  auto* duration_option =
      app.add_option("--duration", duration, "override the scenario duration [s]")->check(positive_seconds);
  std::string sweep_file, collect_file;
  auto* sweep_option =
      app.add_option(
             "--sweep", sweep_file,
             "print one runner command per point of a sweep file's grid (pipe them to bash, GNU parallel or a Slurm "
             "array; see README 'Sweeps')")
          ->check(CLI::ExistingFile)
          ->group("Sweeps");
  auto* collect_option =
      app.add_option("--collect", collect_file, "collect the runs of a sweep file into <output>/sweep.csv and its plot")
          ->check(CLI::ExistingFile)
          ->group("Sweeps");
  std::vector<std::string> sets;
  auto* set_option = app.add_option(
      "--set", sets,
      "override one scenario field before it is read, field=YAML value (repeatable), e.g. "
      "--set controllers[0].gains.stiffness=17.2 --set 'noise={preset: realistic, seed: 3}' --set name=run_3");
  app.add_flag("--no-video", no_video, "skip the MP4 (faster)");
  app.add_flag("--no-csv", no_csv, "skip the CSV streams (and the plots)");
  app.add_flag("--no-plots", no_plots, "skip the PNG plots");
  app.add_flag("-q,--quiet", quiet, "no progress lines");
  app.add_flag("--print-default", print_default, "print the built-in default scenario and exit");
  forcesim::scenarios::OfflineOptions offline;
  auto* offline_option =
      app.add_option("--offline", offline.sensors_csv,
                     "estimate from this sensor log: a sensors.csv file, or a folder of yarpdatadumper port folders "
                     "(iCub's own logs, read through --yarp-mapping)")
          ->check(CLI::ExistingPath)
          ->excludes(scenario_option)
          ->excludes(duration_option)
          ->group("Offline estimation");
  std::string yarp_mapping = forcesim::scenarios::DefaultYarpMappingFile();
  app.add_option("--yarp-mapping", yarp_mapping,
                 "what each yarpdatadumper folder holds (default: models/icub/yarp_dumper.yaml, the 2011 iCub's ports)")
      ->check(CLI::ExistingFile)
      ->needs(offline_option)
      ->group("Offline estimation");
  app.add_option("--skin", offline.skin_csv, "skin log (skin.csv format; default: skin.csv next to the sensor log)")
      ->check(CLI::ExistingFile)
      ->needs(offline_option)
      ->group("Offline estimation");
  app.add_option("--robot", offline.robot_config,
                 "robot configuration (robot.yaml: F/T labels, IMU frame, default contacts, estimator URDF; default: "
                 "the project iCub's)")
      ->check(CLI::ExistingFile)
      ->needs(offline_option)
      ->group("Offline estimation");
  app.add_option("--urdf", offline.urdf, "estimator model (default: the robot configuration's estimator_urdf)")
      ->check(CLI::ExistingFile)
      ->needs(offline_option)
      ->group("Offline estimation");
  // Sensor settings: each given one overrides the log's sensors.yaml (written by a run beside its
  // sensors.csv); without either, the defaults below.
  std::string sensor_description;
  auto* description_option =
      app.add_option("--sensors-yaml", sensor_description,
                     "what stands behind the log: sensors, the run's estimator settings (default: sensors.yaml beside "
                     "the log, as a run writes it; the options below override it)")
          ->check(CLI::ExistingFile)
          ->needs(offline_option)
          ->group("Offline estimation");
  bool no_description = false;
  app.add_flag("--no-sensors-yaml", no_description, "ignore a sensors.yaml beside the log")
      ->excludes(description_option)
      ->needs(offline_option)
      ->group("Offline estimation");
  bool fixed_base = false, imu_angular_acceleration = false;
  int encoder_ticks = 0;
  double gyro_sigma = 0;
  auto* fixed_base_option =
      app.add_flag("--fixed-base", fixed_base,
                   "kinematics from a fixed base with gravity -z in the configuration's base link "
                   "(default: from the IMU; =false to override sensors.yaml)")
          ->needs(offline_option)
          ->group("Offline estimation");
  auto* imu_option = app.add_flag("--imu-angular-acceleration", imu_angular_acceleration,
                                  "use the log's IMU angular acceleration (default: differentiate the gyro; =false to "
                                  "override sensors.yaml)")
                         ->needs(offline_option)
                         ->group("Offline estimation");
  auto* ticks_option = app.add_option("--encoder-ticks", encoder_ticks,
                                      "encoder ticks per joint revolution, sets the differentiators' threshold (0: "
                                      "unquantised; default 200000)")
                           ->check(CLI::NonNegativeNumber)
                           ->needs(offline_option)
                           ->group("Offline estimation");
  auto* gyro_option = app.add_option("--gyro-sigma", gyro_sigma, "gyro noise [rad/s] (default 0.0055)")
                          ->check(CLI::NonNegativeNumber)
                          ->needs(offline_option)
                          ->group("Offline estimation");
  std::string window_search = "icub";
  auto* search_option = app.add_option("--window-search", window_search,
                                       "the differentiators' window search: full (every window each sample) or icub "
                                       "(iCub's ctrlLib, +-1 sample per sample; default, as the robot)")
                            ->check(CLI::IsMember({"full", "icub"}))
                            ->needs(offline_option)
                            ->group("Offline estimation");
  // one job per call: a sweep's commands, its collection, an offline estimation or a run
  sweep_option->excludes(collect_option)
      ->excludes(offline_option)
      ->excludes(scenario_option)
      ->excludes(duration_option)
      ->excludes(set_option);
  collect_option->excludes(offline_option)->excludes(scenario_option)->excludes(duration_option)->excludes(set_option);
  offline_option->excludes(set_option);
  CLI11_PARSE(app, argc, argv);
  offline.sensor_description = sensor_description;
  offline.use_sensor_description = !no_description;
  if (fixed_base_option->count()) offline.fixed_base_kinematics = fixed_base;
  if (imu_option->count()) offline.imu_has_angular_acceleration = imu_angular_acceleration;
  if (ticks_option->count()) offline.encoder_ticks_per_revolution = encoder_ticks;
  if (gyro_option->count()) offline.gyro_sigma = gyro_sigma;
  if (search_option->count())
    offline.window_search = window_search == "icub" ? forcesim::estimator::AdaptiveWindowSettings::Search::kIcub
                                                    : forcesim::estimator::AdaptiveWindowSettings::Search::kFull;

  if (print_default) {
    std::cout << DefaultScenarioText();
    return 0;
  }
  try {
    if (!sweep_file.empty()) {
      Sweep sweep = LoadSweepFile(sweep_file);
      if (output_option->count()) sweep.output = output;
      for (const std::string& command : SweepCommands(sweep, argv[0])) std::cout << command << "\n";
      return 0;
    }
    if (!collect_file.empty()) {
      Sweep sweep = LoadSweepFile(collect_file, /*check_points=*/false);  // the runs ran
      if (output_option->count()) sweep.output = output;
      const SweepCollection c = CollectSweep(sweep);
      std::cout << "sweep table     " << c.csv << "\n";
      if (!c.plot.empty()) std::cout << "sweep plot      " << c.plot << "\n";
      if (!c.map.empty()) std::cout << "sweep map       " << c.map << "\n";
      for (const std::string& m : c.missing) std::cout << "not run         " << m << " (no metrics.csv)\n";
      return c.missing.empty() ? 0 : 4;
    }
    if (!offline.sensors_csv.empty()) {
      offline.output_dir = output + "/offline";
      offline.plots = !no_plots;
      if (forcesim::IsDirectory(offline.sensors_csv)) {  // iCub's own logs: to sensors.csv first
        const auto log = forcesim::scenarios::ConvertYarpDumperLog(offline.sensors_csv, yarp_mapping,
                                                                   offline.output_dir + "/sensors.csv");
        std::cout << "yarp log        " << offline.sensors_csv << " -> " << log.sensors_csv << " (" << log.rows
                  << " rows, mapping " << yarp_mapping << ")\n";
        offline.sensors_csv = log.sensors_csv;
      }
      offline.stop = &stop_requested;
      const forcesim::scenarios::OfflineSummary summary = RunOfflineEstimation(offline);
      std::cout << summary.table;
      return summary.stopped.empty() ? 0 : 130;
    }
    std::vector<ScenarioOverride> overrides;
    for (const std::string& assignment : sets) overrides.push_back(ParseScenarioOverride(assignment));
    Scenario scenario = scenario_file.empty() ? DefaultScenario(overrides) : LoadScenarioFile(scenario_file, overrides);
    scenario.overrides = overrides;
    if (duration_option->count()) scenario.duration = duration;
    RunOptions options;
    options.output_root = output;
    options.video = !no_video;
    options.csv = !no_csv;
    options.plots = !no_plots;
    options.progress = quiet ? nullptr : &std::cerr;
    options.stop = &stop_requested;
    const RunSummary summary = RunScenario(scenario, options);
    std::cout << summary.table;
    if (!summary.stopped.empty()) return 130;
  } catch (const forcesim::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const forcesim::sim::SimError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
