// wholeBodyDynamics' front end (estimator/low_pass_front_end.h): the Tustin first-order filter
// against its closed-form step response and the coefficients computed from whole-body-estimators'
// formula for its iCub setting (3 Hz at 10 ms), its gain at the cut-off, and what the front end
// does to each stream: filtered, zeroed, or left out while flagged.
#include "estimator/low_pass_front_end.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/support/icub.h"

namespace forcesim::estimator {
namespace {

// A unit step from rest: y[k] = 1 - (1 - b) a^k with b = Ts / (2 tau + Ts), a = 1 - 2 b; at 3 Hz
// and 10 ms, b = 0.08613 and the pole a = 0.82774 (the device's filters.cpp formula by hand).
TEST(FirstOrderLowPass, StepResponseIsTheRecursionsClosedForm) {
  FirstOrderLowPass filter(2, 3.0, 0.01);
  const double tau = 1 / (2 * M_PI * 3.0), b = 0.01 / (2 * tau + 0.01), a = 1 - 2 * b;
  EXPECT_NEAR(b, 0.08613, 5e-6);
  EXPECT_NEAR(a, 0.82774, 5e-6);
  for (int k = 0; k < 200; ++k) {
    Eigen::VectorXd u(2);
    u << 1.0, -2.0;
    filter.Filter(u);
    const double y = 1 - (1 - b) * std::pow(a, k);
    EXPECT_NEAR(u(0), y, 1e-12) << k;
    EXPECT_NEAR(u(1), -2 * y, 1e-12) << k;
  }
  filter.Reset();
  Eigen::VectorXd u = Eigen::VectorXd::Ones(2);
  filter.Filter(u);
  EXPECT_NEAR(u(0), b, 1e-15);  // from rest again
}

// A sine at the cut-off comes out at 1/sqrt(2) (Tustin without prewarping: -3 dB at 2.99 Hz).
TEST(FirstOrderLowPass, TheCutOffHalvesThePower) {
  FirstOrderLowPass filter(1, 3.0, 0.01);
  double peak = 0;
  for (int k = 0; k < 1000; ++k) {
    Eigen::VectorXd u(1);
    u << std::sin(2 * M_PI * 3.0 * 0.01 * k);
    filter.Filter(u);
    if (k > 500) peak = std::max(peak, std::abs(u(0)));
  }
  EXPECT_NEAR(peak, 1 / std::sqrt(2.0), 0.01);
}

TEST(LowPassFrontEnd, FiltersZeroesAndLeavesFlaggedSensorsOut) {
  const EogModel model(LoadRobotDescription(test_support::IcubUrdf()), test_support::IcubEstimatorOptions(false));
  LowPassFrontEnd front_end(model, LowPassFrontEndSettings{}, 0.01);
  FirstOrderLowPass reference(1, 3.0, 0.01);
  EogMeasurements in(model);
  InputFlags flags = EogData(model).input_flags;
  for (int k = 0; k < 5; ++k) {
    for (auto& w : in.ft) w.force.setConstant(10.0), w.torque.setConstant(1.0);
    in.imu_angular_velocity.setConstant(0.5);
    in.imu_linear_acceleration << 0, 0, 9.81;
    in.imu_angular_acceleration.setConstant(3.0);
    in.dq.setConstant(0.2);
    in.ddq.setConstant(4.0);
    const bool flagged = k == 2;  // sensor 1 NaN at this update
    flags.ft[1] = flagged ? InputFlag::kNotFinite : InputFlag::kValid;
    if (flagged) in.ft[1].force.setConstant(std::numeric_limits<double>::quiet_NaN());
    front_end.Apply(in, flags);
    Eigen::VectorXd r(1);
    r << 10.0;
    reference.Filter(r);
    EXPECT_NEAR(in.ft[0].force.x(), r(0), 1e-12) << k;
    EXPECT_NEAR(in.ft[0].torque.z(), r(0) / 10, 1e-12) << k;
    EXPECT_NEAR(in.dq(3), r(0) / 50, 1e-12) << k;
    EXPECT_NEAR(in.imu_linear_acceleration.z(), r(0) * 0.981, 1e-12) << k;
    EXPECT_EQ(in.imu_angular_acceleration.norm(), 0.0);  // the device's angularAcc.zero()
    EXPECT_EQ(in.ddq.norm(), 0.0);                       // useJointAcceleration false
    if (flagged) {
      EXPECT_TRUE(std::isnan(in.ft[1].force.x()));
    }
  }
  // sensor 1 saw four samples, not five: its filter is one step behind sensor 0's
  FirstOrderLowPass four(1, 3.0, 0.01);
  Eigen::VectorXd r(1);
  for (int k = 0; k < 4; ++k) {
    r << 10.0;
    four.Filter(r);
  }
  EXPECT_NEAR(in.ft[1].force.x(), r(0), 1e-12);
}

}  // namespace
}  // namespace forcesim::estimator
