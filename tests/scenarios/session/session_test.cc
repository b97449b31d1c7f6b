// The Session: the one loop, compared with the same loop wired by hand, reset and run again,
// and at its rates (estimator and control laws with their own periods, outputs held between).
#include "scenarios/session/session.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "controllers/board/joint_torque_to_duty.h"
#include "controllers/joint_pd.h"
#include "estimator/robot_description.h"
#include "scenarios/config/scenario.h"
#include "scenarios/session/estimator_bridge.h"
#include "scenarios/session/trajectory.h"
#include "sim/simulator.h"
#include "tests/support/icub.h"

namespace forcesim::scenarios::session {
namespace {

// What a tick leaves behind, to compare runs bit for bit.
struct TickRecord {
  Eigen::VectorXd joint_torque_truth, encoders, estimated_torques, command;
  spatial::Wrench ft0;
};

std::vector<TickRecord> StepAndRecord(Session& session, int ticks) {
  std::vector<TickRecord> out;
  for (int k = 0; k < ticks; ++k) {
    session.Step();
    out.push_back({session.truth().joint_torque, session.sensors().joint_positions,
                   session.has_estimator() ? session.estimator().data().joint_torques : Eigen::VectorXd(),
                   session.command().joint_torque, session.sensors().ft[0]});
  }
  return out;
}

void ExpectIdentical(const std::vector<TickRecord>& a, const std::vector<TickRecord>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    // exact equality: the same computation in the same order (NaN != NaN, so compare as arrays)
    EXPECT_TRUE(a[k].joint_torque_truth.cwiseEqual(b[k].joint_torque_truth).all()) << "tick " << k;
    EXPECT_TRUE(a[k].encoders.cwiseEqual(b[k].encoders).all()) << "tick " << k;
    EXPECT_TRUE((a[k].estimated_torques.array() == b[k].estimated_torques.array() ||
                 (a[k].estimated_torques.array().isNaN() && b[k].estimated_torques.array().isNaN()))
                    .all())
        << "tick " << k;
    EXPECT_TRUE(a[k].command.cwiseEqual(b[k].command).all()) << "tick " << k;
    EXPECT_EQ(a[k].ft0.force, b[k].ft0.force) << "tick " << k;
  }
}

config::Scenario ShortDefault(double duration, bool realistic) {
  config::Scenario s = config::DefaultScenario();
  s.duration = duration;
  s.pushes[0].start_time = 0.1;  // the hand pushed during the run
  if (realistic) s.noise = sim::SensorNoiseSettings::Fine();
  return s;
}

// Today's wholeBodyDynamics front end (estimator/low_pass_front_end.h) against the thesis'
// adaptive windows on the same run (the default scenario, ideal sensors, the estimator every
// 10 ms, the left arm still): before the push both give the same joint torques (the filters' DC
// gain is 1); the push on the hand (2 s) shows in the left arm's external force at once through the
// windows, and through 3 Hz filters as 1 - exp(-t / tau), tau = 53 ms: 63 % after one tau.
TEST(Session, TheLowPassFrontEndLagsTheAdaptiveWindowsByItsTimeConstant) {
  auto run = [](const std::string& front_end) {
    config::Scenario s = config::DefaultScenario(
        {{"duration", "2.3"}, {"trajectory", "[]"}, {"estimator", "{period: 0.01, front_end: " + front_end + "}"}});
    session::Session session(s);
    session.Reset();
    std::vector<std::pair<double, double>> force;  // (time, |external force| on the left hand's sub-graph)
    Eigen::VectorXd torques_at_rest;
    const int g =
        session.estimator_model()
            .nodes()[session.estimator_model().link_frames()[session.estimator_model().FindLink("l_hand")].node]
            .subgraph;
    while (!session.finished()) {
      session.Step();
      if (!session.estimated_this_tick()) continue;
      const double t = session.truth().time;
      if (std::abs(t - 1.99) < 1e-9) torques_at_rest = session.estimator().data().joint_torques;
      force.emplace_back(t, session.estimator().data().subgraphs[g].wrench_at_point_in_link.force.norm());
    }
    return std::make_pair(torques_at_rest, force);
  };
  const auto [windows_rest, windows] = run("adaptive_windows");
  const auto [low_pass_rest, low_pass] = run("whole_body_dynamics");
  ASSERT_EQ(windows_rest.size(), low_pass_rest.size());
  EXPECT_LT((windows_rest - low_pass_rest).cwiseAbs().maxCoeff(), 0.02);  // N m, the filters settled
  auto at = [](const std::vector<std::pair<double, double>>& f, double t) {
    for (const auto& [time, value] : f)
      if (std::abs(time - t) < 1e-9) return value;
    ADD_FAILURE() << "no update at " << t;
    return 0.0;
  };
  const double tau = 1 / (2 * M_PI * 3.0);
  const double full = at(windows, 2.25), before = at(low_pass, 1.99);
  EXPECT_GT(full, 5.0);                               // the push, about 7.2 N
  EXPECT_NEAR(at(windows, 2.05), full, 0.05 * full);  // the windows: there at once
  // the filters: 63 % of the step one tau (53 ms, 5 updates) after it, 99 % after 5 tau
  const double step = full - before;
  EXPECT_NEAR(at(low_pass, 2.0 + std::round(tau / 0.01) * 0.01) - before, (1 - std::exp(-1.0)) * step, 0.1 * step);
  EXPECT_NEAR(at(low_pass, 2.27), full, 0.03 * full);
}

TEST(Session, ResetRunsTheSameScenarioAgainBitForBit) {
  Session session(ShortDefault(0.3, true));
  const auto first = StepAndRecord(session, 300);
  EXPECT_TRUE(session.finished());
  session.Reset();
  EXPECT_EQ(session.tick(), 0);
  EXPECT_EQ(session.simulator().time(), 0.0);
  ExpectIdentical(first, StepAndRecord(session, 300));
}

// The session against the loop wired by hand from the pieces (simulator, references, joint PD,
// estimator from the robot configuration), in the robot's order: command from the previous
// tick's encoders, physics, estimator on this tick's frame.
TEST(Session, EqualsTheLoopWiredByHand) {
  const config::Scenario scenario = ShortDefault(0.3, true);
  Session session(scenario);
  const auto from_session = StepAndRecord(session, 300);

  sim::Simulator simulator(scenario.scene_file, scenario.noise);
  simulator.UseMotors(scenario.robot.actuation);
  const board::JointTorqueToDuty to_duty(scenario.robot.actuation, simulator.layout().joint_names);
  Eigen::VectorXd duty(to_duty.num_motors());
  simulator.Reset(scenario.keyframe);
  for (const sim::Push& p : scenario.pushes) simulator.AddPush(p);
  const int n = simulator.layout().num_joints();
  const JointTrajectory trajectory(scenario.references, simulator.layout().joint_names,
                                   simulator.home_joint_positions());
  controllers::JointPdLaw pd(scenario.controllers[0].setup);
  const estimator::EogModel model(estimator::LoadRobotDescription(test_support::IcubUrdf()),
                                  test_support::IcubEstimatorOptions(false, simulator.gravity_in_root_link()));
  const sim::SensorNoiseSettings& noise = scenario.noise;
  estimator::EstimatorSettings settings = estimator::EstimatorSettings::ForSensors(
      noise.encoders.ticks_per_revolution, noise.encoders.sigma, noise.imu.provides_angular_acceleration,
      noise.imu.GyroOutputSigma(simulator.timestep()), simulator.timestep());
  settings.SetWindowSearch(estimator::AdaptiveWindowSettings::Search::kIcub);  // the scenarios' default
  estimator::WholeBodyEstimator estimator(model, settings);
  const SimEstimatorMap map(model, simulator.layout());
  sensors::SensorFrame start;
  start.joint_positions = simulator.home_joint_positions();
  controllers::ControllerInput input;
  input.sensors = &start;
  input.joint_position_reference.resize(n);
  input.joint_velocity_reference.resize(n);
  controllers::ActuatorCommand command = controllers::ActuatorCommand::Idle(n, 0);
  command.joint_torque = Eigen::VectorXd::Zero(n);
  std::vector<TickRecord> by_hand;
  for (int k = 0; k < 300; ++k) {
    trajectory.Evaluate(simulator.time(), input.joint_position_reference, input.joint_velocity_reference);
    pd.Update(input, command);
    to_duty.Convert(command.joint_torque, duty);
    simulator.SetMotorDutyCommand(duty);
    simulator.Tick();
    input.sensors = &simulator.sensors();
    CopySensorFrame(simulator.sensors(), map, estimator.input());
    estimator.Update();
    by_hand.push_back({simulator.truth().joint_torque, simulator.sensors().joint_positions,
                       estimator.data().joint_torques, command.joint_torque, simulator.sensors().ft[0]});
  }
  ExpectIdentical(from_session, by_hand);
  EXPECT_EQ(session.sensors().skin.size(), 1u);  // the push was on: the comparison covers a contact
  EXPECT_TRUE(session.command().motor_duty.cwiseEqual(duty).all());
}

// Estimator every 10 ms: it updates on ticks 0, 10, 20, ...; between updates the controllers see
// the last virtual torques, unchanged; at its updates (ideal sensors, exact derivatives) they are
// the true joint torques of that instant.
TEST(Session, EstimatorRunsAtItsPeriodAndItsOutputsAreHeld) {
  config::Scenario scenario = ShortDefault(0.2, false);
  scenario.estimator.period = 0.01;
  scenario.estimator.exact_derivatives = true;
  Session session(scenario);
  EXPECT_EQ(session.estimator_period_ticks(), 10);
  EXPECT_DOUBLE_EQ(session.estimator().settings().sample_time, 0.01);
  // the differentiators' windows count samples of the estimator's own period (as the 2011 observer's
  // 16 and 25 samples at 10 ms): 16 x 10 ms and 25 x 10 ms, full once 250 ms of updates are in
  const estimator::EstimatorSettings& es = session.estimator().settings();
  for (const estimator::AdaptiveWindowSettings* w :
       {&es.joint_velocity, &es.joint_acceleration, &es.imu_angular_acceleration})
    EXPECT_DOUBLE_EQ(w->sample_time, 0.01);
  EXPECT_EQ(es.joint_velocity.max_window, 16);
  EXPECT_EQ(es.joint_acceleration.max_window, 25);
  EXPECT_DOUBLE_EQ(session.differentiators_filled_time(), 0.25);
  // The laws of tick k see the torques of the estimator's last update before it (ticks 0, 10, ...),
  // delivered at the next tick as on the robot, and held between updates.
  Eigen::VectorXd newest, held = Eigen::VectorXd::Constant(session.layout().num_joints(), std::nan(""));
  double newest_time = -1, held_time = -std::numeric_limits<double>::infinity();
  int updates = 0;
  for (int k = 0; k < 200; ++k) {
    session.Step();
    const controllers::ControllerInput& in = session.controller_input();
    EXPECT_EQ(session.estimated_this_tick(), k % 10 == 0) << "tick " << k;
    EXPECT_TRUE(in.virtual_joint_torques.cwiseEqual(held).all() || (k == 0 && in.virtual_joint_torques.hasNaN()))
        << "tick " << k;
    EXPECT_EQ(in.virtual_torques_time, held_time) << "tick " << k;
    if (session.estimated_this_tick()) {
      ++updates;
      newest = Eigen::VectorXd::Zero(session.layout().num_joints());
      const Eigen::VectorXd& tau = session.estimator().data().joint_torques;
      for (size_t j = 0; j < session.estimator_map().sim_joint_of_estimator_joint.size(); ++j)
        newest(session.estimator_map().sim_joint_of_estimator_joint[j]) = tau(j);
      newest_time = session.truth().time;
      // exact physics: the estimator's torques equal the simulator's to round-off (1e-8 N m, the
      // exactness tests' bound over 32 joints)
      EXPECT_LT((newest - session.truth().joint_torque).cwiseAbs().maxCoeff(), 1e-8) << "tick " << k;
    }
    if (newest_time >= 0) {  // what the next tick's laws will see
      held = newest;
      held_time = newest_time;
    }
  }
  EXPECT_EQ(updates, 20);
}

// The estimator is untouched by the motors (the F/T sensors sit after the shoulder): with ideal
// sensors and exact derivatives its torques are the simulator's, motors or ideal joint torques.
TEST(Session, EstimatesStayExactWithTheMotorsInTheLoop) {
  for (const auto actuation : {config::Scenario::Actuation::kMotors, config::Scenario::Actuation::kIdealJointTorque}) {
    config::Scenario scenario = ShortDefault(0.3, false);
    scenario.actuation = actuation;
    scenario.estimator.exact_derivatives = true;
    Session session(scenario);
    EXPECT_EQ(session.simulator().has_motors(), actuation == config::Scenario::Actuation::kMotors);
    double worst_torque = 0, worst_wrench = 0;
    for (int k = 0; k < 300; ++k) {
      session.Step();
      const estimator::EogData& e = session.estimator().data();
      const SimEstimatorMap& map = session.estimator_map();
      for (size_t j = 0; j < map.sim_joint_of_estimator_joint.size(); ++j)
        worst_torque =
            std::max(worst_torque,
                     std::abs(e.joint_torques(j) - session.truth().joint_torque(map.sim_joint_of_estimator_joint[j])));
      for (const auto& g : e.subgraphs) {
        if (!g.contact) continue;
        const int link = map.sim_link_of_estimator_link[g.link];
        const Eigen::Matrix3d& R = session.truth().link_rotation_world[link];
        const Eigen::Vector3d f_true = R.transpose() * session.truth().external[link].wrench_at_point_in_world.force;
        worst_wrench = std::max(worst_wrench, (g.wrench_at_point_in_link.force - f_true).norm());
      }
    }
    // the exactness tests' bound (1e-8 N m over 32 joints, round-off of the recursions)
    EXPECT_LT(worst_torque, 1e-8);
    EXPECT_LT(worst_wrench, 1e-8);
    EXPECT_GT(session.truth().external[session.layout().FindLink("l_hand")].wrench_at_point_in_world.force.norm(), 1);
  }
}

// estimator.joint_positions: the estimator reads the joint angles the motors' hall encoders imply
// (q_j = G^-1 theta_m), or their mean with the joint encoders. Without quantisation (ideal
// sensors) the rigid transmission makes both equal to the joint encoders; with the thesis' 48-tick
// halls and 4096-tick joint encoders they differ by about a tick, and the mean lies halfway.
TEST(Session, TheEstimatorCanReadTheMotorEncoders) {
  auto largest_difference = [](const char* positions, bool realistic) {
    config::Scenario scenario = ShortDefault(0.2, false);
    if (realistic) scenario.noise = sim::SensorNoiseSettings::Realistic();
    scenario.estimator.joint_positions = positions == std::string("mean")
                                             ? config::EstimatorScenarioSettings::JointPositions::kMean
                                             : config::EstimatorScenarioSettings::JointPositions::kMotorEncoders;
    Session session(scenario);
    const SimEstimatorMap& map = session.estimator_map();
    double worst = 0;
    for (int k = 0; k < 200; ++k) {
      session.Step();
      const Eigen::VectorXd& q_estimator = session.estimator().measurements().q;
      for (size_t j = 0; j < map.sim_joint_of_estimator_joint.size(); ++j)
        worst = std::max(
            worst, std::abs(q_estimator(j) - session.sensors().joint_positions(map.sim_joint_of_estimator_joint[j])));
    }
    return worst;
  };
  EXPECT_LT(largest_difference("motor_encoders", false), 1e-9);  // [rad]
  const double tick = 2 * M_PI / 4096, hall_at_joint = 2 * M_PI / (48 * 100);
  const double motors = largest_difference("motor_encoders", true), mean = largest_difference("mean", true);
  EXPECT_GT(motors, 0.2 * hall_at_joint);  // two different quantisers
  EXPECT_LT(motors, 2.5 * tick);           // a coupled shoulder sums the halls of three motors
  EXPECT_NEAR(mean, 0.5 * motors, 1e-12);

  // without the motors there are no hall encoders to read: an error, not a crash
  config::Scenario ideal = ShortDefault(0.2, false);
  ideal.actuation = config::Scenario::Actuation::kIdealJointTorque;
  ideal.estimator.joint_positions = config::EstimatorScenarioSettings::JointPositions::kMean;
  EXPECT_THROW(Session{ideal}, robot::InputError);
}

// A law every 5 ms holds its joints' commands between its updates; a 1 ms law on the other
// joints updates every tick; the simulator receives the held command.
TEST(Session, EachControlLawRunsAtItsPeriodAndItsCommandIsHeld) {
  config::Scenario scenario = config::LoadScenarioText(R"(name: rates
scene: icub_mjcf/scene.xml
duration: 0.1
controllers:
  - {law: joint_pd, groups: [left_arm], period: 0.005}
  - {law: joint_pd, groups: [torso, head, right_arm, left_leg, right_leg], period: 0.001}
trajectory:
  - {joint: l_elbow, type: sine, amplitude: 0.3, frequency: 2}
  - {joint: r_elbow, type: sine, amplitude: 0.3, frequency: 2}
estimator: {enabled: false}
actuation: ideal_joint_torque
)",
                                                       "<test>", "");
  Session session(scenario);
  const sim::RobotLayout& layout = session.layout();
  const int l_elbow = layout.FindJoint("l_elbow"), r_elbow = layout.FindJoint("r_elbow");
  Eigen::VectorXd previous = Eigen::VectorXd::Zero(layout.num_joints());
  int l_changes = 0, r_changes = 0;
  for (int k = 0; k < 100; ++k) {
    session.Step();
    const Eigen::VectorXd& command = session.command().joint_torque;
    if (k % 5 != 0) {
      EXPECT_EQ(command(l_elbow), previous(l_elbow)) << "tick " << k;
    }
    l_changes += command(l_elbow) != previous(l_elbow);
    r_changes += command(r_elbow) != previous(r_elbow);
    EXPECT_EQ(session.simulator().data()->ctrl[layout.joint_actuator[l_elbow]], command(l_elbow));
    previous = command;
  }
  EXPECT_EQ(l_changes, 20);  // every update moves a joint tracking a 2 Hz sine
  EXPECT_EQ(r_changes, 100);
}

}  // namespace
}  // namespace forcesim::scenarios::session