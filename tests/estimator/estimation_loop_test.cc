// The estimator's schedule: updates on every k-th sample, the start-up F/T offset calibration
// that publishes nothing until it is over, leaves out samples before its start time and sensors
// the skin reports touched, and then subtracts the offsets it found. Checked against a second,
// plain estimator on the same pose (the offsets are known by construction).
#include "estimator/estimation_loop.h"

#include <gtest/gtest.h>

#include <memory>

#include "tests/support/icub.h"

namespace forcesim::estimator {
namespace {

EogModel FixedBaseIcub() {
  return EogModel(LoadRobotDescription(test_support::IcubUrdf()), test_support::IcubEstimatorOptions(true));
}

// The no-contact F/T readings of the still robot at q = 0 (the oracle path, dq = ddq = 0).
std::vector<spatial::Wrench> NoContactReadings(const EogModel& model) {
  WholeBodyEstimator plain(model, EstimatorSettings::ForSensors(0, 0, false, 0));
  plain.input().q.setZero();
  plain.input().dq.setZero();
  plain.input().ddq.setZero();
  plain.UpdateWithExactDerivatives();
  return plain.data().predicted_ft;
}

// Sensor i reads the no-contact wrench plus an offset of (i + 1) x (1, -2, 3) N, (0.1, 0.2, -0.1) N m.
spatial::Wrench Offset(size_t i) {
  spatial::Wrench w;
  w.force = (i + 1.0) * Eigen::Vector3d(1, -2, 3);
  w.torque = (i + 1.0) * Eigen::Vector3d(0.1, 0.2, -0.1);
  return w;
}

void FillStillSample(const EogModel& model, const std::vector<spatial::Wrench>& readings, EstimationLoop& loop) {
  EogMeasurements& in = loop.input();
  in.q.setZero();
  in.dq.setZero();
  in.ddq.setZero();
  for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
    in.ft[i].force = readings[i].force + Offset(i).force;
    in.ft[i].torque = readings[i].torque + Offset(i).torque;
  }
}

TEST(EstimationLoop, UpdatesOnEveryKthSample) {
  const EogModel model = FixedBaseIcub();
  EstimationSchedule schedule;
  schedule.period_samples = 3;
  const EstimationLoop loop(model, EstimatorSettings::ForSensors(0, 0, false, 0), schedule);
  for (long sample = 0; sample < 10; ++sample) EXPECT_EQ(loop.IsDue(sample), sample % 3 == 0) << sample;
}

TEST(EstimationLoop, CalibratesTheOffsetsFromItsStartThenSubtractsThem) {
  const EogModel model = FixedBaseIcub();
  const std::vector<spatial::Wrench> readings = NoContactReadings(model);
  EstimationSchedule schedule;
  schedule.ft_offset_calibration_samples = 4;
  schedule.ft_offset_calibration_start = 0.005;  // samples at t < 5 ms are not calibration samples
  EstimationLoop loop(model, EstimatorSettings::ForSensors(0, 0, false, 0), schedule);
  ASSERT_NE(loop.ft_offset_calibration(), nullptr);
  int published_at = -1;
  for (int k = 0; k < 20 && published_at < 0; ++k) {
    FillStillSample(model, readings, loop);
    if (loop.Update(1e-3 * k, EstimationLoop::Derivatives::kExact)) published_at = k;
  }
  // samples 0-4 before the start, 5-8 calibrate, 9 is the first published
  EXPECT_EQ(published_at, 9);
  const FtOffsetCalibration& calibration = *loop.ft_offset_calibration();
  // the offsets within round-off of the sums of four samples (1e-9 N against readings of 100 N)
  for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
    EXPECT_EQ(calibration.samples_used(static_cast<int>(i)), 4) << model.ft_sensors()[i].name;
    EXPECT_LT((calibration.offsets()[i].force - Offset(i).force).norm(), 1e-9) << model.ft_sensors()[i].name;
    EXPECT_LT((calibration.offsets()[i].torque - Offset(i).torque).norm(), 1e-9) << model.ft_sensors()[i].name;
    // what the estimator saw in the published update: the readings without their offsets
    EXPECT_LT((loop.estimator().measurements().ft[i].force - readings[i].force).norm(), 1e-9);
  }
}

// A sensor whose distal side the skin reports touched in every sample is left uncalibrated
// (offset zero, as iCub's legs on the ground); the others calibrate as usual.
TEST(EstimationLoop, ASensorTouchedThroughoutIsNotCalibrated) {
  const EogModel model = FixedBaseIcub();
  const std::vector<spatial::Wrench> readings = NoContactReadings(model);
  const int touched_sensor = 0;
  const int subgraph = model.ft_sensors()[touched_sensor].child_subgraph;
  const int node = model.subgraphs()[subgraph].nodes.back();
  int link = -1;
  for (size_t l = 0; l < model.link_frames().size() && link < 0; ++l)
    if (model.link_frames()[l].node == node) link = static_cast<int>(l);
  ASSERT_GE(link, 0);
  EstimationSchedule schedule;
  schedule.ft_offset_calibration_samples = 3;
  EstimationLoop loop(model, EstimatorSettings::ForSensors(0, 0, false, 0), schedule);
  for (int k = 0; k < 4; ++k) {
    FillStillSample(model, readings, loop);
    loop.input().contacts = {{link, Eigen::Vector3d::Zero()}};
    EXPECT_EQ(loop.Update(1e-3 * k, EstimationLoop::Derivatives::kExact), k == 3) << k;
  }
  const FtOffsetCalibration& calibration = *loop.ft_offset_calibration();
  EXPECT_EQ(calibration.samples_used(touched_sensor), 0);
  EXPECT_EQ(calibration.offsets()[touched_sensor].force.norm(), 0.0);
  EXPECT_EQ(calibration.samples_used(1), 3) << model.ft_sensors()[1].name;
}

// The calib service called on request: the offsets change by +1 N on every force axis after the
// start-up calibration; a request with sensor 0 kept recalibrates the others to the new offsets
// over as many updates and leaves sensor 0's as it was; a second request while one is under way
// changes nothing; Reset() forgets them.
TEST(EstimationLoop, ARequestedRecalibrationKeepsTheMarkedSensors) {
  const EogModel model = FixedBaseIcub();
  const std::vector<spatial::Wrench> readings = NoContactReadings(model);
  EstimationSchedule schedule;
  schedule.ft_offset_calibration_samples = 3;
  EstimationLoop loop(model, EstimatorSettings::ForSensors(0, 0, false, 0), schedule);
  const size_t sensors = model.ft_sensors().size();
  auto update = [&](int k, double extra) {
    FillStillSample(model, readings, loop);
    for (auto& w : loop.input().ft) w.force += Eigen::Vector3d::Constant(extra);
    return loop.Update(1e-3 * k, EstimationLoop::Derivatives::kExact);
  };
  for (int k = 0; k < 4; ++k) update(k, 0.0);  // 3 calibrate, the 4th is published
  std::vector<bool> keep(sensors, false);
  keep[0] = true;
  loop.RequestRecalibration(keep);
  for (int k = 4; k < 10; ++k) {
    update(k, 1.0);
    if (k == 5) loop.RequestRecalibration();  // under way: ignored
  }
  ASSERT_EQ(loop.recalibrations().size(), 1u);
  const FtOffsetRecalibration& r = loop.recalibrations()[0];
  EXPECT_TRUE(r.requested);
  EXPECT_NEAR(r.start, 4e-3, 1e-12);
  EXPECT_NEAR(r.end, 6e-3, 1e-12);  // three updates
  EXPECT_EQ(r.after[0].force, r.before[0].force);
  for (size_t i = 1; i < sensors; ++i)
    EXPECT_LT((r.after[i].force - Offset(i).force - Eigen::Vector3d::Constant(1.0)).norm(), 1e-9) << i;
  EXPECT_EQ(loop.scheduled_recalibrations_not_reached(), 0u);
  loop.Reset();
  EXPECT_TRUE(loop.recalibrations().empty());
}

// A robot standing still on its left leg (floating base), each sensor reading what that stance
// gives (ft_prediction.h) plus its offset. Declared, the leg's contact makes the leg's sensor
// calibrate against the other side's prediction and every offset comes out; undeclared, the
// leg's offset takes the robot's weight; with both legs declared, their sensors, touched on both
// sides, are left uncalibrated and the arms' still calibrate.
TEST(EstimationLoop, DeclaredContactsCalibrateEachSensorFromItsFreeSide) {
  const EogModel model(LoadRobotDescription(test_support::IcubUrdf()), test_support::IcubEstimatorOptions(false));
  int leg = -1, other_leg = -1, arm = -1;
  for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
    const std::string& name = model.ft_sensors()[i].name;
    (name == "l_leg_ft" ? leg : name == "r_leg_ft" ? other_leg : arm) = static_cast<int>(i);
  }
  ASSERT_TRUE(leg >= 0 && other_leg >= 0 && arm >= 0);
  WholeBodyEstimator plain(model, EstimatorSettings::ForSensors(0, 0, false, 0));
  for (int j = 0; j < model.num_joints(); ++j) plain.input().q(j) = 0.05 * (j % 7) - 0.15;
  plain.input().dq.setZero();
  plain.input().ddq.setZero();
  plain.input().imu_linear_acceleration << 0.3, -0.2, 9.8;  // gravity, up to a tilt
  plain.UpdateWithExactDerivatives();
  DistalContactPrediction stance(model);
  PredictForceTorqueWithDistalContacts(model, plain.data(), stance);
  std::vector<spatial::Wrench> readings = plain.data().predicted_ft;
  readings[leg] = stance.predicted_ft[leg];
  auto calibrate = [&](const std::vector<int>& declared) {
    EstimationSchedule schedule;
    schedule.ft_offset_calibration_samples = 3;
    schedule.ft_offset_calibration_contact_subgraphs = declared;
    auto loop = std::make_unique<EstimationLoop>(model, EstimatorSettings::ForSensors(0, 0, false, 0), schedule);
    for (int k = 0; k < 3; ++k) {
      EogMeasurements& in = loop->input();
      in = plain.input();
      for (size_t i = 0; i < model.ft_sensors().size(); ++i)
        in.ft[i] = {readings[i].force + Offset(i).force, readings[i].torque + Offset(i).torque};
      loop->Update(1e-3 * k, EstimationLoop::Derivatives::kExact);
    }
    return loop;
  };
  const int stance_subgraph = model.ft_sensors()[leg].child_subgraph;
  const auto declared = calibrate({stance_subgraph});
  EXPECT_EQ(declared->calibration_sides()[leg], EstimationLoop::CalibrationSide::kProximal);
  EXPECT_EQ(declared->calibration_sides()[arm], EstimationLoop::CalibrationSide::kDistal);
  for (size_t i = 0; i < model.ft_sensors().size(); ++i) {
    const spatial::Wrench& o = declared->ft_offset_calibration()->offsets()[i];
    EXPECT_LT((o.force - Offset(i).force).norm(), 1e-9) << model.ft_sensors()[i].name;
    EXPECT_LT((o.torque - Offset(i).torque).norm(), 1e-9) << model.ft_sensors()[i].name;
  }
  const auto undeclared = calibrate({});
  EXPECT_GT((undeclared->ft_offset_calibration()->offsets()[leg].force - Offset(leg).force).norm(), 100.0);
  const auto both = calibrate({stance_subgraph, model.ft_sensors()[other_leg].child_subgraph});
  EXPECT_EQ(both->calibration_sides()[leg], EstimationLoop::CalibrationSide::kNeither);
  EXPECT_EQ(both->ft_offset_calibration()->samples_used(leg), 0);
  EXPECT_EQ(both->ft_offset_calibration()->samples_used(other_leg), 0);
  EXPECT_EQ(both->ft_offset_calibration()->samples_used(arm), 3);
  EXPECT_LT((both->ft_offset_calibration()->offsets()[arm].force - Offset(arm).force).norm(), 1e-9);
}

TEST(EstimationLoop, WithoutACalibrationEveryUpdatePublishes) {
  const EogModel model = FixedBaseIcub();
  EstimationLoop loop(model, EstimatorSettings::ForSensors(0, 0, false, 0), EstimationSchedule{});
  EXPECT_EQ(loop.ft_offset_calibration(), nullptr);
  FillStillSample(model, NoContactReadings(model), loop);
  EXPECT_TRUE(loop.Update(0.0, EstimationLoop::Derivatives::kExact));
}

}  // namespace
}  // namespace forcesim::estimator
