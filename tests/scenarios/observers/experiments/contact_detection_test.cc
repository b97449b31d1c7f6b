// Contact detection (thesis eq. 6.1) with realistic sensors, graded against the truth: over 10 s of
// free motion no false positive at eta = 6 x the no-contact RMS of the start-up second; a 7.2 N push
// on the hand is detected within 20 ms and released within 50 ms; a pure couple is seen only by the
// full-wrench residual.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "estimator/contact_detector.h"
#include "scenarios/app/runner.h"
#include "scenarios/config/scenario.h"
#include "scenarios/observers/experiments/contact_detection_observer.h"
#include "scenarios/session/session.h"

namespace forcesim::scenarios::experiments {
namespace {

config::Scenario DefaultWithDetection(double duration, bool push) {
  config::Scenario s = config::DefaultScenario();
  s.duration = duration;
  s.noise = sim::SensorNoiseSettings::Fine();
  s.contact_detection = true;
  if (!push) s.pushes.clear();
  return s;
}

int Sensor(const session::Session& session, const std::string& name) {
  return session.estimator_model().FindForceTorqueSensor(name);
}

TEST(ContactDetection, NoFalsePositiveOverTenSecondsOfFreeMotion) {
  for (const auto residual :
       {estimator::ContactDetectorSettings::Residual::kForce, estimator::ContactDetectorSettings::Residual::kWrench}) {
    config::Scenario s = DefaultWithDetection(10.0, false);
    s.contact_detector.residual = residual;
    session::Session session(s);
    ContactDetectionObserver grading(session);
    app::RunSession(session, {&grading});
    for (size_t i = 0; i < grading.grades().size(); ++i) {
      EXPECT_EQ(grading.grades()[i].false_positive_seconds, 0.0) << session.estimator_model().ft_sensors()[i].name;
      EXPECT_GT(session.contact_detector()->threshold()[i], 0.0);
    }
    // the moving left arm's threshold is set by its own start-up residual, not a guess
    if (residual == estimator::ContactDetectorSettings::Residual::kForce) {
      EXPECT_LT(session.contact_detector()->threshold()[Sensor(session, "l_arm_ft")], 7.2);
    }
  }
}

TEST(ContactDetection, APushOnTheHandIsDetectedWithin20msAndReleasedWithin50ms) {
  session::Session session(
      DefaultWithDetection(5.0, true));  // the default push: 7.2 N on the left hand from 2 s to 4 s
  ContactDetectionObserver grading(session);
  app::RunSession(session, {&grading});
  const auto& arm = grading.grades()[Sensor(session, "l_arm_ft")];
  EXPECT_EQ(arm.onsets, 1);
  EXPECT_EQ(arm.detected_onsets, 1);
  EXPECT_LE(arm.worst_onset_latency, 0.020);
  EXPECT_LE(arm.worst_offset_latency, 0.050);
  EXPECT_EQ(arm.false_positive_seconds, 0.0);
  EXPECT_LE(arm.missed_seconds, 0.025);
  // the other limbs feel nothing
  for (const char* other : {"r_arm_ft", "l_leg_ft", "r_leg_ft"}) {
    EXPECT_EQ(grading.grades()[Sensor(session, other)].onsets, 0) << other;
    EXPECT_EQ(grading.grades()[Sensor(session, other)].false_positive_seconds, 0.0) << other;
  }
}

// A pure couple on the hand (no force): the force residual of eq. 6.1 cannot see it, the wrench
// residual does, and it keeps the free-motion record clean.
TEST(ContactDetection, TheWrenchResidualSeesACoupleTheForceResidualMisses) {
  auto grade_couple = [](estimator::ContactDetectorSettings::Residual residual) {
    config::Scenario s = DefaultWithDetection(5.0, true);
    s.pushes[0].force_world = Eigen::Vector3d::Zero();
    s.pushes[0].torque_world = Eigen::Vector3d(
        0.0, 1.5, 0.0);  // [N m], world frame: a twist of the hand (0.8 N m stays below eta: residual 4.7)
    s.contact_detector.residual = residual;
    session::Session session(s);
    ContactDetectionObserver grading(session);
    app::RunSession(session, {&grading});
    return grading.grades()[Sensor(session, "l_arm_ft")];
  };
  const auto force = grade_couple(estimator::ContactDetectorSettings::Residual::kForce);
  const auto wrench = grade_couple(estimator::ContactDetectorSettings::Residual::kWrench);
  EXPECT_EQ(force.detected_onsets, 0);
  EXPECT_GT(force.missed_seconds, 1.5);
  EXPECT_EQ(wrench.detected_onsets, 1);
  EXPECT_LE(wrench.worst_onset_latency, 0.020);
  EXPECT_LE(wrench.missed_seconds, 0.025);
  EXPECT_LE(wrench.worst_offset_latency, 0.050);
  // the only detection without contact is the release after it (measured 2 ms)
  EXPECT_LE(wrench.false_positive_seconds, wrench.worst_offset_latency + 1e-9);
}

// The wrench residual's normalisers are the calibration window's: on stationary white noise its RMS
// stays at 1 (the force and torque parts each at their no-contact RMS) however long the run, and
// eta = k = 6 is never reached.
TEST(ContactDetection, TheWrenchResidualIsStationaryOnStationaryNoise) {
  estimator::ContactDetectorSettings settings;
  settings.residual = estimator::ContactDetectorSettings::Residual::kWrench;
  estimator::ContactDetector detector(1, settings, 1e-3);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> force(0, 0.3), torque(0, 0.01);
  std::vector<spatial::Wrench> measured(1), predicted(1);
  double sum_squares = 0, worst = 0;
  long late = 0;
  for (long k = 0; k < 100000; ++k) {  // 100 s at 1 kHz
    measured[0].force = Eigen::Vector3d(force(rng), force(rng), force(rng));
    measured[0].torque = Eigen::Vector3d(torque(rng), torque(rng), torque(rng));
    detector.Update(measured, predicted);
    if (k < 50000) continue;
    sum_squares += detector.residual()[0] * detector.residual()[0];
    worst = std::max(worst, detector.residual()[0]);
    ++late;
    ASSERT_FALSE(detector.contact()[0]) << k;
  }
  EXPECT_NEAR(std::sqrt(sum_squares / late), 1.0, 0.05);  // 50 to 100 s after the start
  EXPECT_LT(worst, 3.5);                                  // sqrt(chi^2_6 / 6) beyond 3.5 has a probability of 1e-15
}

TEST(ContactDetection, BadSettingsAreRejected) {
  EXPECT_THROW(estimator::ContactDetector(0, {}, 1e-3), std::invalid_argument);
  estimator::ContactDetectorSettings bad;
  bad.release_ratio = 1.5;
  EXPECT_THROW(estimator::ContactDetector(4, bad, 1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace forcesim::scenarios::experiments