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

double Metric(const observer::RunSummary& summary, const std::string& name) {
  for (const auto& [n, v] : summary.metrics)
    if (n == name) return v;
  ADD_FAILURE() << "no metric " << name;
  return std::nan("");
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
  // graded: flagged at its first update, all 50; the law back at the fault's end, after 0.5 s
  EXPECT_EQ(Metric(summary, "faults.1.detection_delay"), 0.0);
  EXPECT_EQ(Metric(summary, "faults.1.flagged_updates"), 50.0);
  EXPECT_EQ(Metric(summary, "faults.1.recovery_delay"), 0.0);
  EXPECT_NEAR(Metric(summary, "faults.1.fallback_seconds.1"), 0.5, 0.011);
}

// A dropout (the left arm's sensor, 0.3 s) and a burst loss (the IMU, 20 of every 25 frames lost
// for 0.2 s): stale once the last received sample is older than 10 ms (YARP's timeout), so
// flagged 10 ms after each start, at the updates an independent count of the lost frames gives;
// every other estimate goes on; both recover at their end.
TEST(SensorFaultRun, LostFramesAreFlaggedStaleAfterTheMaximumAge) {
  const observer::RunSummary summary = RunArm("stale",
                                              "[{channel: ft.l_arm_ft, kind: dropout, start: 1.0, duration: 0.3}, "
                                              "{channel: imu, kind: burst_loss, lost: 20, of: 25, start: 2.0, "
                                              "duration: 0.2}]");
  EXPECT_TRUE(summary.stopped.empty()) << summary.stopped;
  // the estimator updates every 10 ms at t = 0.01 k; frames every 1 ms; stale when older than 10 ms
  auto stale_updates = [](double duration, int lost, int of) {
    long count = 0;
    for (int k = 0; k < std::lround(duration / 0.01); ++k) {
      const int n = 10 * k;  // frames since the start at this update
      int last = n;
      while (last >= 0 && last % of < lost) --last;  // the last frame received (-1: the one before the start)
      count += n - last > 10;
    }
    return count;
  };
  EXPECT_EQ(Metric(summary, "faults.1.flagged_updates"), stale_updates(0.3, 1, 1));  // 29
  EXPECT_EQ(Metric(summary, "faults.2.flagged_updates"), stale_updates(0.2, 20, 25));
  EXPECT_GT(Metric(summary, "faults.2.flagged_updates"), 5);
  EXPECT_NEAR(Metric(summary, "faults.1.detection_delay"), 0.010, 1e-9);
  EXPECT_NEAR(Metric(summary, "faults.2.detection_delay"), 0.010, 1e-9);
  EXPECT_EQ(Metric(summary, "faults.1.recovery_delay"), 0.0);
  EXPECT_EQ(Metric(summary, "faults.2.recovery_delay"), 0.0);
  EXPECT_NE(summary.table.find("input flags     ft.l_arm_ft: stale at 29 updates, from t = 1.01"), std::string::npos)
      << summary.table;
  EXPECT_NE(summary.table.find("ft.l_arm_ft                dropout      1.000   1.300 10 ms (stale)"),
            std::string::npos)
      << summary.table;
  EXPECT_GE(ExpectEveryCommandFinite(summary.output_dir + "/controllers.csv").first, 32u);
  // input_flags.csv: the left arm's sensor coded 3 (stale) at those 29 updates, and the IMU's
  std::vector<size_t> columns;
  long left_stale = 0, imu_stale = 0, rows = 0;
  recording::ReadCsvRows(summary.output_dir + "/input_flags.csv", [&](const std::vector<std::string>& f, long line) {
    if (line == 1) {
      for (size_t c = 0; c < f.size(); ++c)
        if (f[c].rfind("ft.l_arm_ft ", 0) == 0 || f[c].rfind("imu ", 0) == 0) columns.push_back(c);
      ASSERT_EQ(columns.size(), 2u);
      return;
    }
    ++rows;
    left_stale += f[columns[0]] == "3";
    imu_stale += f[columns[1]] == "3";
  });
  EXPECT_GT(rows, 250);  // every 10 ms over 3 s once the start-up calibration publishes
  EXPECT_LE(rows, 300);
  EXPECT_EQ(left_stale, 29);
  EXPECT_EQ(imu_stale, std::lround(Metric(summary, "faults.2.flagged_updates")));
}

// The kinds that take a magnitude, one after the other on the right arm's force axes, graded:
// 1 N of offset is not detectable by the input checks but shows in the error; 3000 N of offset,
// a 3000 N spike and garbage of +-3000 N reach the thesis-era converter's full scale (1500 N in x
// and y, 2000 N in z) at once, and so does an axis clipped there; a 3000 N/s drift reaches it after (1500 N - the
// reading) / 3000 N/s: 0.5 s for the arm's 10 N at rest, sooner as the wrong torques it brings shake the arm in the
// loop.
TEST(SensorFaultRun, EachKindIsGradedAgainstTheTruth) {
  const observer::RunSummary summary =
      RunArm("kinds",
             "[{channel: ft.r_arm_ft.force, kind: offset, magnitude: 1, start: 1.0, duration: 0.3}, "
             "{channel: ft.r_arm_ft.force, kind: offset, magnitude: 3000, start: 1.4, duration: 0.1}, "
             "{channel: ft.r_arm_ft.force, kind: spike, magnitude: 3000, start: 1.6, duration: 0.1}, "
             "{channel: ft.r_arm_ft.force, kind: drift, magnitude: 3000, start: 1.8, duration: 0.8}, "
             "{channel: ft.r_arm_ft.force, kind: garbage, magnitude: 3000, start: 2.7, duration: 0.1}, "
             "{channel: ft.r_arm_ft.force.z, kind: offset, magnitude: 2500, start: 2.9, duration: 0.05}, "
             "{channel: ft.r_arm_ft.force.z, kind: saturation, magnitude: 2000, start: 2.9, duration: 0.05}]");
  EXPECT_TRUE(summary.stopped.empty()) << summary.stopped;
  // 1 N: never flagged, the affected torques' error larger during than before
  EXPECT_TRUE(std::isnan(Metric(summary, "faults.1.detection_delay")));
  EXPECT_EQ(Metric(summary, "faults.1.flagged_updates"), 0.0);
  EXPECT_GT(Metric(summary, "faults.1.torque_rms_during"), Metric(summary, "faults.1.torque_rms_before"));
  // 3000 N: flagged saturated at every update; its estimates NaN, so none graded during it
  EXPECT_NEAR(Metric(summary, "faults.2.detection_delay"), 0.0, 1e-9);
  EXPECT_EQ(Metric(summary, "faults.2.flagged_updates"), 10.0);
  // the spike: one frame, at an update (every 10 ms from 0), so flagged once
  EXPECT_NEAR(Metric(summary, "faults.3.detection_delay"), 0.0, 1e-9);
  EXPECT_EQ(Metric(summary, "faults.3.flagged_updates"), 1.0);
  // the drift: by 0.51 s, then flagged to its end but for the shaking arm's dips back under the
  // full scale right after
  const double drift_delay = Metric(summary, "faults.4.detection_delay");
  EXPECT_LE(drift_delay, 0.51 + 1e-9);
  EXPECT_GE(drift_delay, 0.4);
  const double after_detection = std::lround((0.8 - drift_delay) / 0.01);
  EXPECT_LE(Metric(summary, "faults.4.flagged_updates"), after_detection);
  EXPECT_GE(Metric(summary, "faults.4.flagged_updates"), after_detection - 3);
  // garbage in +-3000 N on three axes: an axis beyond 1500 N with probability 1/2 each
  EXPECT_GE(Metric(summary, "faults.5.flagged_updates"), 6.0);
  // pushed beyond its range, the z axis clips at its 2000 N full scale: flagged at its first update
  EXPECT_NEAR(Metric(summary, "faults.7.detection_delay"), 0.0, 1e-9);
  EXPECT_EQ(Metric(summary, "faults.7.flagged_updates"), 5.0);
  for (int k = 1; k <= 7; ++k)
    EXPECT_NEAR(Metric(summary, "faults." + std::to_string(k) + ".recovery_delay"), 0.0, 1e-9) << k;
  EXPECT_NE(summary.table.find("ft.r_arm_ft.force          offset       1.000   1.300 not detected"), std::string::npos)
      << summary.table;
  EXPECT_GE(ExpectEveryCommandFinite(summary.output_dir + "/controllers.csv").first, 32u);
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
  auto metric = [&](const std::string& name) { return Metric(summary, name); };
  EXPECT_NE(summary.table.find("F/T offsets     recalibrated from t = 1"), std::string::npos) << summary.table;
  // before: the start-up offset (zero) against 2 N/s x about 0.71 s on each force axis
  const double before = metric("estimator.r_arm_ft.recalibration1.offset_force_error_before");
  EXPECT_GT(before, std::sqrt(3.0) * 2 * 0.70);
  EXPECT_LT(before, std::sqrt(3.0) * 2 * 0.72);
  // after: the differentiated encoders' prediction error alone (measured 5e-6 N and 5e-5 N)
  EXPECT_LT(metric("estimator.r_arm_ft.recalibration1.offset_force_error"), 1e-4);
  EXPECT_LT(metric("estimator.l_leg_ft.recalibration1.offset_force_error"), 1e-3);  // no drift there
}

// A drift of 1 N/s on the right arm's force axes from 1.5 s, with the thesis-era sensors and the
// contact detector on: left alone, the residual grows past the detector's threshold and it
// reports a contact that is not there; with the calib service called whenever the detector has
// seen no contact for 0.3 s (at most every 0.5 s), the offsets follow the drift, the residual
// stays under the threshold (no false contact on the arm) and the last offset is within 0.5 N of
// the true one; the left hand's real push (2 to 4 s) keeps its sensor's offset while it lasts.
TEST(SensorFaultRun, RecalibratingWhenTheDetectorIsQuietFollowsADrift) {
  auto run = [](const std::string& name, const std::string& calibration) {
    config::Scenario s = config::DefaultScenario(
        {{"name", name},
         {"noise", "icub_2010"},
         {"contact_detection", "{calibration_time: 1.0, k: 6}"},
         {"estimator", "{period: 0.01, ft_offset_calibration: " + calibration + "}"},
         {"faults", "[{channel: ft.r_arm_ft.force, kind: drift, magnitude: 1.0, start: 1.5}]"}});
    s.output.video.enabled = false;
    app::RunOptions options;
    options.output_root = test_support::TestTempDir();
    options.plots = false;
    return app::RunScenario(s, options);
  };
  const observer::RunSummary alone = run("drift_alone", "{samples: 10}");
  const observer::RunSummary followed =
      run("drift_followed", "{samples: 10, recalibrate_when_quiet: {window: 0.3, interval: 0.5}}");
  EXPECT_GT(Metric(alone, "contact.r_arm_ft.false_positive_seconds"), 1.0);
  EXPECT_EQ(Metric(followed, "contact.r_arm_ft.false_positive_seconds"), 0.0);
  const double recalibrations = Metric(followed, "estimator.recalibrations");
  EXPECT_GE(recalibrations, 6.0);  // every 0.5 s from about 1.6 s on
  const std::string last = "estimator.r_arm_ft.recalibration" + std::to_string(std::lround(recalibrations));
  EXPECT_LT(Metric(followed, last + ".offset_force_error"), 0.5);
  EXPECT_GT(Metric(followed, last + ".offset_force_error_before"), Metric(followed, last + ".offset_force_error"));
  EXPECT_NE(followed.table.find("recalibrated from t = "), std::string::npos);
  EXPECT_NE(followed.table.find(", the contact detector quiet"), std::string::npos) << followed.table;
  int left_kept = 0;  // recalibrations that left the pushed left arm's offset as it was
  for (int k = 1; k <= std::lround(recalibrations); ++k) {
    const std::string l = "estimator.l_arm_ft.recalibration" + std::to_string(k);
    left_kept += Metric(followed, l + ".offset_force_error") == Metric(followed, l + ".offset_force_error_before");
  }
  EXPECT_GE(left_kept, 3);                                // 2.1, 2.6, 3.1, 3.6 s: the push lasts 2 to 4 s
  EXPECT_LT(left_kept, std::lround(recalibrations) - 2);  // and the others recalibrated it
}

}  // namespace
}  // namespace forcesim::scenarios
