// The estimator with realistic sensors on the thesis' model-validation experiment (free "yoga"
// motion of every limb, Sect. 4.3.2.1): predicted minus measured F/T per axis and limb in the
// layout of Table 4.1, printed beside the thesis' numbers, and the external-wrench error of a
// push at the hand. Bounds follow from the noise settings.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "scenarios/app/runner.h"
#include "scenarios/config/scenario.h"
#include "scenarios/session/session.h"
#include "tests/support/files.h"

namespace forcesim::scenarios {
namespace {

namespace fs = std::filesystem;
using Vector6d = Eigen::Matrix<double, 6, 1>;

config::Scenario Yoga() {
  config::Scenario s = config::LoadScenarioFile(std::string(FORCESIM_SOURCE_DIR) + "/scenarios/yoga_realistic.yaml");
  s.output.video.enabled = false;
  s.output.csv = false;
  return s;
}

// The same motion on the finer-than-the-robot sensors ("fine"), every 1 ms, no offsets to find.
config::Scenario FineYoga() {
  config::Scenario s = Yoga();
  s.noise = sim::SensorNoiseSettings::Fine();
  s.estimator.period = 1e-3;
  s.estimator.ft_offset_calibration_samples = 0;
  return s;
}

observer::RunSummary RunNamed(const config::Scenario& s, const std::string& name) {
  config::Scenario named = s;
  named.name = name;
  app::RunOptions options;
  options.output_root = (fs::path(test_support::TestTempDir()) / "noise_runs").string();
  return app::RunScenario(named, options);
}

double ForceRms(const observer::SixAxisStatistics& s) { return s.rms().head<3>().norm(); }

// With exact joint derivatives, an ideal IMU and F/T noise only, the model predicts the true
// wrench: the prediction error is minus the sensor noise, so its statistics are the settings'.
TEST(EogNoise, WithOnlyForceTorqueNoiseThePredictionErrorIsThatNoise) {
  config::Scenario s = FineYoga();
  s.noise = sim::SensorNoiseSettings::Ideal();
  s.noise.ft.force.sigma.setConstant(0.3);
  s.noise.ft.torque.sigma.setConstant(0.01);
  s.noise.seed = 3;
  s.estimator.exact_derivatives = true;
  const observer::RunSummary r = RunNamed(s, "ft_noise_only");
  ASSERT_EQ(r.estimates.prediction_error.size(), 4u);
  for (size_t i = 0; i < 4; ++i) {
    const observer::SixAxisStatistics& e = r.estimates.prediction_error[i];
    const double n = static_cast<double>(e.count());
    ASSERT_GT(n, 7000);
    for (int k = 0; k < 6; ++k) {
      const double sigma = k < 3 ? 0.3 : 0.01;
      // white noise: sample sigma within 5 standard errors (sigma / sqrt(2 n)), mean within 5 sigma / sqrt(n)
      EXPECT_NEAR(e.sigma()(k), sigma, 5 * sigma / std::sqrt(2 * n)) << r.estimates.ft_sensors[i] << " axis " << k;
      EXPECT_NEAR(e.mean()(k), 0.0, 5 * sigma / std::sqrt(n)) << r.estimates.ft_sensors[i] << " axis " << k;
    }
  }
}

// The fine sensors, derivatives by adaptive windows, kinematics from the head IMU: the error cannot
// fall below the F/T noise (0.3 N, 0.01 N m); without model errors its mean stays a small fraction
// of its spread (noise and lag change sign over each period); and the simulated forces, which lack
// the real robot's model errors, stay below its Table 4.1 spread.
TEST(EogNoise, FineSensorsStayBelowTheTableOfTheThesis) {
  const observer::RunSummary r = RunNamed(FineYoga(), "yoga_fine");
  std::cout << r.table;
  const std::map<std::string, double> thesis_max_force_sigma = {
      {"r_arm_ft", 0.7550}, {"l_arm_ft", 0.7920}, {"r_leg_ft", 3.3146}, {"l_leg_ft", 2.3490}};
  for (size_t i = 0; i < r.estimates.ft_sensors.size(); ++i) {
    const std::string& name = r.estimates.ft_sensors[i];
    const observer::SixAxisStatistics& e = r.estimates.prediction_error[i];
    const Vector6d sigma = e.sigma(), mean = e.mean();
    for (int k = 0; k < 6; ++k) {
      EXPECT_GT(sigma(k), 0.95 * (k < 3 ? 0.3 : 0.01)) << name << " axis " << k << ": below the sensor noise";
      EXPECT_LT(std::abs(mean(k)), 0.15 * sigma(k)) << name << " axis " << k << ": systematic error";
    }
    for (int k = 0; k < 3; ++k) EXPECT_LT(sigma(k), thesis_max_force_sigma.at(name)) << name << " axis " << k;
  }
}

// A push at the hand: the external wrench is the limb's prediction error moved to the hand, so
// both have the same size; and the push itself is recovered without bias.
TEST(EogNoise, PushAtTheHandIsRecoveredWithThePredictionsAccuracy) {
  config::Scenario s = FineYoga();
  sim::Push push;
  push.link = "l_hand";
  push.point_in_link << 0.06, 0.0, -0.01;
  push.force_world << 3, 6, -8;
  push.start_time = 2;
  push.duration = 4;
  s.pushes = {push};
  const observer::RunSummary r = RunNamed(s, "yoga_push");
  std::cout << r.table;
  const auto sub = std::find(r.estimates.subgraphs.begin(), r.estimates.subgraphs.end(), "l_hand_dh_frame");
  ASSERT_NE(sub, r.estimates.subgraphs.end());
  const observer::SixAxisStatistics& external = r.estimates.external_error[sub - r.estimates.subgraphs.begin()];
  const auto ft = std::find(r.estimates.ft_sensors.begin(), r.estimates.ft_sensors.end(), "l_arm_ft");
  const observer::SixAxisStatistics& prediction = r.estimates.prediction_error[ft - r.estimates.ft_sensors.begin()];
  EXPECT_GT(external.count(), 3900);
  EXPECT_GT(prediction.count(), 3900);
  const double ratio = ForceRms(external) / ForceRms(prediction);
  std::cout << "external force error rms " << ForceRms(external) << " N, prediction error rms " << ForceRms(prediction)
            << " N, ratio " << ratio << "\n";
  EXPECT_GT(ratio, 0.7);
  EXPECT_LT(ratio, 1.4);
  for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(external.mean()(k)), 0.15 * external.sigma()(k)) << "axis " << k;
}

// Table 4.1 on the thesis' hardware, as shipped (scenarios/yoga_realistic.yaml: noise realistic,
// the observer every 10 ms, its start-up offset calibration): the seeded run's force and moment
// sigma per limb within 5 % of the figures scenarios/EXPERIMENTS.md reports (measured 2026-12-22, with the arms'
// measured friction), the means
// near zero once the offsets are removed, and the offsets found to the noise of a 10-sample mean.
TEST(EogNoise, ThesisHardwareGivesTheDocumentedTable41) {
  const observer::RunSummary r = RunNamed(Yoga(), "yoga_realistic");
  std::cout << r.table;
  // scenarios/EXPERIMENTS.md, "Table 4.1": sigma fx fy fz mx my mz per sensor
  const std::map<std::string, Vector6d> readme = {
      {"r_arm_ft", (Vector6d() << 0.321, 0.355, 0.262, 0.0358, 0.0310, 0.0094).finished()},
      {"l_arm_ft", (Vector6d() << 0.318, 0.351, 0.264, 0.0352, 0.0302, 0.0093).finished()},
      {"r_leg_ft", (Vector6d() << 0.503, 0.455, 0.332, 0.0867, 0.101, 0.0139).finished()},
      {"l_leg_ft", (Vector6d() << 0.494, 0.449, 0.333, 0.0847, 0.102, 0.0152).finished()}};
  ASSERT_EQ(r.estimates.ft_sensors.size(), 4u);
  for (size_t i = 0; i < r.estimates.ft_sensors.size(); ++i) {
    const std::string& name = r.estimates.ft_sensors[i];
    const observer::SixAxisStatistics& e = r.estimates.prediction_error[i];
    EXPECT_GT(e.count(), 700);
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(e.sigma()(k), readme.at(name)(k), 0.05 * readme.at(name)(k)) << name << " axis " << k;
      EXPECT_LT(std::abs(e.mean()(k)), 0.5 * e.sigma()(k)) << name << " axis " << k << ": offsets left";
    }
  }
  double largest_offset = 0;
  for (const auto& [metric, value] : r.metrics) {
    if (metric.find("offset_force_error") != std::string::npos) {
      EXPECT_LT(value, 1.0) << metric << " [N]";
    }
    if (metric.find("offset_torque_error") != std::string::npos) {
      EXPECT_LT(value, 0.2) << metric << " [N m]";
    }
    if (metric.find("true_offset_force") != std::string::npos) largest_offset = std::max(largest_offset, value);
  }
  EXPECT_GT(largest_offset, 5.0);  // there were offsets to find
}

// 5 N offsets on every force axis of every sensor, the robot still: the calibration finds them to
// the noise of its 10-sample mean (0.3 N / sqrt(10) = 0.1 N per axis), and without it the table's means
// are the offsets themselves (the negative control).
TEST(EogNoise, StartUpCalibrationRecoversFiveNewtonOffsets) {
  const std::string text = R"(
name: offsets
scene: icub_mjcf/icub.xml
duration: 0.6
noise: {preset: fine, ft: {force_offset: [5, -5, 5]}}
estimator: {period: 0.01, ft_offset_calibration: {start: 0.4}}
controllers:
  - {law: joint_pd, groups: all, gains: {kp: 60, kd: 2}, joint_gains: {torso: {kp: 400, kd: 8}, l_wrist: {kp: 5, kd: 0.05}, r_wrist: {kp: 5, kd: 0.05}}}
)";
  config::Scenario s = config::LoadScenarioText(text, "offsets.yaml", std::string(FORCESIM_SOURCE_DIR) + "/scenarios");
  s.output.video.enabled = false;
  EXPECT_EQ(s.estimator.ft_offset_calibration_samples, 10);  // icub-main's 10 samples by default
  const observer::RunSummary calibrated = RunNamed(s, "calibrated");
  int found = 0;
  for (const auto& [metric, value] : calibrated.metrics)
    if (metric.find("offset_force_error") != std::string::npos) {
      EXPECT_LT(value, 0.3) << metric << " [N]";
      ++found;
    }
  EXPECT_EQ(found, 4);
  s.estimator.ft_offset_calibration_samples = 0;
  const observer::RunSummary raw = RunNamed(s, "raw");
  for (size_t i = 0; i < raw.estimates.ft_sensors.size(); ++i) {
    const Vector6d mean = raw.estimates.prediction_error[i].mean();
    EXPECT_NEAR(mean(0), -5, 0.5) << raw.estimates.ft_sensors[i];  // predicted minus measured
    EXPECT_NEAR(mean(1), 5, 0.5) << raw.estimates.ft_sensors[i];
    const Vector6d calibrated_mean = calibrated.estimates.prediction_error[i].mean();
    EXPECT_LT(calibrated_mean.head<3>().norm(), 0.5) << calibrated.estimates.ft_sensors[i];
  }
}

// Standing on its feet from the first tick (scenarios/stand_push.yaml): the skin reports both
// soles touched through the whole calibration, so the legs' sensors are left uncalibrated (their
// ground reaction is no offset) while the arms' offsets are found.
TEST(EogNoise, SensorsWhoseLimbTouchesSomethingAreNotCalibrated) {
  const config::Scenario s =
      config::LoadScenarioFile(std::string(FORCESIM_SOURCE_DIR) + "/scenarios/stand_push.yaml", {{"duration", "0.3"}});
  ASSERT_EQ(s.estimator.ft_offset_calibration_samples, 10);
  session::Session session(s);
  session.Reset();
  while (!session.finished()) session.Step();
  const estimator::FtOffsetCalibration* calibration = session.ft_offset_calibration();
  ASSERT_NE(calibration, nullptr);
  ASSERT_TRUE(calibration->done());
  const estimator::EogModel& model = session.estimator_model();
  for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
    const std::string& name = model.ft_sensors()[i].name;
    const bool leg = name.find("leg") != std::string::npos;
    EXPECT_EQ(calibration->samples_used(static_cast<int>(i)), leg ? 0 : 10) << name;
    const spatial::Wrench truth =
        session.simulator().noise().ForceTorqueOffset(session.estimator_map().sim_ft_of_estimator_ft[i], 0.03);
    const double error = (calibration->offsets()[i].force - truth.force).norm();
    if (leg) {
      EXPECT_EQ(calibration->offsets()[i].force.norm(), 0.0) << name;
    } else {
      // arms: found within 3 N (measured 1.4 and 2.4 N; 0.5 N when the datasheet friction held them
      // still; with the measured one they still sway from the start-up over the 10 samples)
      EXPECT_LT(error, 3.0) << name;
    }
  }
}

}  // namespace
}  // namespace forcesim::scenarios
