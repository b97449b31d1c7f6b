// Sweeps: a 2-point grid expands into two independent runner commands that the shell runs as
// printed, and collecting reads each run's metrics.csv into one table whose numbers are the runs'
// own; a bad grid value stops the expansion with the scenario's message; a missing run is named.
#include "scenarios/app/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "scenarios/app/runner.h"
#include "scenarios/observers/recording/csv_reader.h"
#include "tests/support/files.h"

namespace forcesim::scenarios::app {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> MetricsOf(const std::string& file) {
  std::map<std::string, std::string> m;
  recording::ReadCsvRows(file, [&](const std::vector<std::string>& f, long line) {
    if (line > 1) m[f[0]] = f[1];
  });
  return m;
}

struct SweepFiles {
  fs::path dir, sweep;
};

SweepFiles WriteSweep(const std::string& name, const std::string& grid) {
  SweepFiles files;
  files.dir = fs::temp_directory_path() / ("forcesim_sweep_test_" + name);
  fs::remove_all(files.dir);
  fs::create_directories(files.dir / "in");
  std::ofstream(files.dir / "in" / "tiny.yaml")
      << "name: tiny\nscene: icub_mjcf/scene.xml\nduration: 1.0\n"
         "controllers:\n  - {law: joint_pd, groups: all, gains: {kp: 60}}\n"
         "trajectory:\n  - {joint: l_elbow, type: sine, amplitude: 0.3, frequency: 2}\n";
  files.sweep = files.dir / "in" / "sweep.yaml";
  std::ofstream(files.sweep)
      << "name: " << name << "\nscenario: tiny.yaml\noutput: " << (files.dir / "runs").string()
      << "\nset: {duration: 0.2}\ngrid:\n"
      << grid
      << "flags: [--no-video, --no-plots]\nplot: {x: \"controllers[0].gains.kp\", y: [control.l_elbow.q_rms_deg]}\n";
  return files;
}

TEST(Sweep, ASweepsRunsWriteRunMatUnlessItsSetNamesAFormat) {
  const SweepFiles files = WriteSweep("format", "  - {field: \"controllers[0].gains.kp\", values: [30]}\n");
  Sweep sweep = LoadSweepFile(files.sweep.string());
  ASSERT_FALSE(sweep.fixed.empty());
  EXPECT_EQ(sweep.fixed[0].path, "output.format");
  EXPECT_EQ(sweep.fixed[0].value, "mat");
  const auto point = ExpandSweep(sweep)[0];
  EXPECT_EQ(config::LoadScenarioFile(sweep.scenario, point.overrides).output.format,
            config::OutputSettings::Format::kMat);
  std::string text = test_support::ReadFile(files.sweep.string());
  text.replace(text.find("set: {duration: 0.2}"), 20, "set: {duration: 0.2, output.format: csv}");
  std::ofstream(files.sweep) << text;
  sweep = LoadSweepFile(files.sweep.string());
  int formats = 0;
  for (const auto& o : sweep.fixed) formats += o.path == "output.format" ? (o.value == "csv" ? 1 : 100) : 0;
  EXPECT_EQ(formats, 1);
}

TEST(Sweep, ExpandsIntoCommandsAndCollectsTheRunsMetrics) {
  const SweepFiles files = WriteSweep("kp",
                                      "  - {field: \"controllers[0].gains.kp\", values: [30, 90]}\n"
                                      "  - {field: \"controllers[0].gains.kd\", values: [2]}\n"
                                      "map: {x: \"controllers[0].gains.kp\", y: \"controllers[0].gains.kd\", "
                                      "z: control.l_elbow.q_rms_deg}\n");
  const Sweep sweep = LoadSweepFile(files.sweep.string());
  const std::vector<SweepPoint> points = ExpandSweep(sweep);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].name, "kp_000");
  EXPECT_EQ(points[1].values[0], "90");
  const std::vector<std::string> commands =
      SweepCommands(sweep, std::string(FORCESIM_BINARY_DIR) + "/scenarios/icub_forcesim_run");
  ASSERT_EQ(commands.size(), 2u);
  EXPECT_NE(commands[0].find("--set 'controllers[0].gains.kp=30'"), std::string::npos) << commands[0];
  EXPECT_NE(commands[0].find("--set 'name=kp_000'"), std::string::npos) << commands[0];
  EXPECT_NE(commands[0].find("--set 'output.format=mat'"), std::string::npos) << commands[0];  // a sweep's default
  // the shell runs the first command as printed; the second runs in this process
  ASSERT_EQ(std::system((commands[0] + " > /dev/null").c_str()), 0) << commands[0];
  RunOptions options;
  options.output_root = sweep.output;
  options.video = options.plots = false;
  RunScenario(config::LoadScenarioFile(sweep.scenario, points[1].overrides), options);

  const SweepCollection collection = CollectSweep(sweep);
  EXPECT_TRUE(collection.missing.empty());
  EXPECT_TRUE(fs::is_regular_file(collection.plot));
  EXPECT_TRUE(fs::is_regular_file(collection.map));
  std::vector<std::vector<std::string>> rows;
  recording::ReadCsvRows(collection.csv, [&](const std::vector<std::string>& f, long) { rows.push_back(f); });
  ASSERT_EQ(rows.size(), 3u);
  const auto& header = rows[0];
  const auto column = std::find(header.begin(), header.end(), "control.l_elbow.q_rms_deg") - header.begin();
  ASSERT_LT(static_cast<size_t>(column), header.size());
  EXPECT_EQ(header[1], "controllers[0].gains.kp");
  for (size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(rows[k + 1][0], points[k].name);
    EXPECT_EQ(rows[k + 1][1], points[k].values[0]);
    const auto metrics = MetricsOf((fs::path(sweep.output) / points[k].name / "metrics.csv").string());
    EXPECT_EQ(rows[k + 1][column], metrics.at("control.l_elbow.q_rms_deg"));
  }
  // the stiffer PD tracks the elbow's sine better: the grid value reached the run
  EXPECT_LT(std::stod(rows[2][column]), std::stod(rows[1][column]));
}

// plot `by` another grid field: one panel per metric, one curve per value of that field (the
// fault sweep's kinds), on a log x axis; `by` must be another grid field, `log` x or y.
TEST(Sweep, APlotByAGridFieldDrawsACurvePerValue) {
  const SweepFiles files = WriteSweep("by",
                                      "  - {field: \"controllers[0].gains.kp\", values: [30, 90]}\n"
                                      "  - {field: \"controllers[0].gains.kd\", values: [2, 4]}\n");
  std::string text = test_support::ReadFile(files.sweep.string());
  const std::string plain = "y: [control.l_elbow.q_rms_deg]}";
  text.replace(text.find(plain), plain.size(),
               "y: [control.l_elbow.q_rms_deg, control.l_elbow.q_max_deg], by: \"controllers[0].gains.kd\", log: [x]}");
  std::ofstream(files.sweep) << text;
  const Sweep sweep = LoadSweepFile(files.sweep.string());
  EXPECT_EQ(sweep.plot_by, "controllers[0].gains.kd");
  EXPECT_TRUE(sweep.plot_log_x);
  EXPECT_FALSE(sweep.plot_log_y);
  RunOptions options;
  options.output_root = sweep.output;
  options.video = options.plots = false;
  for (const SweepPoint& point : ExpandSweep(sweep))
    RunScenario(config::LoadScenarioFile(sweep.scenario, point.overrides), options);
  const SweepCollection collection = CollectSweep(sweep);
  EXPECT_TRUE(fs::is_regular_file(collection.plot));
  const std::string gp = test_support::ReadFile((fs::path(sweep.output) / "sweep.gp").string());
  EXPECT_NE(gp.find("set logscale x"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set multiplot layout 2,1"), std::string::npos) << gp;
  EXPECT_NE(gp.find("strcol(3) eq '2' ? $2 : 1/0):"), std::string::npos) << gp;  // kd is column 3, kp 2
  EXPECT_NE(gp.find("strcol(3) eq '4' ? $2 : 1/0):"), std::string::npos) << gp;

  for (const auto& [plot, message] :
       {std::pair<std::string, std::string>{"by: \"controllers[0].gains.kp\"", "not a grid field other than x"},
        {"log: [z]", "expected the axes on a log scale"}}) {
    std::string bad = test_support::ReadFile(files.sweep.string());
    const std::string by = "by: \"controllers[0].gains.kd\", log: [x]";
    bad.replace(bad.find(by), by.size(), plot);
    std::ofstream(files.sweep) << bad;
    try {
      LoadSweepFile(files.sweep.string(), false);
      ADD_FAILURE() << plot << " was accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
    std::ofstream(files.sweep) << text;
  }
}

// per_link: one value per link and value, {link: value}, for the model-error sweeps; every link
// with mass of the estimator's URDF when none are listed; an unknown link is named.
TEST(Sweep, PerLinkValuesExpandOverTheEstimatorsLinks) {
  const SweepFiles listed =
      WriteSweep("listed",
                 "  - {field: \"controllers[0].gains.kp\", values: [60]}\n"
                 "  - {field: estimator.mass_scale, per_link: [0.9, 1.1], links: [l_hand, l_forearm]}\n");
  const std::vector<SweepPoint> points = ExpandSweep(LoadSweepFile(listed.sweep.string()));
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0].values[1], "{l_hand: 0.9}");
  EXPECT_EQ(points[1].values[1], "{l_hand: 1.1}");
  EXPECT_EQ(points[3].values[1], "{l_forearm: 1.1}");
  const SweepFiles all = WriteSweep("all",
                                    "  - {field: \"controllers[0].gains.kp\", values: [60]}\n"
                                    "  - {field: estimator.com_shift, per_link: [[0.005, 0, 0]]}\n");
  const estimator::RobotDescription robot =
      estimator::LoadRobotDescription(std::string(FORCESIM_MODELS_DIR) + "/icub_urdf/icub.urdf");
  size_t with_mass = 0;
  for (const estimator::LinkDescription& l : robot.links) with_mass += l.mass > 0;
  EXPECT_EQ(ExpandSweep(LoadSweepFile(all.sweep.string(), /*check_points=*/false)).size(), with_mass);
  EXPECT_GT(with_mass, 30u);
  const SweepFiles bad = WriteSweep("badlink",
                                    "  - {field: \"controllers[0].gains.kp\", values: [60]}\n"
                                    "  - {field: estimator.mass_scale, per_link: [0.9], links: [l_paw]}\n");
  try {
    LoadSweepFile(bad.sweep.string());
    FAIL() << "expected an error";
  } catch (const robot::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("l_paw"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("links"), std::string::npos) << e.what();
  }
}

TEST(Sweep, BadGridValuesAndMissingRunsAreNamed) {
  const SweepFiles bad = WriteSweep("bad", "  - {field: \"controllers[0].gains.kp\", values: [30, -5]}\n");
  try {
    LoadSweepFile(bad.sweep.string());
    FAIL() << "a negative kp was accepted";
  } catch (const robot::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point bad_001"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("kp of joint"), std::string::npos) << e.what();
  }
  const SweepFiles unrun = WriteSweep("unrun", "  - {field: \"controllers[0].gains.kp\", values: [30, 40, 50]}\n");
  const Sweep unrun_sweep = LoadSweepFile(unrun.sweep.string(), /*check_points=*/false);  // as --collect
  // none ran (or the output is looked for from another folder): an error, not an empty table
  try {
    CollectSweep(unrun_sweep);
    FAIL() << "a sweep with no run was collected";
  } catch (const robot::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("none of the 3 runs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find((unrun.dir / "runs" / "unrun_000" / "metrics.csv").string()),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(unrun.dir / "runs" / "sweep.csv"));
  // one of three ran: the other two are named
  fs::create_directories(unrun.dir / "runs" / "unrun_001");
  std::ofstream(unrun.dir / "runs" / "unrun_001" / "metrics.csv") << "metric,value\ncontrol.l_elbow.q_rms_deg,1.5\n";
  const SweepCollection c = CollectSweep(unrun_sweep);
  EXPECT_EQ(c.missing, (std::vector<std::string>{"unrun_000", "unrun_002"}));
  std::vector<std::vector<std::string>> rows;
  recording::ReadCsvRows(c.csv, [&](const std::vector<std::string>& f, long) { rows.push_back(f); });
  ASSERT_EQ(rows.size(), 4u);  // the header and one row per point
  const auto column = std::find(rows[0].begin(), rows[0].end(), "control.l_elbow.q_rms_deg") - rows[0].begin();
  ASSERT_LT(static_cast<size_t>(column), rows[0].size());
  EXPECT_EQ(rows[2][0], "unrun_001");
  EXPECT_EQ(rows[2][column], "1.5");
  EXPECT_EQ(rows[1][column], "");  // not run
  for (const auto& entry : fs::directory_iterator(std::string(FORCESIM_SOURCE_DIR) + "/scenarios/sweeps"))
    EXPECT_NO_THROW(LoadSweepFile(entry.path().string())) << entry.path();  // the shipped sweeps load
}

}  // namespace
}  // namespace forcesim::scenarios::app