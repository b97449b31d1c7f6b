// The per-tick calls allocate nothing on the heap: one estimator tick (32 joints, floating base
// from the IMU, one contact per sub-graph, differentiated encoders and gyro), one control-law
// tick, and one whole Session::Step() (controllers, actuation, physics, frames, estimator).
// malloc itself is interposed (glibc's __libc_malloc does the work), so Eigen's temporaries and
// operator new are both counted.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>

#include "controllers/joint_pd.h"
#include "estimator/whole_body_estimator.h"
#include "scenarios/config/scenario.h"
#include "scenarios/session/estimator_bridge.h"
#include "scenarios/session/session.h"
#include "sim/simulator.h"
#include "tests/support/icub.h"

extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* p, size_t size);
}

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

extern "C" void* malloc(size_t size) {
  if (counting) ++allocations;
  return __libc_malloc(size);
}
extern "C" void* calloc(size_t count, size_t size) {
  if (counting) ++allocations;
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* p, size_t size) {
  if (counting) ++allocations;
  return __libc_realloc(p, size);
}

namespace forcesim {
namespace {

TEST(EstimatorAllocation, TickAllocatesNothing) {
  sim::SensorNoiseSettings noise = sim::SensorNoiseSettings::Realistic();
  sim::Simulator sim(std::string(FORCESIM_MODELS_DIR) + "/icub_mjcf/icub_floating.xml", noise);
  for (const char* link : {"l_forearm", "r_hand", "l_lower_leg", "r_upper_leg", "chest", "l_hand"}) {
    sim::Push push;
    push.link = link;
    push.point_in_link << 0.01, 0.02, 0.03;
    push.force_world << 5, -3, 2;
    push.duration = 10;
    sim.AddPush(push);
  }
  const estimator::EogModel model(
      estimator::LoadRobotDescription(std::string(FORCESIM_MODELS_DIR) + "/icub_urdf/icub.urdf"),
      test_support::IcubEstimatorOptions(false, Eigen::Vector3d(0, 0, -9.81)));
  const scenarios::session::SimEstimatorMap map(model, sim.layout());
  estimator::WholeBodyEstimator estimator(model, estimator::EstimatorSettings::ForSensors(200000, 0, false, 0.0055));
  ASSERT_EQ(model.num_joints(), 32);

  long worst = 0;
  for (int tick = 0; tick < 50; ++tick) {
    sim.Tick();
    ASSERT_EQ(sim.sensors().skin.size(), 6u);  // two contacts in the left arm's sub-graph
    allocations = 0;
    counting = true;
    scenarios::session::CopySensorFrame(sim.sensors(), map, estimator.input());
    estimator.Update();
    scenarios::session::CopyExactDerivatives(sim.truth(), map, estimator.input());
    estimator.UpdateWithExactDerivatives();
    counting = false;
    worst = std::max(worst, allocations.load());
  }
  for (const auto& g : estimator.data().subgraphs) EXPECT_TRUE(g.contact);
  EXPECT_EQ(worst, 0) << "heap allocations in one estimator tick";

  // The counter sees both kinds: an Eigen temporary and a growing std::vector.
  Eigen::VectorXd a = Eigen::VectorXd::Ones(40);
  allocations = 0;
  counting = true;
  Eigen::VectorXd b = a * 2.0;
  counting = false;
  EXPECT_GE(allocations.load(), 1);
  allocations = 0;
  counting = true;
  std::vector<double> grow;
  grow.push_back(b(0));
  counting = false;
  EXPECT_GE(allocations.load(), 1);
}

TEST(ControllerAllocation, JointPdLawTickAllocatesNothing) {
  const scenarios::config::Scenario scenario = scenarios::config::DefaultScenario();
  ASSERT_EQ(scenario.controllers.size(), 1u);
  controllers::JointPdLaw law(scenario.controllers[0].setup);
  sensors::SensorFrame sensors;
  sensors.joint_positions = Eigen::VectorXd::LinSpaced(32, -0.5, 0.5);
  controllers::ControllerInput input;
  input.sensors = &sensors;
  input.joint_position_reference = Eigen::VectorXd::Zero(32);
  input.joint_velocity_reference = Eigen::VectorXd::Zero(32);
  controllers::ActuatorCommand command = controllers::ActuatorCommand::Idle(32, 0);
  command.joint_torque = Eigen::VectorXd::Zero(32);
  long worst = 0;
  for (int tick = 0; tick < 20; ++tick) {
    sensors.joint_positions.array() += 1e-3;
    allocations = 0;
    counting = true;
    law.Update(input, command);
    counting = false;
    worst = std::max(worst, allocations.load());
  }
  EXPECT_EQ(worst, 0) << "heap allocations in one control-law tick";
  EXPECT_NE(command.joint_torque.norm(), 0.0);
}

// The most heap allocations any of `ticks` session steps made.
long WorstAllocationsPerStep(scenarios::session::Session& session, int ticks) {
  long worst = 0;
  for (int tick = 0; tick < ticks; ++tick) {
    allocations = 0;
    counting = true;
    session.Step();
    counting = false;
    worst = std::max(worst, allocations.load());
  }
  return worst;
}

TEST(SessionAllocation, DecoupledPositionControlStepAllocatesNothing) {
  const scenarios::config::Scenario scenario = scenarios::config::LoadScenarioText(R"(name: decoupled
scene: icub_mjcf/scene.xml
duration: 1
noise: realistic
decoupling: {reflected_link_inertia: true, load_torque: true}
controllers:
  - {law: position, groups: [left_arm, right_arm], gains: {kp: 100, kd: 20}}
  - {law: joint_pd, groups: [torso, head, left_leg, right_leg]}
trajectory:
  - {joint: l_elbow, type: sine, amplitude: 0.3, frequency: 1}
)",
                                                                                   "<test>", "");
  scenarios::session::Session session(scenario);
  EXPECT_EQ(WorstAllocationsPerStep(session, 60), 0) << "heap allocations in one step with the decoupled position law";
  EXPECT_NE(session.command().joint_acceleration.norm(), 0.0);
}

// The thesis' loop: impedance and torque laws on the virtual torques, the gravity compensator, the
// command filter and Coulomb compensation, a gain change inside the measured ticks, contact
// detection.
TEST(SessionAllocation, ImpedanceWithGravityCompensationStepAllocatesNothing) {
  const scenarios::config::Scenario scenario = scenarios::config::LoadScenarioText(R"(name: impedance
scene: icub_mjcf/scene.xml
duration: 1
noise: icub_2010
estimator: {period: 0.002, ft_offset_calibration: {start: 0, samples: 2}}
gravity_compensation: {period: 0.004}
contact_detection: {calibration_time: 0.01}
decoupling: {load_torque: true, command_filter_cutoff: 3, coulomb_compensation: 1, coulomb_at_rest: true}
controllers:
  - law: impedance
    groups: right_arm
    gains: {stiffness: 30, damping: 3, inertia: 0.05, gravity_compensation: 1, ki: 1}
    schedule: [{time: 0.03, gains: {stiffness: 10}}]
  - {law: torque, groups: left_arm, gains: {gravity_compensation: 1}}
  - {law: position, groups: [torso, head, left_leg, right_leg]}
pushes:
  - {link: r_hand, force: [0, 0, -5], start: 0.02, duration: 1}
)",
                                                                                   "<test>", "");
  scenarios::session::Session session(scenario);
  EXPECT_EQ(WorstAllocationsPerStep(session, 60), 0) << "heap allocations in one step of the impedance loop";
  EXPECT_TRUE(std::isfinite(session.command().desired_torque(session.layout().FindJoint("r_elbow"))));
  EXPECT_NE(session.controller_input().gravity_torques.norm(), 0.0);
}

TEST(SessionAllocation, StepAllocatesNothing) {
  scenarios::config::Scenario scenario = scenarios::config::DefaultScenario();
  scenario.noise = sim::SensorNoiseSettings::Realistic();
  scenario.pushes[0].start_time = 0.02;  // the hand pushed: skin contact, least squares
  scenarios::session::Session session(scenario);
  EXPECT_EQ(WorstAllocationsPerStep(session, 60), 0) << "heap allocations in one session step";
  EXPECT_EQ(session.sensors().skin.size(), 1u);
}

}  // namespace
}  // namespace forcesim
