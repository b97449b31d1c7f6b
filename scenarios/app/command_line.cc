#include "scenarios/app/command_line.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <optional>

#include "models/robot_config/input_error.h"
#include "scenarios/app/runner.h"
#include "scenarios/app/sweep.h"
#include "scenarios/config/scenario.h"
#include "scenarios/config/scenario_schema.h"
#include "scenarios/offline/mat_log.h"
#include "scenarios/offline/offline_estimation.h"
#include "scenarios/offline/yarp_dumper_log.h"
#include "sim/files.h"
#include "sim/robot_layout.h"

namespace forcesim::scenarios::app {
namespace {

constexpr const char* kProgramDescription =
    "icub_forcesim_run: simulate the MuJoCo iCub at 1 kHz and record what its sensors read (proximal F/T,\n"
    "head IMU, encoders, skin) beside the simulator's ground truth, with the EOG estimator's virtual joint\n"
    "torques and external wrenches graded against that truth (M. Fumagalli's thesis, chapters 3-6).\n\n"
    "  icub_forcesim_run                      the built-in default scenario (= run)\n"
    "  icub_forcesim_run run scenario.yaml    a scenario file (format: scenarios/README.md)\n"
    "  icub_forcesim_run offline sensors.csv  the estimator alone on a recorded log\n"
    "  icub_forcesim_run sweep sweep.yaml     one run command per point of a sweep's grid\n"
    "  icub_forcesim_run collect sweep.yaml   a sweep's runs gathered into sweep.csv\n"
    "  icub_forcesim_run schema               the scenario files' JSON Schema (--markdown: their reference)\n\n"
    "`icub_forcesim_run <subcommand> --help` explains each. The earlier one-flag forms (a scenario file\n"
    "alone, --offline, --sweep, --collect) still work. Exit status: 0 done, 2 bad input (the message names\n"
    "the file, the field and what was expected), 3 the simulation diverged, 4 a collected sweep has runs\n"
    "not run or not completed, 130 stopped by a signal (outputs complete to the last tick), 1 other errors.";

struct RunArguments {
  std::string scenario_file, output = "runs";
  std::vector<std::string> sets;
  std::optional<double> duration;
  bool no_video = false, no_csv = false, no_plots = false, quiet = false, print_default = false;
};

struct OfflineArguments {
  offline::OfflineOptions options;
  std::string output = "runs", yarp_mapping, mat_mapping, window_search = "icub";
  bool no_plots = false, no_description = false, fixed_base = false, imu_angular_acceleration = false;
  int encoder_ticks = 0;
  double gyro_sigma = 0;
  std::vector<double> gravity;        // --gravity: three numbers
  std::vector<double> window;         // --ft-offsets-window: T0 T1
  std::vector<std::string> switches;  // --base-link-switch: T:LINK
  CLI::Option *fixed_base_option = nullptr, *imu_option = nullptr, *ticks_option = nullptr, *gyro_option = nullptr,
              *search_option = nullptr;
};

struct SweepArguments {
  std::string file, output;
  bool all = false;  // sweep: every point, the completed ones too
};

// CLI11's PositiveNumber lets NaN through (every comparison with it is false) and names DBL_MAX in full.
CLI::Validator PositiveSeconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0;
        const char* begin = text.data() + (!text.empty() && text[0] == '+');  // from_chars takes no '+'
        const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), value);
        if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value) || !(value > 0))
          return "expected a positive, finite number of seconds, got '" + text + "'";
        return "";
      },
      "SECONDS > 0");
}

void AddRunCommand(CLI::App& app, RunArguments& a) {
  CLI::App* run = app.add_subcommand("run", "simulate a scenario and record it (the default subcommand)");
  run->footer(
      "Without a file, the built-in scenario: the fixed-base iCub moves its left arm while its left hand is pushed\n"
      "(--print-default shows it). A run writes into <output>/<scenario name>/ its sensor streams (sensors.csv,\n"
      "skin.csv, sensors.yaml), the truth (truth*.csv), the estimates (estimates*.csv), summary.txt with the\n"
      "thesis' error tables, metrics.csv, plots/ and video.mp4 (green arrows: true external forces, orange:\n"
      "estimated, red dots: contacts). Every column header gives quantity, unit and frame; see\n"
      "scenarios/OUTPUTS.md, and scenarios/README.md for the scenario format.");
  run->add_option("scenario", a.scenario_file, "scenario YAML file (default: the built-in scenario)");
  run->add_option("-o,--output", a.output, "folder that receives <scenario name>/ (default: runs)");
  run->add_option("--duration", a.duration, "override the scenario's duration [s]")->check(PositiveSeconds());
  run->add_option("--set", a.sets,
                  "override one scenario field before it is read, field=YAML value (repeatable), e.g. "
                  "--set controllers[0].gains.stiffness=17.2 --set 'noise={preset: realistic, seed: 3}' --set "
                  "name=run_3");
  run->add_flag("--no-video", a.no_video, "skip the MP4 (faster)");
  run->add_flag("--no-csv", a.no_csv, "skip the CSV streams (and the plots)");
  run->add_flag("--no-plots", a.no_plots, "skip the PNG plots");
  run->add_flag("-q,--quiet", a.quiet, "no progress lines");
  run->add_flag("--print-default", a.print_default, "print the built-in default scenario and exit");
}

void AddOfflineInputs(CLI::App& offline, OfflineArguments& a) {
  offline
      .add_option(
          "log", a.options.sensors_csv,
          "the sensor log: a sensors.csv file, a MAT v7.3 file (a run's run.mat, or the lab's "
          "YarpRobotLoggerDevice log through --mat-mapping), or a folder of yarpdatadumper port folders (iCub's "
          "own logs, read through --yarp-mapping)")
      ->required()
      ->check(CLI::ExistingPath);
  offline.add_option("-o,--output", a.output, "folder that receives offline/ (default: runs)");
  offline.add_flag("--no-plots", a.no_plots, "skip the PNG plots");
  offline
      .add_option("--yarp-mapping", a.yarp_mapping,
                  "what each yarpdatadumper folder holds (default: models/icub/yarp_dumper.yaml, the 2011 iCub's "
                  "ports)")
      ->check(CLI::ExistingFile);
  offline
      .add_option("--mat-mapping", a.mat_mapping,
                  "which channels of a MAT log hold the joints, F/T sensors and IMU (default: run.mat's own layout; "
                  "the format is in scenarios/offline/README.md)")
      ->check(CLI::ExistingFile);
  offline.add_option("--skin", a.options.skin_csv, "skin log (skin.csv format; default: skin.csv next to the log)")
      ->check(CLI::ExistingFile);
  offline
      .add_option("--robot", a.options.robot_config,
                  "robot configuration (robot.yaml: F/T labels, IMU frame, default contacts, estimator URDF; "
                  "default: the project iCub's)")
      ->check(CLI::ExistingFile);
  offline.add_option("--urdf", a.options.urdf, "estimator model (default: the robot configuration's estimator_urdf)")
      ->check(CLI::ExistingFile);
}

// Sensor settings: each given one overrides the log's sensors.yaml (written by a run beside its
// sensors.csv); without either, offline mode's defaults.
void AddOfflineSensorSettings(CLI::App& offline, OfflineArguments& a) {
  auto* description =
      offline
          .add_option("--sensors-yaml", a.options.sensor_description,
                      "what stands behind the log: sensors, the run's estimator settings (default: sensors.yaml "
                      "beside the log, as a run writes it; the options below override it)")
          ->check(CLI::ExistingFile);
  offline.add_flag("--no-sensors-yaml", a.no_description, "ignore a sensors.yaml beside the log")
      ->excludes(description);
  a.fixed_base_option = offline.add_flag("--fixed-base", a.fixed_base,
                                         "kinematics from a fixed base with gravity -z in the configuration's base "
                                         "link (default: from the IMU; =false to override sensors.yaml)");
  offline.add_option("--base-link", a.options.base_link,
                     "kinematics from this link assumed fixed (e.g. l_sole for a robot standing "
                     "on its left foot; default: the configuration's base_link); implies "
                     "--fixed-base");
  offline.add_option("--base-link-switch", a.switches,
                     "T:LINK: from T [s from the log's first row] on, this link is the one assumed fixed (the "
                     "standing foot changes; repeat for each change); implies --fixed-base");
  offline
      .add_option("--gravity", a.gravity,
                  "gravity in the fixed link's frame [m/s^2] (default: 0 0 -9.81, the link's z axis up)")
      ->expected(3);
  offline
      .add_option("--ft-offsets", a.options.ft_offsets,
                  "F/T offsets known beforehand, subtracted from every reading (YAML: <sensor>: {force: [x, y, z], "
                  "torque: [x, y, z]}, sensor frame, measured minus true)")
      ->check(CLI::ExistingFile);
  offline
      .add_option("--ft-offsets-window", a.window,
                  "F/T offsets from the log's window T0 T1 [s from its first row], in which the robot touches the "
                  "world only at --window-contacts (written to <output>/offline/ft_offsets.yaml, then the whole log "
                  "estimated with them)")
      ->expected(2);
  offline
      .add_option("--window-contacts", a.options.window_contacts,
                  "the links touching the world during --ft-offsets-window, comma-separated (e.g. l_sole for a "
                  "robot standing on its left foot; default: none)")
      ->delimiter(',');
  offline.add_option("--reference-prefix", a.options.reference_prefix,
                     "grade the estimated joint torques against the log's columns <prefix><joint> (e.g. the robot's "
                     "own estimates): RMS, correlation, RMS without the means, best lag");
  a.imu_option = offline.add_flag("--imu-angular-acceleration", a.imu_angular_acceleration,
                                  "use the log's IMU angular acceleration (default: differentiate the gyro; =false to "
                                  "override sensors.yaml)");
  a.ticks_option = offline
                       .add_option("--encoder-ticks", a.encoder_ticks,
                                   "encoder ticks per joint revolution, sets the differentiators' threshold (0: "
                                   "unquantised; default 200000)")
                       ->check(CLI::NonNegativeNumber);
  a.gyro_option = offline.add_option("--gyro-sigma", a.gyro_sigma, "gyro noise [rad/s] (default 0.0055)")
                      ->check(CLI::NonNegativeNumber);
  a.search_option = offline
                        .add_option("--window-search", a.window_search,
                                    "the differentiators' window search: full (every window each sample) or icub "
                                    "(iCub's ctrlLib, +-1 sample per sample; default, as the robot)")
                        ->check(CLI::IsMember({"full", "icub"}));
}

void AddOfflineCommand(CLI::App& app, OfflineArguments& a) {
  CLI::App* offline = app.add_subcommand("offline", "the estimator alone on a recorded sensor log");
  offline->footer(
      "The log is in the format of a run's sensors.csv (+ skin.csv, sensors.yaml), from the simulator or the real\n"
      "robot; estimates.csv, plots and the thesis' Table 4.1 (predicted minus measured F/T) go to\n"
      "<output>/offline/. Given a folder, it reads iCub's own yarpdatadumper logs through --yarp-mapping;\n"
      "given a MAT v7.3 file, a run's run.mat or (through --mat-mapping) the lab's YarpRobotLoggerDevice log\n"
      "(scenarios/offline/README.md).");
  AddOfflineInputs(*offline, a);
  AddOfflineSensorSettings(*offline, a);
}

void AddSweepCommand(CLI::App& app, const std::string& name, const std::string& description, SweepArguments& a) {
  CLI::App* sweep = app.add_subcommand(name, description);
  sweep->add_option("sweep", a.file, "sweep YAML file (its format: scenarios/EXPERIMENTS.md, 'Sweeps')")
      ->required()
      ->check(CLI::ExistingFile);
  sweep->add_option("-o,--output", a.output, "folder of the sweep's runs (default: the sweep file's output)");
  if (name == "sweep")
    sweep->add_flag("--all", a.all,
                    "every point's command (default: only the points whose metrics.csv does not say the run "
                    "completed, so that printing the commands again resumes a sweep)");
}

int Run(const RunArguments& a, const std::atomic<bool>& stop) {
  if (a.print_default) {
    std::cout << config::DefaultScenarioText();
    return 0;
  }
  std::vector<config::ScenarioOverride> overrides;
  for (const std::string& assignment : a.sets) overrides.push_back(config::ParseScenarioOverride(assignment));
  config::Scenario scenario = a.scenario_file.empty() ? config::DefaultScenario(overrides)
                                                      : config::LoadScenarioFile(a.scenario_file, overrides);
  scenario.overrides = overrides;
  if (a.duration) scenario.duration = *a.duration;
  RunOptions options;
  options.output_root = a.output;
  options.video = !a.no_video;
  options.csv = !a.no_csv;
  options.plots = !a.no_plots;
  options.progress = a.quiet ? nullptr : &std::cerr;
  options.stop = &stop;
  const observer::RunSummary summary = RunScenario(scenario, options);
  std::cout << summary.table;
  return summary.stopped.empty() ? 0 : 130;
}

int Offline(OfflineArguments& a, const std::atomic<bool>& stop) {
  offline::OfflineOptions& o = a.options;
  o.use_sensor_description = !a.no_description;
  if (a.fixed_base_option->count()) o.fixed_base_kinematics = a.fixed_base;
  for (const std::string& entry : a.switches) {
    const size_t colon = entry.find(':');
    char* end = nullptr;
    const double from = colon == std::string::npos ? 0 : std::strtod(entry.c_str(), &end);
    if (colon == std::string::npos || end != entry.c_str() + colon || !std::isfinite(from) || colon + 1 == entry.size())
      throw robot::InputError("--base-link-switch: " + entry + ": expected T:LINK, e.g. 12.5:r_sole");
    o.base_link_switches.emplace_back(from, entry.substr(colon + 1));
  }
  if (a.window.size() == 2) o.ft_offset_window = std::make_pair(a.window[0], a.window[1]);
  if (!o.window_contacts.empty() && !o.ft_offset_window)
    throw robot::InputError("--window-contacts: expected only with --ft-offsets-window");
  if (a.gravity.size() == 3) o.gravity_in_base = Eigen::Vector3d(a.gravity[0], a.gravity[1], a.gravity[2]);
  if (a.imu_option->count()) o.imu_has_angular_acceleration = a.imu_angular_acceleration;
  if (a.ticks_option->count()) o.encoder_ticks_per_revolution = a.encoder_ticks;
  if (a.gyro_option->count()) o.gyro_sigma = a.gyro_sigma;
  if (a.search_option->count())
    o.window_search = a.window_search == "icub" ? estimator::AdaptiveWindowSettings::Search::kIcub
                                                : estimator::AdaptiveWindowSettings::Search::kFull;
  o.output_dir = a.output + "/offline";
  o.plots = !a.no_plots;
  if (sim::IsDirectory(o.sensors_csv)) {  // iCub's own logs: to sensors.csv first
    const std::string mapping = a.yarp_mapping.empty() ? offline::DefaultYarpMappingFile() : a.yarp_mapping;
    const offline::YarpLogConversion log =
        offline::ConvertYarpDumperLog(o.sensors_csv, mapping, o.output_dir + "/sensors.csv");
    offline::CheckKinematicSource(log, !o.base_link.empty() || o.fixed_base_kinematics.value_or(false));
    std::cout << "yarp log        " << o.sensors_csv << " -> " << log.sensors_csv << " (" << log.rows
              << " rows, mapping " << mapping << (log.has_imu ? "" : "; no IMU: its columns are zeros") << ")\n";
    for (const auto& [file, lines] : log.skipped_stamps)
      std::cout << "                " << file << ": " << lines
                << " lines left out (time stamp repeated or going back)\n";
    for (const auto& [file, lines] : log.invalid_samples)
      std::cout << "                " << file << ": " << lines << " lines left out (flagged [fail] by the board)\n";
    if (!log.constants.empty())
      std::cout << "                " << log.constants.size()
                << " joints not logged, held at the mapping's constants\n";
    o.sensors_csv = log.sensors_csv;
    o.log_start_stamp = log.start_stamp;
  }
  if (offline::IsMatV73File(o.sensors_csv)) {  // a MAT log: to sensors.csv (and skin.csv, sensors.yaml) first
    const offline::MatLogConversion log = offline::ConvertMatLog(o.sensors_csv, a.mat_mapping, o.output_dir);
    std::cout << "MAT log         " << o.sensors_csv << " -> " << log.sensors_csv << " (" << log.rows << " rows"
              << (a.mat_mapping.empty() ? ", run.mat's layout" : ", mapping " + a.mat_mapping) << ")\n";
    o.sensors_csv = log.sensors_csv;
  }
  o.stop = &stop;
  const offline::OfflineSummary summary = offline::RunOfflineEstimation(o);
  std::cout << summary.table;
  return summary.stopped.empty() ? 0 : 130;
}

int PrintSweepCommands(const SweepArguments& a, const std::string& program) {
  Sweep sweep = LoadSweepFile(a.file);
  if (!a.output.empty()) sweep.output = a.output;
  int skipped = 0;
  for (const std::string& command : SweepCommands(sweep, program, !a.all, &skipped)) std::cout << command << "\n";
  if (skipped > 0)
    std::cerr << "sweep: " << skipped << " point(s) already completed in " << sweep.output
              << ", left out (--all: every point)\n";
  return 0;
}

int Collect(const SweepArguments& a) {
  Sweep sweep = LoadSweepFile(a.file, /*check_points=*/false);  // the runs ran
  if (!a.output.empty()) sweep.output = a.output;
  const SweepCollection c = CollectSweep(sweep);
  std::cout << "sweep table     " << c.csv << "\n";
  if (!c.plot.empty()) std::cout << "sweep plot      " << c.plot << "\n";
  if (!c.map.empty()) std::cout << "sweep map       " << c.map << "\n";
  for (const std::string& m : c.missing) std::cout << "not run         " << m << " (no metrics.csv)\n";
  for (const std::string& m : c.failed) std::cout << "not completed   " << m << " (metrics.csv: run.completed 0)\n";
  return c.missing.empty() && c.failed.empty() ? 0 : 4;
}

// The job, with each kind of failure turned into its exit status (see command_line.h).
// The scenario schema for an editor's YAML support (JSON Schema), or as the reference of
// scenarios/README.md (Markdown).
void AddSchemaCommand(CLI::App& app, bool& markdown) {
  CLI::App* schema = app.add_subcommand("schema", "print the scenario files' JSON Schema, or their reference");
  schema->add_flag("--markdown", markdown, "the reference tables of scenarios/README.md instead of the JSON Schema");
  schema->footer(
      "The schema is the one the loader checks every field against (scenarios/config/scenario_schema.cc).\n"
      "A copy ships as scenarios/scenario.schema.json: point an editor's YAML support at it, e.g. with\n"
      "the first line '# yaml-language-server: $schema=scenario.schema.json' in a scenario file.");
}

int PrintSchema(bool markdown) {
  std::cout << (markdown ? config::ScenarioReference() : robot::JsonSchema(config::ScenarioSchema()));
  return 0;
}

int ExitStatusOf(const std::function<int()>& job) {
  try {
    return job();
  } catch (const robot::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const sim::SimError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

bool IsSubcommand(const std::string& word) {
  return word == "run" || word == "offline" || word == "sweep" || word == "collect" || word == "schema";
}

}  // namespace

std::vector<std::string> SubcommandArguments(const std::vector<std::string>& arguments) {
  if (!arguments.empty() &&
      (IsSubcommand(arguments[0]) || arguments[0] == "-h" || arguments[0] == "--help" || arguments[0] == "--help-all"))
    return arguments;
  // the first of --offline, --sweep, --collect (with its value) becomes the subcommand
  for (size_t i = 0; i < arguments.size(); ++i) {
    for (const char* job : {"offline", "sweep", "collect"}) {
      const std::string flag = std::string("--") + job;
      std::vector<std::string> rewritten = {job};
      if (arguments[i] == flag && i + 1 < arguments.size()) {
        rewritten.push_back(arguments[i + 1]);
      } else if (arguments[i].rfind(flag + "=", 0) == 0) {
        rewritten.push_back(arguments[i].substr(flag.size() + 1));
      } else {
        continue;
      }
      const size_t value_end = arguments[i] == flag ? i + 2 : i + 1;
      rewritten.insert(rewritten.end(), arguments.begin(), arguments.begin() + i);
      rewritten.insert(rewritten.end(), arguments.begin() + value_end, arguments.end());
      return rewritten;
    }
  }
  std::vector<std::string> run = {"run"};
  run.insert(run.end(), arguments.begin(), arguments.end());
  return run;
}

int RunCommandLine(int argc, char** argv, const std::atomic<bool>& stop) {
  CLI::App app{kProgramDescription, "icub_forcesim_run"};
  app.require_subcommand(0, 1);
  app.set_help_all_flag("--help-all", "print the help of every subcommand");
  RunArguments run;
  OfflineArguments offline;
  SweepArguments sweep, collect;
  AddRunCommand(app, run);
  AddOfflineCommand(app, offline);
  AddSweepCommand(app, "sweep",
                  "print one `run` command per point of a sweep's grid (for bash, GNU parallel, a Slurm array)", sweep);
  AddSweepCommand(app, "collect", "gather a sweep's runs into <output>/sweep.csv and its plots", collect);
  bool markdown = false;
  AddSchemaCommand(app, markdown);
  std::vector<std::string> arguments = SubcommandArguments(std::vector<std::string>(argv + 1, argv + argc));
  std::reverse(arguments.begin(), arguments.end());  // CLI11 takes the arguments last first
  try {
    app.parse(arguments);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  const std::string program = argv[0];
  return ExitStatusOf([&] {
    if (app.got_subcommand("offline")) return Offline(offline, stop);
    if (app.got_subcommand("sweep")) return PrintSweepCommands(sweep, program);
    if (app.got_subcommand("collect")) return Collect(collect);
    if (app.got_subcommand("schema")) return PrintSchema(markdown);
    return Run(run, stop);
  });
}

}  // namespace forcesim::scenarios::app