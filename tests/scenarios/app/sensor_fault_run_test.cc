// A sensor fault the software survives: the right arm's F/T sensor reads NaN for 0.5 s while an
// impedance law drives the right arm on the estimator's torques. The run goes to its end; the
// summary names the flag with its updates and times; the arm's joints fall back to holding
// their position during the fault, never receiving a NaN command, and return to the law after.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <utility>

#include "scenarios/app/runner.h"
#include "scenarios/config/scenario.h"
#include "scenarios/observers/recording/csv_reader.h"
#include "tests/support/files.h"

namespace forcesim::scenarios {
namespace {

// The right elbow's seconds of fallback in the run's control table.
double ElbowFallbackSeconds(const std::string& table) {
  const size_t row = table.find("\nr_elbow ");
  if (row == std::string::npos) {
    ADD_FAILURE() << table;
    return 0;
  }
  std::istringstream cells(table.substr(row + 1, table.find('\n', row + 1) - row - 1));
  std::vector<std::string> words;
  for (std::string w; cells >> w;) words.push_back(w);
  return std::stod(words.back());
}

observer::RunSummary RunArm(const std::string& name, const std::string& faults) {
  config::Scenario s = config::LoadScenarioFile(
      std::string(FORCESIM_SOURCE_DIR) + "/scenarios/impedance_right_arm.yaml",
      {{"duration", "3.0"}, {"name", name}, {"controllers[0].schedule", "[]"}, {"faults", faults}});
  s.output.video.enabled = false;
  app::RunOptions options;
  options.output_root = test_support::TestTempDir();
  options.plots = false;
  return app::RunScenario(s, options);
}

// Every joint torque command and motor duty of a run's controllers.csv is finite; returns how
// many such columns and how many rows it has.
std::pair<size_t, long> ExpectEveryCommandFinite(const std::string& controllers_csv) {
  std::vector<size_t> commands;
  long rows = 0;
  recording::ReadCsvRows(controllers_csv, [&](const std::vector<std::string>& f, long line) {
    if (line == 1) {
      for (size_t c = 0; c < f.size(); ++c)
        if (f[c].rfind("tau_command.", 0) == 0 || f[c].rfind("duty.", 0) == 0) commands.push_back(c);
      return;
    }
    ++rows;
    for (size_t c : commands) ASSERT_TRUE(std::isfinite(std::stod(f[c]))) << "line " << line << ", column " << c;
  });
  return {commands.size(), rows};
}

TEST(SensorFaultRun, ANanOnAnArmSensorIsSurvivedAndTheLawFallsBack) {
  const observer::RunSummary clean = RunArm("clean", "[]");
  const observer::RunSummary summary =
      RunArm("faulty", "[{channel: ft.r_arm_ft, kind: nan, start: 1.0, duration: 0.5}]");
  EXPECT_TRUE(summary.stopped.empty()) << summary.stopped;
  EXPECT_NE(summary.table.find("fault           ft.r_arm_ft nan from 1 s for 0.5 s"), std::string::npos)
      << summary.table;
  // the estimator every 10 ms: 50 updates flagged, the first at 1.0 s
  EXPECT_NE(summary.table.find("input flags     ft.r_arm_ft: not finite at 50 updates, from t = 1"), std::string::npos)
      << summary.table;
  EXPECT_EQ(clean.table.find("input flags"), std::string::npos) << clean.table;
  // the right elbow holds its position for the fault's 0.5 s more than without it (both hold
  // while the start-up calibration publishes nothing), then the law has it back
  const double extra = ElbowFallbackSeconds(summary.table) - ElbowFallbackSeconds(clean.table);
  EXPECT_GT(extra, 0.45) << "s";
  EXPECT_LT(extra, 0.6) << "s";
  // no command was ever a NaN: the joint torque commands and the motors' duties
  const auto [columns, rows] = ExpectEveryCommandFinite(summary.output_dir + "/controllers.csv");
  EXPECT_GE(columns, 32u);
  EXPECT_EQ(rows, 3000);
}

// An encoder that reads NaN (the left elbow's, 0.2 s) and the IMU's accelerometer (0.1 s): the
// laws and the gravity compensator see their last valid values, so the run goes on and no command
// is a NaN; the estimator flags both, and every estimate of the IMU's updates is NaN.
TEST(SensorFaultRun, ANanOnAnEncoderOrTheImuReachesNoCommand) {
  const observer::RunSummary summary =
      RunArm("encoder",
             "[{channel: encoder.l_elbow, kind: nan, start: 1.0, duration: 0.2}, "
             "{channel: imu.linear_acceleration, kind: nan, start: 2.0, duration: 0.1}]");
  EXPECT_TRUE(summary.stopped.empty()) << summary.stopped;
  EXPECT_NE(summary.table.find("input flags     encoder.l_elbow: not finite at 20 updates, from t = 1"),
            std::string::npos)
      << summary.table;
  EXPECT_NE(summary.table.find("input flags     imu: not finite at 10 updates, from t = 2"), std::string::npos)
      << summary.table;
  EXPECT_NE(summary.table.find("input flags     every estimate NaN at 10 updates"), std::string::npos) << summary.table;
  EXPECT_GE(ExpectEveryCommandFinite(summary.output_dir + "/controllers.csv").first, 32u);
}

// An offset that drifts (the right arm's force axes at 2 N/s from 0.3 s, as temperature does) and
// the calib service called again at 1 s: the recalibrated offset is the true one at the middle
// of its samples to 1e-4 N, where the start-up offset is 1.4 N per axis off by then.
TEST(SensorFaultRun, ARecalibrationCatchesADriftingOffset) {
  config::Scenario s =
      config::DefaultScenario({{"duration", "1.2"},
                               {"estimator.ft_offset_calibration", "{samples: 10, recalibrations: [{time: 1.0}]}"},
                               {"faults", "[{channel: ft.r_arm_ft.force, kind: drift, magnitude: 2.0, start: 0.3}]"}});
  s.output.video.enabled = false;
  app::RunOptions options;
  options.output_root = test_support::TestTempDir();
  options.plots = false;
  const observer::RunSummary summary = app::RunScenario(s, options);
  auto metric = [&](const std::string& name) {
    for (const auto& [n, v] : summary.metrics)
      if (n == name) return v;
    ADD_FAILURE() << "no metric " << name;
    return 0.0;
  };
  EXPECT_NE(summary.table.find("F/T offsets     recalibrated from t = 1"), std::string::npos) << summary.table;
  // before: the start-up offset (zero) against 2 N/s x about 0.71 s on each force axis
  const double before = metric("estimator.r_arm_ft.recalibration1.offset_force_error_before");
  EXPECT_GT(before, std::sqrt(3.0) * 2 * 0.70);
  EXPECT_LT(before, std::sqrt(3.0) * 2 * 0.72);
  // after: the differentiated encoders' prediction error alone (measured 5e-6 N and 5e-5 N)
  EXPECT_LT(metric("estimator.r_arm_ft.recalibration1.offset_force_error"), 1e-4);
  EXPECT_LT(metric("estimator.l_leg_ft.recalibration1.offset_force_error"), 1e-3);  // no drift there
}

}  // namespace
}  // namespace forcesim::scenarios
