// A run that ends early keeps what it has: a divergence or a signal stops it after the last whole
// tick, its CSV files hold every tick up to there, and summary.txt and metrics.csv say why.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <streambuf>
#include <string>

#include "scenarios/app/runner.h"
#include "scenarios/config/scenario.h"
#include "scenarios/observers/recording/csv_reader.h"
#include "sim/robot_layout.h"
#include "tests/support/files.h"
#include "tests/support/interrupted_run.h"

namespace forcesim::scenarios::app {
namespace {

namespace fs = std::filesystem;

// data rows of a CSV and the time of its last one
std::pair<long, double> RowsAndLastTime(const std::string& csv) {
  long rows = 0;
  double last = -1;
  recording::ReadCsvRows(csv, [&](const std::vector<std::string>& f, long line) {
    if (line == 1) return;
    ++rows;
    last = std::stod(f[0]);
  });
  return {rows, last};
}

TEST(RunnerStop, ADivergenceLeavesTheFilesCompleteAndASummarySayingWhy) {
  config::Scenario s = config::DefaultScenario(
      {{"duration", "0.5"}, {"pushes", "[{link: l_hand, force: [0, 0, 1e12], start: 0.1, duration: 1}]"}});
  s.output.video.enabled = false;
  RunOptions options;
  options.output_root = test_support::TestTempDir();
  options.plots = false;
  EXPECT_THROW(RunScenario(s, options), sim::SimError);
  const std::string dir = options.output_root + "/" + s.name;
  const std::string summary = test_support::ReadFile(dir + "/summary.txt");
  EXPECT_NE(summary.find("STOPPED         stopped by an error at t = 0.1 s (100 of 500 ticks)"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("bad number in qacc"), std::string::npos) << summary;
  // the tick at 0.1 s diverged: every tick before it is in the files, that one is not
  for (const char* file : {"sensors.csv", "truth.csv", "estimates.csv"}) {
    const auto [rows, last] = RowsAndLastTime(dir + "/" + file);
    EXPECT_EQ(rows, 100) << file;
    EXPECT_NEAR(last, 0.099, 1e-9) << file;
  }
  EXPECT_NE(test_support::ReadFile(dir + "/metrics.csv").find("run.completed,0"), std::string::npos);
}

// Through the program: SIGINT after 3 s of a 60 s run ends it with status 130, the summary
// saying so, and the files complete up to the tick it names.
TEST(RunnerStop, ASignalEndsTheRunAfterTheCurrentTick) {
  const test_support::InterruptedRun stopped = test_support::InterruptRun(test_support::TestTempDir() + "signal", 3);
  const std::string& dir = stopped.dir;
  const long ticks = stopped.ticks;
  EXPECT_GT(ticks, 0);
  EXPECT_LT(ticks, 60000);
  const auto [rows, last] = RowsAndLastTime(dir + "/sensors.csv");
  EXPECT_EQ(rows, ticks);
  EXPECT_NEAR(last, (ticks - 1) * 1e-3, 1e-9);
}

// A signal after the last tick, while the files and plots are finished (a terminal's Ctrl-C also
// kills gnuplot), is still a stop: the summary says so and the CSV files are complete. The
// progress stream raises the flag on the run's last progress line ("[100%]"), printed after the
// last tick's step.
TEST(RunnerStop, ASignalWhileTheOutputsAreFinishedIsAStop) {
  struct RaiseAtTheEnd : std::streambuf {
    std::atomic<bool>* stop;
    std::string text;
    int overflow(int c) override {
      text.push_back(static_cast<char>(c));
      if (text.find("[100%]") != std::string::npos) *stop = true;
      return c;
    }
  };
  std::atomic<bool> stop{false};
  RaiseAtTheEnd progress_buffer;
  progress_buffer.stop = &stop;
  std::ostream progress(&progress_buffer);
  config::Scenario s = config::DefaultScenario({{"duration", "2.0"}});
  s.output.video.enabled = false;
  RunOptions options;
  options.output_root = test_support::TestTempDir() + "late_signal";
  options.plots = false;
  options.progress = &progress;
  options.stop = &stop;
  const observer::RunSummary summary = RunScenario(s, options);
  EXPECT_TRUE(stop.load());
  EXPECT_EQ(summary.ticks, 2000);  // the simulation ran to its end
  EXPECT_NE(summary.stopped.find("after the simulation's last tick"), std::string::npos) << summary.stopped;
  const std::string dir = options.output_root + "/" + s.name;
  EXPECT_NE(test_support::ReadFile(dir + "/summary.txt").find("STOPPED         stopped by a signal after"),
            std::string::npos);
  EXPECT_NE(test_support::ReadFile(dir + "/metrics.csv").find("run.completed,0"), std::string::npos);
  const auto [rows, last] = RowsAndLastTime(dir + "/sensors.csv");
  EXPECT_EQ(rows, 2000);
  EXPECT_NEAR(last, 1.999, 1e-9);
}

// A run replaces what an earlier run of the same name left in its folder: with --no-csv nothing
// of the earlier CSV files, video or plots stays beside the new summary; other files stay.
TEST(RunnerStop, ARunReplacesTheOutputsOfAnEarlierOne) {
  const std::string root = test_support::TestTempDir() + "rerun";
  config::Scenario s = config::DefaultScenario({{"duration", "0.1"}});
  const std::string dir = root + "/" + s.name;
  fs::create_directories(dir + "/plots");
  for (const char* f : {"sensors.csv", "truth_motors.csv", "plots.gp", "plots.log", "video.mp4", "sensors.yaml",
                        "plots/joint_torques.png", "plots/ft_measured.csv"})
    std::ofstream(dir + "/" + f) << "an earlier run's";
  std::ofstream(dir + "/my_notes.txt") << "the user's";
  std::ofstream(dir + "/my_log.csv") << "the user's";  // a CSV the run does not write stays too
  s.output.video.enabled = false;
  s.output.csv = false;
  RunOptions options;
  options.output_root = root;
  RunScenario(s, options);
  for (const char* f : {"sensors.csv", "truth_motors.csv", "plots.gp", "plots.log", "video.mp4", "sensors.yaml",
                        "plots/joint_torques.png", "plots/ft_measured.csv"})
    EXPECT_FALSE(fs::exists(dir + "/" + f)) << f;
  EXPECT_EQ(test_support::ReadFile(dir + "/my_notes.txt"), "the user's");
  EXPECT_EQ(test_support::ReadFile(dir + "/my_log.csv"), "the user's");
  EXPECT_TRUE(fs::exists(dir + "/summary.txt"));
  EXPECT_TRUE(fs::exists(dir + "/metrics.csv"));
}

// The list a rerun removes names every file a run writes: those of three runs with different
// observers (the default with its video, the palm push's external F/T sensor, the table's contact
// detection), so that a file added to a run without adding it to the list fails here.
TEST(RunnerStop, EveryFileARunWritesIsOneARerunRemoves) {
  const std::string root = test_support::TestTempDir() + "outputs";
  const std::vector<std::string>& names = RunOutputFileNames();
  for (const std::string& scenario : {std::string(""), std::string(FORCESIM_SOURCE_DIR) + "/scenarios/palm_push.yaml",
                                      std::string(FORCESIM_SOURCE_DIR) + "/scenarios/table_contact.yaml"}) {
    config::Scenario s =
        scenario.empty() ? config::DefaultScenario({{"duration", "0.2"}}) : config::LoadScenarioFile(scenario);
    s.duration = 0.6;  // as --duration does: past the palm's F/T offset calibration, short of its pushes
    s.output.video.enabled = scenario.empty();  // the video once
    RunOptions options;
    options.output_root = root;
    const std::string dir = RunScenario(s, options).output_dir;
    long files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      ++files;
      const std::string name = entry.path().filename().string();
      EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name << " of " << s.name;
    }
    EXPECT_GT(files, 10) << s.name;
  }
}

}  // namespace
}  // namespace forcesim::scenarios::app