// Faults of the robot's own sensors on a synthetic frame whose every value is known at every
// time: each kind's effect in closed form inside its window and none outside, the same streams
// from the same seed, and every wrong channel named.
#include "sim/sensor_faults.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace forcesim::sim {
namespace {

const SensorChannelNames kNames{{"l_arm_ft", "r_arm_ft"}, {"l_elbow", "l_knee", "torso_yaw"}, {"m0", "m1"}};

// The value every channel reads before faults: a ramp of its own, so that a held value shows.
double Clean(int channel, double t) { return 1.0 + channel + 10.0 * t; }

sensors::SensorFrame Frame(double t) {
  sensors::SensorFrame f;
  f.time = t;
  f.ft.resize(2);
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 3; ++k) {
      f.ft[i].force(k) = Clean(6 * i + k, t);
      f.ft[i].torque(k) = Clean(6 * i + 3 + k, t);
    }
  for (int k = 0; k < 3; ++k) {
    f.imu.angular_velocity(k) = Clean(20 + k, t);
    f.imu.linear_acceleration(k) = Clean(23 + k, t);
    f.imu.angular_acceleration(k) = Clean(26 + k, t);
  }
  f.joint_positions = Eigen::Vector3d(Clean(30, t), Clean(31, t), Clean(32, t));
  f.motor_positions = Eigen::Vector2d(Clean(40, t), Clean(41, t));
  f.sampled_at = {{t, t}, t, Eigen::Vector3d::Constant(t), Eigen::Vector2d::Constant(t)};  // all received now
  return f;
}

constexpr double kDt = 0.001;

// Runs the faults over 0..0.1 s and calls check(t, frame) on each frame after them.
void RunFrames(SensorFaults& faults, const std::function<void(double, const sensors::SensorFrame&)>& check) {
  faults.Reset();
  for (int n = 0; n <= 100; ++n) {
    sensors::SensorFrame f = Frame(n * kDt);
    faults.Apply(f, kDt);
    check(n * kDt, f);
  }
}

SensorFault Fault(const std::string& channel, SensorFault::Kind kind, double magnitude = 0) {
  SensorFault f;
  f.channel = channel;
  f.kind = kind;
  f.start = 0.02;
  f.duration = 0.05;  // [0.02, 0.07)
  f.magnitude = magnitude;
  return f;
}

bool Inside(double t) { return t >= 0.02 - 1e-9 && t < 0.07 - 1e-9; }

TEST(SensorFaults, EachKindInClosedFormInsideItsWindowOnly) {
  using Kind = SensorFault::Kind;
  struct Case {
    SensorFault fault;
    std::function<double(double)> expected;  // on ft.l_arm_ft.force.y (channel 1) at t
  };
  const std::string y = "ft.l_arm_ft.force.y";
  const std::vector<Case> cases = {
      {Fault(y, Kind::kSaturation, 1.2), [](double t) { return std::min(Clean(1, t), 1.2); }},
      {Fault(y, Kind::kDropout), [](double) { return Clean(1, 0.019); }},  // the last value before
      {Fault(y, Kind::kOffset, -0.5), [](double t) { return Clean(1, t) - 0.5; }},
      {Fault(y, Kind::kDrift, 2.0), [](double t) { return Clean(1, t) + 2.0 * (t - 0.02); }},
      {Fault(y, Kind::kSpike, 7.0), [](double t) { return Clean(1, t) + (std::abs(t - 0.02) < 1e-9 ? 7.0 : 0.0); }},
  };
  for (const Case& c : cases) {
    SensorFaults faults({c.fault}, kNames, 3);
    RunFrames(faults, [&](double t, const sensors::SensorFrame& f) {
      const double want = Inside(t) ? c.expected(t) : Clean(1, t);
      EXPECT_NEAR(f.ft[0].force.y(), want, 1e-12) << SensorFaultKindNames()[int(c.fault.kind)] << " at " << t;
      EXPECT_EQ(f.ft[0].force.x(), Clean(0, t));  // the other axes untouched
      EXPECT_EQ(f.ft[1].force.y(), Clean(7, t));
    });
  }
  // nan: every axis of the sensor, inside only
  SensorFaults nan({Fault("ft.r_arm_ft", Kind::kNan)}, kNames, 3);
  RunFrames(nan, [&](double t, const sensors::SensorFrame& f) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(std::isnan(f.ft[1].force(k)), Inside(t)) << t;
      EXPECT_EQ(std::isnan(f.ft[1].torque(k)), Inside(t)) << t;
    }
    EXPECT_EQ(f.ft[0].torque.z(), Clean(5, t));
  });
}

// 2 of every 5 frames lost from the start: those hold the last received value, the others pass.
TEST(SensorFaults, BurstLossHoldsTheLostFrames) {
  SensorFault f = Fault("encoder.l_knee", SensorFault::Kind::kBurstLoss);
  f.lost = 2, f.of = 5;
  SensorFaults faults({f}, kNames, 3);
  double last_received = 0, last_received_at = 0;
  RunFrames(faults, [&](double t, const sensors::SensorFrame& frame) {
    const long n = std::lround((t - 0.02) / kDt);
    const bool lost = Inside(t) && n % 5 < 2;
    if (!lost) last_received = Clean(31, t), last_received_at = t;
    EXPECT_NEAR(frame.joint_positions(1), last_received, 1e-12) << t;
    EXPECT_EQ(frame.sampled_at.joints(1), last_received_at) << t;  // stale on a lost frame
    EXPECT_EQ(frame.sampled_at.joints(0), t);
  });
}

// Each fault's target, its channel resolved: the unit and its index in the layout's order.
TEST(SensorFaults, TargetsAreTheChannelsUnits) {
  using Unit = SensorFaults::Target::Unit;
  SensorFaults faults(
      {Fault("ft.r_arm_ft.torque.z", SensorFault::Kind::kNan), Fault("imu.angular_velocity.x", SensorFault::Kind::kNan),
       Fault("encoder.torso_yaw", SensorFault::Kind::kNan), Fault("motor_encoder.m1", SensorFault::Kind::kNan)},
      kNames, 3);
  const std::vector<std::pair<Unit, int>> expected = {
      {Unit::kForceTorque, 1}, {Unit::kImu, 0}, {Unit::kJoint, 2}, {Unit::kMotor, 1}};
  for (size_t f = 0; f < expected.size(); ++f) {
    EXPECT_EQ(faults.TargetOf(f).unit, expected[f].first) << f;
    EXPECT_EQ(faults.TargetOf(f).index, expected[f].second) << f;
  }
}

// The whole IMU ("imu"): its nine axes, as one frame.
TEST(SensorFaults, TheWholeImuIsNineAxes) {
  SensorFaults nan({Fault("imu", SensorFault::Kind::kNan)}, kNames, 3);
  RunFrames(nan, [&](double t, const sensors::SensorFrame& f) {
    EXPECT_EQ(f.imu.angular_velocity.array().isNaN().count(), Inside(t) ? 3 : 0) << t;
    EXPECT_EQ(f.imu.linear_acceleration.array().isNaN().count(), Inside(t) ? 3 : 0) << t;
    EXPECT_EQ(f.imu.angular_acceleration.array().isNaN().count(), Inside(t) ? 3 : 0) << t;
    EXPECT_EQ(f.joint_positions(0), Clean(30, t));
  });
}

// A dropout holds the value and its sample time: the software sees the channel's age grow from
// the fault's start and come back to zero at its end; every other channel stays fresh.
TEST(SensorFaults, ADropoutHoldsTheSampleTime) {
  for (const char* channel : {"ft.r_arm_ft.torque.z", "imu.angular_velocity", "motor_encoder.m1"}) {
    SensorFaults faults({Fault(channel, SensorFault::Kind::kDropout)}, kNames, 3);
    RunFrames(faults, [&](double t, const sensors::SensorFrame& f) {
      const double held_at = Inside(t) ? 0.019 : t;
      const std::string c = channel;
      EXPECT_NEAR(c[0] == 'f'   ? f.sampled_at.ft[1]
                  : c[0] == 'i' ? f.sampled_at.imu
                                : f.sampled_at.motors(1),
                  held_at, 1e-12)
          << channel << " at " << t;
      EXPECT_EQ(f.sampled_at.ft[0], t);
      EXPECT_EQ(f.sampled_at.motors(0), t);
      if (c[0] != 'i') {
        EXPECT_EQ(f.sampled_at.imu, t);
      }
    });
  }
}

// Garbage within its bound and the bias walk's spread as a random walk's, both the same from the
// same seed and different from another.
TEST(SensorFaults, RandomKindsAreSeededAndBounded) {
  using Kind = SensorFault::Kind;
  auto stream = [&](uint64_t seed, Kind kind, double magnitude) {
    SensorFault f = Fault("imu.angular_velocity.z", kind, magnitude);
    f.start = 0, f.duration = 1e9;
    SensorFaults faults({f}, kNames, seed);
    std::vector<double> out;
    RunFrames(faults, [&](double t, const sensors::SensorFrame& frame) {
      out.push_back(frame.imu.angular_velocity.z() - Clean(22, t));
    });
    return out;
  };
  const std::vector<double> a = stream(5, Kind::kGarbage, 3.0), b = stream(5, Kind::kGarbage, 3.0),
                            c = stream(6, Kind::kGarbage, 3.0);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (size_t n = 0; n < a.size(); ++n) EXPECT_LE(std::abs(a[n] + Clean(22, n * kDt)), 3.0);  // the value is garbage
  // bias walk: variance magnitude^2 t; over many seeds the spread at 0.1 s is 0.05 sqrt(0.1)
  double sum_sq = 0;
  const int seeds = 400;
  for (int s = 0; s < seeds; ++s) sum_sq += std::pow(stream(100 + s, Kind::kBiasWalk, 0.05).back(), 2);
  const double expected = 0.05 * std::sqrt(0.101);  // 101 frames of 1 ms
  EXPECT_NEAR(std::sqrt(sum_sq / seeds), expected, 0.1 * expected);
}

TEST(SensorFaults, WrongChannelsAreNamed) {
  auto error = [](const std::string& channel, SensorFault::Kind kind = SensorFault::Kind::kOffset) {
    try {
      SensorFaults({Fault(channel, kind)}, kNames, 1);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
      error("ft.l_leg_ft").find("'ft.l_leg_ft': unknown F/T sensor 'l_leg_ft'; the sensors are: l_arm_ft, r_arm_ft"),
      std::string::npos);
  EXPECT_NE(error("ft.l_arm_ft.force.w").find("expected an axis x, y or z"), std::string::npos);
  EXPECT_NE(error("ft.l_arm_ft.moment").find("expected ft.<sensor>, ft.<sensor>.force or .torque"), std::string::npos);
  EXPECT_NE(error("imu.magnetometer").find("expected imu, imu.angular_velocity"), std::string::npos);
  EXPECT_NE(error("encoder.l_wrist").find("unknown joint 'l_wrist'"), std::string::npos);
  EXPECT_NE(error("motor_encoder.m7").find("unknown motor 'm7'"), std::string::npos);
  EXPECT_NE(error("skin.l_hand").find("expected ft.<sensor>"), std::string::npos);
  EXPECT_NE(error("encoder.l_knee", SensorFault::Kind::kBurstLoss).find("burst_loss: expected 0 < lost <= of"),
            std::string::npos);
}

}  // namespace
}  // namespace forcesim::sim
