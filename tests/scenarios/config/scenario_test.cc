// Scenario files: the built-in default, the clear errors for bad ones, and a short run
// whose files are read back and compared with the simulator's own frames.
#include "scenarios/config/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenarios/app/runner.h"
#include "scenarios/observers/recording/csv_reader.h"
#include "scenarios/observers/recording/run_recorder.h"
#include "scenarios/observers/video/video_overlays.h"
#include "scenarios/session/session.h"
#include "scenarios/session/trajectory.h"
#include "sim/robot_layout.h"
#include "sim/simulator.h"
#include "tests/support/files.h"
#include "tests/support/video.h"

namespace forcesim::scenarios::config {
namespace {

namespace fs = std::filesystem;

using test_support::ReadFile;

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string field;
  while (std::getline(s, field, ',')) out.push_back(field);
  return out;
}

const char* kMinimal = R"(
name: minimal
scene: icub_mjcf/scene.xml
duration: 0.1
)";

// Writes `text` to a scenario file and expects one InputError naming file and field.
void ExpectScenarioError(const std::string& text, const std::string& field, const std::string& expectation) {
  const std::string path = (fs::path(test_support::TestTempDir()) / "bad_scenario.yaml").string();
  std::ofstream(path) << text;
  try {
    LoadScenarioFile(path);
    ADD_FAILURE() << "expected InputError for field " << field;
  } catch (const robot::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(field), std::string::npos) << "field '" << field << "' not named in: " << what;
    EXPECT_NE(what.find(expectation), std::string::npos) << "'" << expectation << "' not in: " << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line expected: " << what;
  }
}

TEST(Scenario, BuiltInDefaultIsTheDocumentedOne) {
  const Scenario s = DefaultScenario();
  EXPECT_EQ(s.name, "left_arm_push");
  EXPECT_DOUBLE_EQ(s.duration, 6.0);
  ASSERT_EQ(s.pushes.size(), 1u);
  EXPECT_EQ(s.pushes[0].link, "l_hand");
  EXPECT_GE(s.references.size(), 2u);
  for (const auto& r : s.references) EXPECT_EQ(r.joint.rfind("l_", 0), 0u) << "the default moves the left arm";
  EXPECT_EQ(fs::path(s.scene_file).filename(), "scene.xml");
  // The compiled-in text is scenarios/default.yaml, byte for byte.
  EXPECT_EQ(DefaultScenarioText(), ReadFile(std::string(FORCESIM_SOURCE_DIR) + "/scenarios/default.yaml"));
}

TEST(Scenario, EveryShippedScenarioLoads) {
  int loaded = 0;
  for (const auto& entry : fs::directory_iterator(std::string(FORCESIM_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(LoadScenarioFile(entry.path().string())) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 1);
}

TEST(Scenario, BadScenariosNameFileFieldAndExpectation) {
  ExpectScenarioError("name: x\nscene: icub_mjcf/scene.xml\n", "duration", "missing");
  ExpectScenarioError("name: x\nscene: icub_mjcf/scene.xml\nduration: -2\n", "duration", "positive");
  ExpectScenarioError("name: x\nscene: icub_mjcf/scene.xml\nduration: soon\n", "duration", "expected a number");
  ExpectScenarioError("name: x\nscene: icub_mjcf/nope.xml\nduration: 1\n", "scene", "not found");
  ExpectScenarioError(std::string(kMinimal) + "durtion: 3\n", "durtion", "unknown field");
  ExpectScenarioError(std::string(kMinimal) + "joint_torque_sensors: {joints: [l_elbow]}\n", "joint_torque_sensors",
                      "needs external_ft");
  ExpectScenarioError(
      std::string(kMinimal) + "external_ft: {link: l_forearm}\njoint_torque_sensors: {joints: [l_elbw]}\n",
      "joint_torque_sensors.joints", "unknown joint 'l_elbw'");
  ExpectScenarioError(
      std::string(kMinimal) + "external_ft: {link: l_forearm}\njoint_torque_sensors: {joints: [l_elbow], sigma: -1}\n",
      "joint_torque_sensors.sigma", "expected");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {ft_offset_calibration: {samples: 0}}\n",
                      "estimator.ft_offset_calibration.samples", "at least 1 sample");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {ft_offset_calibration: {start: 0.5}}\n",
                      "estimator.ft_offset_calibration.start", "before the end of the run");
  ExpectScenarioError(std::string(kMinimal) + "trajectory_start: 0.2\n", "trajectory_start",
                      "before the end of the run");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {mass_scale: {l_paw: 1.1}}\n", "estimator.mass_scale.l_paw",
                      "unknown link");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {inertia_scale: {l_hand: -2}}\n",
                      "estimator.inertia_scale.l_hand", "positive");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {com_shift: {l_hand: [0.005, 0]}}\n",
                      "estimator.com_shift.l_hand", "three numbers");
  ExpectScenarioError(std::string(kMinimal) + "noise: {preset: fine, ft: {force_sigma: [0.1, -1, 0.1]}}\n",
                      "noise.ft.force_sigma", ">= 0");
  ExpectScenarioError(std::string(kMinimal) + "keyframe: crouch\n", "keyframe", "unknown keyframe 'crouch'");
  ExpectScenarioError(std::string(kMinimal) + "trajectory:\n  - {joint: l_elbw, type: sine, amplitude: 0.1}\n",
                      "trajectory[0].joint", "unknown joint 'l_elbw'");
  ExpectScenarioError(std::string(kMinimal) + "trajectory:\n  - {joint: l_elbow, type: square, amplitude: 0.1}\n",
                      "trajectory[0].type", "expected sine or waypoints");
  ExpectScenarioError(
      std::string(kMinimal) + "trajectory:\n  - {joint: l_elbow, type: waypoints, points: [[1, 0.2], [0.5, 0.1]]}\n",
      "trajectory[0].points[1]", "increase");
  ExpectScenarioError(std::string(kMinimal) + "pushes:\n  - {link: l_hnd, force: [1, 0, 0], duration: 1}\n",
                      "pushes[0].link", "unknown link 'l_hnd'");
  ExpectScenarioError(std::string(kMinimal) + "pushes:\n  - {link: l_hand, force: [1, 0], duration: 1}\n",
                      "pushes[0].force", "three numbers");
  ExpectScenarioError(std::string(kMinimal) + "pushes:\n  - {link: l_hand, force: [1, 0, 0]}\n", "pushes[0].duration",
                      "missing");
  ExpectScenarioError(std::string(kMinimal) + "noise: loud\n", "noise",
                      "expected ideal, realistic (= icub_2010) or fine");
  ExpectScenarioError(std::string(kMinimal) + "noise: {preset: realistic, ft: {force_sigma: -1}}\n",
                      "noise.ft.force_sigma", ">= 0");
  ExpectScenarioError(std::string(kMinimal) + "controller: {kp: 1}\n", "controller", "unknown field");
  ExpectScenarioError(
      std::string(kMinimal) + "controllers:\n  - {law: joint_pd, groups: all, joint_gains: {q_elbow: {kp: 1}}}\n",
      "controllers[0].joint_gains.q_elbow", "matches none of this law's joints");
  ExpectScenarioError(std::string(kMinimal) + "controllers:\n  - {law: pid, groups: all}\n", "controllers[0].law",
                      "unknown control law 'pid'; laws are: impedance, joint_pd, position, torque");
  ExpectScenarioError(std::string(kMinimal) + "controllers:\n  - {law: joint_pd, groups: all, gains: {kq: 1}}\n",
                      "controllers[0].gains.kq", "expected a gain of joint_pd (kp [N m/rad], kd");
  ExpectScenarioError(std::string(kMinimal) + "controllers:\n  - {law: joint_pd, groups: all, gains: {kp: -1}}\n",
                      "controllers[0].gains", "kp of joint l_hip_pitch: expected >= 0 [N m/rad], got -1");
  ExpectScenarioError(std::string(kMinimal) + "controllers:\n  - {law: joint_pd, groups: [left_hand]}\n",
                      "controllers[0].groups", "'left_hand' is neither a joint group");
  ExpectScenarioError(std::string(kMinimal) + "controllers:\n  - {law: joint_pd}\n", "controllers[0].groups",
                      "missing");
  ExpectScenarioError(
      std::string(kMinimal) + "estimator: {outages: [{start: 0.05, duration: 0.02}, {start: 0.06, duration: 0.01}]}\n",
      "estimator.outages[1].start", "in time order, not overlapping");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {outages: [{start: 0.05}]}\n",
                      "estimator.outages[0].duration", "missing");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {outages: [{duration: 0.05}]}\n",
                      "estimator.outages[0].start", "missing");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {outages: [{start: 0.1, duration: 0.05}]}\n",
                      "estimator.outages[0].start", "before the end of the run");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {enabled: false, outages: [{start: 0.01, duration: 0.05}]}\n",
                      "estimator.outages", "the estimator is off");
  ExpectScenarioError(std::string(kMinimal) +
                          "controllers:\n  - {law: joint_pd, groups: all, schedule: [{time: 0.05, gains: "
                          "{velocity_filter_cutoff: 9}}]}\n",
                      "controllers[0].schedule[0].gains.velocity_filter_cutoff", "cannot change during a run");
  ExpectScenarioError(
      std::string(kMinimal) + "pushes:\n  - {link: l_hand, force: [1, 0, 0], duration: 0.05, ramp: 0.03}\n",
      "pushes[0].ramp", "at most half the duration");
  ExpectScenarioError(std::string(kMinimal) + "decoupling: {coulomb_compensation: 1}\n", "decoupling",
                      "has no effect: no control law commands joint accelerations");
  ExpectScenarioError(
      std::string(kMinimal) + "controllers:\n  - {law: joint_pd, groups: all, joint_gains: {'': {kp: 3}}}\n",
      "controllers[0].joint_gains", "an empty one");
  ExpectScenarioError(std::string(kMinimal) +
                          "controllers:\n  - {law: joint_pd, groups: all, schedule: [{time: 0.05, gains: {kp: 1}}, "
                          "{time: 0.02, gains: {kp: 2}}]}\n",
                      "controllers[0].schedule[1].time", "increasing order");
  ExpectScenarioError(std::string(kMinimal) +
                          "controllers:\n  - {law: joint_pd, groups: all, schedule: [{time: 0.1, gains: {kp: 1}}]}\n",
                      "controllers[0].schedule[0].time", "before the end of the run (duration 0.1 s)");
  ExpectScenarioError(
      std::string(kMinimal) + "controllers:\n  - {law: joint_pd, groups: all, schedule: [{time: 0.05}]}\n",
      "controllers[0].schedule[0]", "expected gains or joint_gains");
  ExpectScenarioError(std::string(kMinimal) +
                          "controllers:\n  - {law: joint_pd, groups: all, schedule: [{time: 0.05, gains: {kp: -3}}]}\n",
                      "controllers[0].schedule[0].gains", "kp of joint l_hip_pitch: expected >= 0");
  ExpectScenarioError(
      std::string(kMinimal) + "controllers:\n  - {law: joint_pd, groups: all}\n  - {law: joint_pd, groups: left_arm}\n",
      "controllers[1].groups", "joint 'l_shoulder_pitch' is already driven by controllers[0]");
  ExpectScenarioError(std::string(kMinimal) +
                          "controllers:\n  - {law: joint_pd, groups: [left_arm, right_arm, torso, head, left_leg]}\n",
                      "controllers", "joints without a control law: r_hip_pitch");
  ExpectScenarioError(std::string(kMinimal) + "controllers:\n  - {law: joint_pd, groups: all, period: 0.0015}\n",
                      "controllers[0].period", "multiple of the scene's timestep (0.001 s), got 0.0015");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {period: 0.0105}\n", "estimator.period", "multiple of");
  ExpectScenarioError(std::string(kMinimal) + "robot: nowhere/robot.yaml\n", "robot", "not found");
  ExpectScenarioError(std::string(kMinimal) + "output: {video: {width: 641}}\n", "output.video.width", "even");
  ExpectScenarioError("name: x\nscene: icub_mjcf/scene.xml\nduration: 0.0004\n", "duration", "at least one timestep");
  ExpectScenarioError("name: x\nscene: icub_mjcf/scene.xml\nduration: 1e300\n", "duration", "at most");
  ExpectScenarioError("name: ..\nscene: icub_mjcf/scene.xml\nduration: 1\n", "name", "not . or ..");
  ExpectScenarioError("name: x\nscene: \"\"\nduration: 1\n", "scene", "expected the path");
  ExpectScenarioError("name: x\nscene: /tmp\nduration: 1\n", "scene", "not a file");
  ExpectScenarioError(std::string(kMinimal) + "noise: {seed: -5}\n", "noise.seed",
                      "integer from 0 to 18446744073709551615");
  ExpectScenarioError(std::string(kMinimal) + "noise: {seed: 99999999999999999999}\n", "noise.seed",
                      "(2^64 - 1), got '99999999999999999999'");
  ExpectScenarioError(std::string(kMinimal) + "noise: {seed: {a: 1}}\n", "noise.seed", "got a map");
  ExpectScenarioError("name: x\nscene: icub_mjcf/scene.xml\nduration: [1]\n", "duration",
                      "expected a number, got a list");
  ExpectScenarioError(
      std::string(kMinimal) + "trajectory:\n  - {joint: l_elbow, type: waypoints, points: [[-1, 0.2]]}\n",
      "trajectory[0].points[0]", ">= 0");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {urdf: /tmp}\n", "estimator.urdf", "not found");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {derivatives: magic}\n", "estimator.derivatives", "exact");
  ExpectScenarioError(std::string(kMinimal) + "output: {video: {inset: l_nose}}\n", "output.video.inset",
                      "unknown link");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {enabled: false}\noutput: {video: {inset: l_hand}}\n",
                      "output.video.inset", "needs the estimator");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {joint_positions: both}\n", "estimator.joint_positions",
                      "motor_encoders");
  ExpectScenarioError(
      std::string(kMinimal) + "estimator: {ft_offset_calibration: {recalibrate_when_quiet: {window: 0.5}}}\n",
      "estimator.ft_offset_calibration.recalibrate_when_quiet", "needs the contact detector");
  ExpectScenarioError(
      std::string(kMinimal) + "estimator: {ft_offset_calibration: {recalibrate_when_quiet: {window: -1}}}\n",
      "estimator.ft_offset_calibration.recalibrate_when_quiet.window", "expected a positive number, got -1");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {max_sample_age: 0}\n", "estimator.max_sample_age",
                      "expected a positive number, got 0");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {low_pass: {ft_cutoff: 2}}\n", "estimator.low_pass",
                      "only with front_end: whole_body_dynamics");
  ExpectScenarioError(std::string(kMinimal) + "estimator: {front_end: kalman}\n", "estimator.front_end",
                      "expected adaptive_windows (the thesis') or whole_body_dynamics");
  ExpectScenarioError(std::string(kMinimal) + "actuation: ideal_joint_torque\nestimator: {joint_positions: mean}\n",
                      "estimator.joint_positions", "actuation: motors");
  {
    // a broken URDF for the estimator is reported while loading, with the scenario's file and field
    const std::string urdf = test_support::TestTempDir() + "broken_estimator.urdf";
    std::ofstream(urdf) << "<robot name=\"r\"><link name=\"a\">";
    ExpectScenarioError(std::string(kMinimal) + "estimator: {urdf: " + urdf + "}\n", "estimator.urdf",
                        "not a valid URDF");
  }
  {
    // MuJoCo's multi-line compile errors become one line
    const std::string scene = test_support::TestTempDir() + "broken_scene.xml";
    std::ofstream(scene) << "<mujoco><worldbody><geom type=\"sphere\" size=\"-1\"/></worldbody></mujoco>";
    ExpectScenarioError("name: x\nscene: " + scene + "\nduration: 1\n", "scene", "MJCF");
  }
  ExpectScenarioError(std::string(kMinimal) + "duration: 2\n", "duration", "given twice");
  ExpectScenarioError("name: [unclosed\n", "line", "YAML syntax error");
  ExpectScenarioError("", "document", "empty");
}

// faults: parsed as the schema says, each wrong one named by its field.
TEST(Scenario, SensorFaultsAreReadAndCheckedAgainstTheRobot) {
  const Scenario s = LoadScenarioText(std::string(kMinimal) + R"(faults:
  - {channel: ft.l_arm_ft.force.z, kind: saturation, magnitude: 25, start: 0.02, duration: 0.05}
  - {channel: encoder.l_knee, kind: burst_loss, lost: 2, of: 5}
  - {channel: imu.angular_velocity, kind: bias_walk, magnitude: 0.001}
)",
                                      "<test>", "");
  ASSERT_EQ(s.faults.size(), 3u);
  EXPECT_EQ(s.faults[0].kind, sim::SensorFault::Kind::kSaturation);
  EXPECT_EQ(s.faults[0].magnitude, 25);
  EXPECT_EQ(s.faults[0].start, 0.02);
  EXPECT_EQ(s.faults[0].duration, 0.05);
  EXPECT_EQ(s.faults[1].lost, 2);
  EXPECT_EQ(s.faults[1].of, 5);
  EXPECT_TRUE(std::isinf(s.faults[2].duration));  // to the end
  const std::string m = std::string(kMinimal) + "faults:\n  - ";
  ExpectScenarioError(m + "{channel: ft.l_paw_ft, kind: nan}\n", "faults[0].channel", "unknown F/T sensor 'l_paw_ft'");
  ExpectScenarioError(m + "{channel: ft.l_arm_ft, kind: melt}\n", "faults[0].kind", "unknown fault 'melt'");
  ExpectScenarioError(m + "{channel: ft.l_arm_ft, kind: offset}\n", "faults[0].magnitude", "missing");
  ExpectScenarioError(m + "{channel: ft.l_arm_ft, kind: nan, magnitude: 1}\n", "faults[0].magnitude", "not expected");
  ExpectScenarioError(m + "{channel: ft.l_arm_ft, kind: saturation, magnitude: -3}\n", "faults[0].magnitude",
                      "the full scale");
  ExpectScenarioError(m + "{channel: encoder.l_knee, kind: burst_loss, lost: 6, of: 5}\n", "faults[0].channel",
                      "0 < lost <= of");
  ExpectScenarioError(m + "{channel: motor_encoder.m0, kind: dropout}\n", "faults[0].channel",
                      "unknown motor 'm0'; the motors (with the motors in the loop) are: l_shoulder_m0, ");
  ExpectScenarioError(m + "{channel: encoder.l_knee, kind: dropout, start: -1}\n", "faults[0].start", ">= 0");
}

TEST(Scenario, ControllersResolveGroupsGainsAndPeriods) {
  const Scenario s = LoadScenarioText(std::string(kMinimal) + R"(controllers:
  - law: joint_pd
    groups: [left_arm, right_arm]
    period: 0.005
    gains: {kp: 30}
    joint_gains: {l_wrist: {kp: 5, kd: 0.05}, l_wrist_pitch: {kd: 0.5}}
  - {law: joint_pd, groups: [torso, head, left_leg, right_leg]}
)",
                                      "<test>", "");
  ASSERT_EQ(s.controllers.size(), 2u);
  const controllers::ControlLawSetup& arms = s.controllers[0].setup;
  EXPECT_EQ(arms.joints.size(), 14u);
  EXPECT_DOUBLE_EQ(arms.period, 0.005);
  const sim::RobotLayout layout = sim::LoadSceneLayout(s.scene_file);
  for (size_t k = 0; k < arms.joints.size(); ++k) {
    const std::string& name = arms.joint_names[k];
    EXPECT_EQ(layout.joint_names[arms.joints[k]], name);
    // the longest prefix wins and starts from the law-wide values, not from a shorter prefix's
    const double kp = name.rfind("l_wrist_pitch", 0) == 0 ? 30 : name.rfind("l_wrist", 0) == 0 ? 5 : 30;
    const double kd = name.rfind("l_wrist_pitch", 0) == 0 ? 0.5 : name.rfind("l_wrist", 0) == 0 ? 0.05 : 2;
    EXPECT_EQ(arms.gains.at("kp")(k), kp) << name;
    EXPECT_EQ(arms.gains.at("kd")(k), kd) << name;
    EXPECT_EQ(arms.gains.at("velocity_filter_cutoff")(k), 50) << name;
  }
  EXPECT_EQ(s.controllers[1].setup.joints.size(), 18u);
  EXPECT_DOUBLE_EQ(s.controllers[1].setup.period, 0.001);
  EXPECT_TRUE(s.controllers[0].schedule.empty());
  // a schedule: each entry on top of the gains before it; only the changed gains are kept
  const Scenario scheduled = LoadScenarioText(std::string(kMinimal) + R"(controllers:
  - law: joint_pd
    groups: all
    gains: {kp: 30}
    schedule:
      - {time: 0.02, gains: {kp: 40}, joint_gains: {l_wrist: {kd: 0.1}}}
      - {time: 0.05, joint_gains: {l_elbow: {kp: 7}}}
)",
                                              "<test>", "");
  const ControllerSettings& all = scheduled.controllers[0];
  ASSERT_EQ(all.schedule.size(), 2u);
  EXPECT_EQ(all.schedule[0].time, 0.02);
  EXPECT_EQ(all.schedule[0].gains.count("velocity_filter_cutoff"), 0u);
  const int wrist = layout.FindJoint("l_wrist_pitch"), elbow = layout.FindJoint("l_elbow");
  EXPECT_EQ(all.schedule[0].gains.at("kp")(wrist), 40);
  EXPECT_EQ(all.schedule[0].gains.at("kd")(wrist), 0.1);
  EXPECT_EQ(all.schedule[0].gains.at("kd")(elbow), 2);
  EXPECT_EQ(all.schedule[1].gains.count("kd"), 0u);  // unchanged by the second entry
  EXPECT_EQ(all.schedule[1].gains.at("kp")(elbow), 7);
  EXPECT_EQ(all.schedule[1].gains.at("kp")(wrist), 40);
  // without a controllers field: joint_pd with its defaults on every joint
  const Scenario plain = LoadScenarioText(kMinimal, "<test>", "");
  ASSERT_EQ(plain.controllers.size(), 1u);
  EXPECT_EQ(plain.controllers[0].law, "joint_pd");
  EXPECT_EQ(plain.controllers[0].setup.joints.size(), 32u);
}

// Every gain a law says can change during a run, it can, and the law uses the new value: the same
// inputs give another command after SetGain. The others it refuses. An integral switched on during
// a run starts from zero (no wound-up kick).
controllers::ControlLawSetup TwoJointSetup(const controllers::ControlLawInfo& info) {
  controllers::ControlLawSetup setup;
  setup.joints = {0, 1};
  setup.joint_names = {"a", "b"};
  for (const auto& g : info.gains) setup.gains[g.name] = Eigen::VectorXd::Constant(2, std::max(g.default_value, 1.0));
  return setup;
}

// Three updates on fixed references with errors everywhere; the last command of both joints.
Eigen::VectorXd CommandAfterThreeUpdates(controllers::ControlLaw& law, const controllers::ControlLawInfo& info) {
  sensors::SensorFrame sensors;
  sensors.joint_positions = Eigen::Vector2d(0.1, -0.2);
  controllers::ControllerInput input;
  input.sensors = &sensors;
  input.joint_position_reference = Eigen::Vector2d(0.3, 0.1);
  input.joint_velocity_reference = Eigen::Vector2d(0.2, -0.1);
  input.joint_acceleration_reference = Eigen::Vector2d(1.0, 2.0);
  input.virtual_joint_torques = Eigen::Vector2d(0.4, -0.3);
  input.gravity_torques = Eigen::Vector2d(0.5, 0.7);
  controllers::ActuatorCommand command = controllers::ActuatorCommand::Idle(2, 0);
  for (int k = 0; k < 3; ++k) {
    input.time = input.virtual_torques_time = 1e-3 * k;
    sensors.joint_positions.array() += 1e-3 * (k + 1);
    law.Update(input, command);
  }
  return info.output == controllers::ActuatorCommand::Kind::kJointTorque ? command.joint_torque
                                                                         : command.joint_acceleration;
}

TEST(Scenario, EveryLawHonoursItsRuntimeGains) {
  for (const std::string& name : controllers::ControlLawNames()) {
    const controllers::ControlLawInfo& info = *controllers::FindControlLaw(name);
    const controllers::ControlLawSetup setup = TwoJointSetup(info);
    const Eigen::VectorXd before = CommandAfterThreeUpdates(*info.make(setup), info);
    for (const auto& g : info.gains) {
      const auto law = info.make(setup);
      const Eigen::VectorXd changed = setup.gains.at(g.name) * 2 + Eigen::VectorXd::Constant(2, 0.5);
      if (!g.runtime) {
        EXPECT_THROW(law->SetGain(g.name, changed), std::invalid_argument) << name << "." << g.name;
        continue;
      }
      ASSERT_NO_THROW(law->SetGain(g.name, changed)) << name << "." << g.name;
      EXPECT_GT((CommandAfterThreeUpdates(*law, info) - before).cwiseAbs().maxCoeff(), 1e-9) << name << "." << g.name;
    }
    EXPECT_THROW(info.make(setup)->SetGain(info.gains[0].name, Eigen::VectorXd::Constant(3, 2.0)),
                 std::invalid_argument)
        << name;
  }
  // impedance without damping (its torque error then does not depend on the derivative): A keeps
  // ki = 0, B switches to 5 after three updates, C has 5 from the start. After three more, B's
  // integral holds only the errors since the switch: B - A is half of C - A.
  const controllers::ControlLawInfo& impedance = *controllers::FindControlLaw("impedance");
  controllers::ControlLawSetup setup = TwoJointSetup(impedance);
  setup.gains.at("damping").setZero();
  setup.gains.at("ki").setZero();
  const auto a = impedance.make(setup), b = impedance.make(setup), c = impedance.make(setup);
  c->SetGain("ki", Eigen::VectorXd::Constant(2, 5.0));
  for (auto* law : {a.get(), b.get(), c.get()}) CommandAfterThreeUpdates(*law, impedance);
  b->SetGain("ki", Eigen::VectorXd::Constant(2, 5.0));
  const Eigen::VectorXd ya = CommandAfterThreeUpdates(*a, impedance), yb = CommandAfterThreeUpdates(*b, impedance),
                        yc = CommandAfterThreeUpdates(*c, impedance);
  ASSERT_GT((yc - ya).cwiseAbs().minCoeff(), 1e-6);
  EXPECT_LT(((yb - ya) - 0.5 * (yc - ya)).cwiseAbs().maxCoeff(), 1e-9 * (yc - ya).cwiseAbs().maxCoeff());
}

// --set: one field replaced before parsing; bad paths are clear errors naming the override.
TEST(Scenario, OverridesReplaceFieldsBeforeParsing) {
  const Scenario s = LoadScenarioText(
      std::string(kMinimal) + "controllers:\n  - {law: joint_pd, groups: all, gains: {kp: 30}}\n", "<test>", "",
      {ParseScenarioOverride("controllers[0].gains.kp=45"), ParseScenarioOverride("noise.seed=9"),
       ParseScenarioOverride("name=other"),
       ParseScenarioOverride("pushes=[{link: l_hand, force: [0, 0, -3], duration: 0.05}]")});
  EXPECT_EQ(s.controllers[0].setup.gains.at("kp")(0), 45);
  EXPECT_EQ(s.noise.seed, 9u);
  EXPECT_EQ(s.name, "other");
  ASSERT_EQ(s.pushes.size(), 1u);
  EXPECT_EQ(s.pushes[0].force_world.z(), -3);
  auto error_of = [](const std::string& assignment) {
    try {
      LoadScenarioText(kMinimal, "<test>", "", {ParseScenarioOverride(assignment)});
    } catch (const robot::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("controllers[2].law=joint_pd").find("--set controllers[2].law"), std::string::npos);
  const std::string below_a_text = error_of("name.first=x");  // kMinimal's name is a text
  EXPECT_NE(below_a_text.find("name is '"), std::string::npos) << below_a_text;
  EXPECT_NE(below_a_text.find("not a map; expected no field 'first' below it"), std::string::npos) << below_a_text;
  EXPECT_NE(below_a_text.find("name={..., first: ...}"), std::string::npos) << below_a_text;
  EXPECT_NE(error_of("duration=[1, ").find("is not YAML"), std::string::npos);
  EXPECT_NE(error_of("duration=-1").find("duration"), std::string::npos);  // then the loader's own check
  EXPECT_THROW(ParseScenarioOverride("no_equals_sign"), robot::InputError);
}

TEST(Scenario, TrajectoryFollowsSineAndMinJerkWaypoints) {
  JointReference sine;
  sine.joint = "b";
  sine.amplitude = 0.2;
  sine.frequency = 0.5;
  JointReference way;
  way.joint = "c";
  way.kind = JointReference::Kind::kWaypoints;
  way.waypoints = {{1.0, 1.0}, {3.0, -1.0}};
  const Eigen::Vector3d home(0.1, 0.3, 0.0);
  const session::JointTrajectory trajectory({sine, way}, {"a", "b", "c"}, home);
  Eigen::VectorXd q(3), dq(3);
  trajectory.Evaluate(0.5, q, dq);
  EXPECT_DOUBLE_EQ(q(0), 0.1);  // untouched joint holds home
  EXPECT_NEAR(q(1), 0.3 + 0.2 * std::sin(M_PI * 0.5), 1e-15);
  EXPECT_NEAR(dq(1), 0.2 * M_PI * std::cos(M_PI * 0.5), 1e-15);
  EXPECT_NEAR(q(2), 0.5, 1e-15);  // half way from home 0 to 1: min-jerk s(0.5) = 0.5
  EXPECT_NEAR(dq(2), 1.0 * 30 * 0.25 * 0.25 / 1.0, 1e-12);
  trajectory.Evaluate(2.0, q, dq);
  EXPECT_NEAR(q(2), 0.0, 1e-15);
  trajectory.Evaluate(5.0, q, dq);
  EXPECT_DOUBLE_EQ(q(2), -1.0);
  EXPECT_DOUBLE_EQ(dq(2), 0.0);
  // numerical derivative agrees with the analytic one
  Eigen::VectorXd qa(3), qb(3);
  trajectory.Evaluate(1.7 - 1e-6, qa, dq);
  trajectory.Evaluate(1.7 + 1e-6, qb, dq);
  trajectory.Evaluate(1.7, q, dq);
  EXPECT_NEAR((qb(2) - qa(2)) / 2e-6, dq(2), 1e-6);
}

TEST(Runner, ShortRunWritesStreamsThatMatchTheSimulator) {
  Scenario s = DefaultScenario();
  s.duration = 0.05;
  s.output.video.enabled = false;
  s.pushes[0].start_time = 0.02;
  app::RunOptions options;
  options.output_root = (fs::path(test_support::TestTempDir()) / "runs").string();
  const observer::RunSummary summary = app::RunScenario(s, options);
  EXPECT_EQ(summary.ticks, 50);
  EXPECT_NE(summary.table.find("real-time factor"), std::string::npos);

  std::ifstream sensors(summary.output_dir + "/sensors.csv");
  std::string header, row;
  std::getline(sensors, header);
  sim::Simulator reference(s.scene_file, s.noise);
  reference.UseMotors(s.robot.actuation);
  const auto expected_columns = recording::SensorColumns(reference.layout(), reference.motors().motor_names());
  EXPECT_NE(header.find("motor.l_shoulder_m0.position [rad] {motor shaft; hall encoder}"), std::string::npos);
  EXPECT_EQ(SplitCsvLine(header), expected_columns);
  EXPECT_NE(header.find("ft.l_arm_ft.force.x [N] {l_arm_ft sensor frame}"), std::string::npos);
  int rows = 0;
  std::string last;
  while (std::getline(sensors, row)) {
    EXPECT_EQ(SplitCsvLine(row).size(), expected_columns.size());
    last = row;
    ++rows;
  }
  EXPECT_EQ(rows, 50);
  EXPECT_EQ(std::stod(SplitCsvLine(last)[0]), 0.049);

  // The pushed hand shows in the truth and in the skin log from t = 0.02 s on.
  const std::string external = ReadFile(summary.output_dir + "/truth_external_wrenches.csv");
  EXPECT_NE(external.find("0.02,l_hand,"), std::string::npos);
  EXPECT_EQ(external.find("0.019,l_hand,"), std::string::npos);
  std::ifstream skin(summary.output_dir + "/skin.csv");
  std::getline(skin, header);
  ASSERT_TRUE(std::getline(skin, row));
  const auto first = SplitCsvLine(row);
  ASSERT_EQ(first.size(), 6u);
  EXPECT_EQ(std::stod(first[0]), 0.02);
  EXPECT_EQ(first[1], "l_hand");
  EXPECT_NEAR(std::stod(first[2]), 0.06, 1e-12);
  EXPECT_NEAR(std::stod(first[3]), 0.0, 1e-12);
  EXPECT_NEAR(std::stod(first[4]), -0.01, 1e-12);
  EXPECT_EQ(first[5], "1");
  EXPECT_TRUE(fs::exists(summary.output_dir + "/summary.txt"));
}

TEST(Runner, PlotsAreDrawnFromTheRunsFiles) {
  Scenario s = DefaultScenario();
  s.duration = 2.3;  // the push starts at 2 s: one graded contact
  s.output.video.enabled = false;
  app::RunOptions options;
  options.output_root = test_support::TestTempDir() + "runs_plots";
  const observer::RunSummary summary = app::RunScenario(s, options);
  for (const char* png : {"ft_prediction.png", "joint_torques.png", "external_wrench.png"}) {
    const std::string path = summary.output_dir + "/plots/" + png;
    ASSERT_TRUE(fs::exists(path)) << path << "\n" << summary.table;
    EXPECT_GT(fs::file_size(path), 20000u) << path;  // a drawn 1400 x 1000 figure, not an empty canvas
    EXPECT_EQ(ReadFile(path).substr(1, 3), "PNG") << path;
  }
  EXPECT_NE(summary.table.find("/plots/"), std::string::npos);

  // The control plots' files, one per drawn joint: the reference and the true position in
  // degrees, the torques in N m, each against the run's own streams at the same tick.
  auto read = [](const std::string& path) {
    std::vector<std::vector<std::string>> rows;
    recording::ReadCsvRows(path, [&](const std::vector<std::string>& fields, long) { rows.push_back(fields); });
    return rows;
  };
  auto column = [](const std::vector<std::string>& header, const std::string& quantity) {
    for (size_t c = 0; c < header.size(); ++c)
      if (recording::ColumnQuantity(header[c]) == quantity) return c;
    ADD_FAILURE() << "no column " << quantity;
    return size_t{0};
  };
  const auto controllers = read(summary.output_dir + "/controllers.csv");
  const auto truth = read(summary.output_dir + "/truth.csv");
  ASSERT_EQ(controllers.size(), truth.size());
  int files = 0;
  for (const auto& entry : fs::directory_iterator(summary.output_dir + "/plots")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("control_", 0) != 0 || entry.path().extension() != ".csv") continue;
    const std::string joint = name.substr(8, name.size() - 8 - 4);
    ++files;
    const auto plotted = read(entry.path().string());
    ASSERT_GT(plotted.size(), 400u) << name;  // 2.3 s at 200 Hz
    ASSERT_EQ(plotted[0].size(), 6u) << name;
    const size_t q_ref = column(controllers[0], "q_ref." + joint), q = column(truth[0], "q." + joint);
    const size_t tau = column(truth[0], "tau." + joint);
    for (size_t r = 1; r < plotted.size(); r += 50) {
      const double t = std::stod(plotted[r][0]);
      const size_t row = static_cast<size_t>(std::llround(t / 1e-3)) + 1;  // one CSV row per 1 ms tick
      ASSERT_LT(row, truth.size()) << name;
      ASSERT_NEAR(std::stod(truth[row][0]), t, 1e-9) << name;
      auto near = [](double plotted_value, double exact) {
        return std::abs(plotted_value - exact) <= 1e-6 * (std::abs(exact) + 1e-9);
      };
      EXPECT_TRUE(near(std::stod(plotted[r][1]), std::stod(controllers[row][q_ref]) * 180 / M_PI))
          << name << " q_ref t " << t;
      EXPECT_TRUE(near(std::stod(plotted[r][2]), std::stod(truth[row][q]) * 180 / M_PI)) << name << " q t " << t;
      EXPECT_TRUE(near(std::stod(plotted[r][5]), std::stod(truth[row][tau]))) << name << " tau t " << t;
    }
  }
  EXPECT_GE(files, 1);
  EXPECT_LE(files, 6);
}

TEST(Runner, VideoHasOneFramePerPeriodOfSimulatedTime) {
  Scenario s = DefaultScenario();
  s.duration = 0.2;
  s.output.csv = false;
  s.output.video.width = 160;
  s.output.video.height = 120;
  s.output.video.fps = 25;
  app::RunOptions options;
  options.output_root = (fs::path(test_support::TestTempDir()) / "runs_video").string();
  const observer::RunSummary summary = app::RunScenario(s, options);
  EXPECT_EQ(summary.video_frames, 5);  // t = 0, 0.04, ..., 0.16 s
  EXPECT_GT(fs::file_size(summary.output_dir + "/video.mp4"), 1000u);
  EXPECT_FALSE(fs::exists(summary.output_dir + "/sensors.csv"));
}

// With the file cache on, a file that changed is read again: an edited scene that no longer loads
// is an error, not the cached layout.
TEST(Scenario, CachedFilesAreReadAgainWhenTheyChange) {
  const std::string dir = test_support::TestTempDir();
  const std::string models = std::string(FORCESIM_MODELS_DIR) + "/icub_mjcf/";
  // a scene of our own, including the project's robot file (MuJoCo resolves includes from the
  // scene's folder)
  const std::string scene = dir + "scene.xml";
  std::string xml = ReadFile(models + "scene.xml");
  const std::string include = "<include file=\"icub.xml\"/>";
  ASSERT_NE(xml.find(include), std::string::npos);
  const std::string robot = std::filesystem::relative(models + "icub.xml", dir).string();
  xml.replace(xml.find(include), include.size(), "<include file=\"" + robot + "\"/>");
  std::ofstream(scene) << xml;
  const std::string text = "name: x\nscene: " + scene + "\nduration: 1\n";
  struct CacheOn {  // off again however the test ends
    CacheOn() { CacheScenarioFiles(true); }
    ~CacheOn() { CacheScenarioFiles(false); }
  } cache_on;
  const Scenario first = LoadScenarioText(text, "a.yaml", dir);
  const Scenario again = LoadScenarioText(text, "a.yaml", dir);
  EXPECT_EQ(first.robot.name, again.robot.name);
  std::ofstream(scene) << "<mujoco><worldbody><body name='only'/></worldbody></mujoco>\n";  // changed size
  EXPECT_THROW(LoadScenarioText(text, "a.yaml", dir), robot::InputError);
}

// The run's MP4, decoded: the true (green) and estimated (orange) arrows of the push are found
// where the overlays project them, and neither colour is in a frame before the push.
TEST(Runner, VideoShowsTheArrowsWhereTheOverlaysPutThem) {
  Scenario s = DefaultScenario();
  s.duration = 2.45;  // the push starts at 2 s
  s.output.csv = false;
  app::RunOptions options;
  options.output_root = (fs::path(test_support::TestTempDir()) / "runs_video_arrows").string();
  const observer::RunSummary summary = app::RunScenario(s, options);
  const VideoSettings& v = s.output.video;
  constexpr int kPushFrame = 72, kQuietFrame = 30;  // t = 2.4 s, 1.0 s

  // The state of the push frame, stepped again (the run is deterministic), and its overlays.
  session::Session session(s);
  double next_frame_time = 0;
  for (int frame = 0; frame <= kPushFrame; ++frame) {
    do session.Step();
    while (session.truth().time + 1e-9 < next_frame_time);
    next_frame_time += 1.0 / v.fps;
  }
  std::vector<render::ArrowOverlay> arrows;
  std::vector<render::PointOverlay> points;
  const Eigen::Vector3d view = video::CameraForward(v.camera_azimuth, v.camera_elevation);
  video::BuildForceOverlays(session.truth(), session.layout(), &session.estimator().data(), &session.estimator_map(),
                            v.newtons_per_meter, view, arrows, points);
  ASSERT_EQ(arrows.size(), 2u);  // the push (no contact) and its estimate
  render::CameraSettings camera;
  camera.azimuth = v.camera_azimuth;
  camera.elevation = v.camera_elevation;
  camera.distance = v.camera_distance;
  camera.lookat = session.truth().base_position_world + v.camera_lookat;

  const auto push = test_support::ReadVideo(summary.output_dir + "/video.mp4", kPushFrame);
  const auto quiet = test_support::ReadVideo(summary.output_dir + "/video.mp4", kQuietFrame);
  ASSERT_EQ(push.frames, 74);
  ASSERT_EQ(push.frame.size(), static_cast<size_t>(v.width) * v.height * 3);
  const auto is_green = [](const uint8_t* p) { return p[1] > 120 && p[1] > p[0] + 50 && p[1] > p[2] + 50; };
  const auto is_orange = [](const uint8_t* p) { return p[0] > 170 && p[1] > 60 && p[1] < 170 && p[2] < 90; };
  const auto count = [&](const std::vector<uint8_t>& image, const auto& colour) {
    long n = 0;
    for (size_t i = 0; i < image.size(); i += 3) n += colour(&image[i]);
    return n;
  };
  for (const render::ArrowOverlay& a : arrows) {
    const bool green = a.rgba[1] > 0.8f;
    // sample the shaft out of the hand (the tail is inside it, the head is the last third) and
    // look within 3 pixels for the colour
    int found = 0, samples = 0;
    for (double f = 0.25; f < 0.62; f += 0.05, ++samples) {
      const auto p = test_support::Project(session.simulator().model(), camera, v.width, v.height,
                                           a.from_world + f * a.vector_world);
      bool here = false;
      for (int dy = -3; dy <= 3 && !here; ++dy)
        for (int dx = -3; dx <= 3 && !here; ++dx) {
          const int x = static_cast<int>(std::lround(p.x)) + dx, y = static_cast<int>(std::lround(p.y)) + dy;
          if (x < 0 || y < 0 || x >= v.width || y >= v.height) continue;
          const uint8_t* pixel = &push.frame[(static_cast<size_t>(y) * v.width + x) * 3];
          here = green ? is_green(pixel) : is_orange(pixel);
        }
      found += here;
    }
    EXPECT_GE(found, samples - 1) << (green ? "green" : "orange") << " arrow";
  }
  EXPECT_GT(count(push.frame, is_green), 100);
  EXPECT_GT(count(push.frame, is_orange), 100);
  EXPECT_LT(count(quiet.frame, is_green), 5);  // no push, no arrows
  EXPECT_LT(count(quiet.frame, is_orange), 5);
}

// output.video.inset: the top-right plot of the hand's external force. Before the push it draws
// the truth (green, at zero) and no estimate (there is no contact to place it at); during the push
// both lines, the truth's step reaching the plot's upper half. Without the inset that corner is
// the sky.
TEST(Runner, VideoInsetPlotsTheEstimateAndTheTruth) {
  Scenario s = DefaultScenario({{"output.video.inset", "l_hand"}});
  ASSERT_EQ(s.output.video.inset_link, "l_hand");
  s.duration = 2.45;  // the push starts at 2 s
  s.output.csv = false;
  app::RunOptions options;
  options.output_root = (fs::path(test_support::TestTempDir()) / "runs_video_inset").string();
  const observer::RunSummary summary = app::RunScenario(s, options);
  const VideoSettings& v = s.output.video;
  const auto push = test_support::ReadVideo(summary.output_dir + "/video.mp4", 72);   // t = 2.4 s
  const auto quiet = test_support::ReadVideo(summary.output_dir + "/video.mp4", 30);  // t = 1.0 s
  ASSERT_EQ(push.frame.size(), static_cast<size_t>(v.width) * v.height * 3);
  // the inset's corner: 0.45 of the width, 0.42 of the height, 4 pixels from the edges
  const int x0 = v.width - static_cast<int>(0.45 * v.width) - 4, y1 = 4 + static_cast<int>(0.42 * v.height);
  const auto is_green = [](const uint8_t* p) { return p[1] > 120 && p[1] > p[0] + 50 && p[1] > p[2] + 50; };
  const auto is_orange = [](const uint8_t* p) { return p[0] > 170 && p[1] > 60 && p[1] < 170 && p[2] < 90; };
  const auto count = [&](const std::vector<uint8_t>& image, const auto& colour, int top, int bottom) {
    long n = 0;
    for (int y = top; y < bottom; ++y)
      for (int x = x0; x < v.width - 4; ++x) n += colour(&image[(static_cast<size_t>(y) * v.width + x) * 3]);
    return n;
  };
  const int middle = (4 + y1) / 2;
  EXPECT_GT(count(quiet.frame, is_green, 4, y1), 50);     // the truth at zero
  EXPECT_LT(count(quiet.frame, is_orange, 4, y1), 5);     // no estimate yet
  EXPECT_GT(count(push.frame, is_orange, 4, y1), 30);     // the estimate of the push
  EXPECT_GT(count(push.frame, is_green, 4, middle), 20);  // the truth's step, in the upper half

  Scenario plain = DefaultScenario();
  plain.duration = 1.05;
  plain.output.csv = false;
  options.output_root = (fs::path(test_support::TestTempDir()) / "runs_video_no_inset").string();
  const observer::RunSummary without = app::RunScenario(plain, options);
  const auto sky = test_support::ReadVideo(without.output_dir + "/video.mp4", 30);
  EXPECT_LT(count(sky.frame, is_green, 4, y1), 5);
}

}  // namespace
}  // namespace forcesim::scenarios::config
namespace forcesim::scenarios::config {
namespace {
// The start-up F/T offset calibration is on by default exactly when the sensors have offsets to
// find (the thesis' hardware, or a constant offset), with icub-main's 10 samples.
TEST(Scenario, OffsetCalibrationIsOnWhenTheSensorsHaveOffsets) {
  const std::string dir = std::string(FORCESIM_SOURCE_DIR) + "/scenarios";
  auto samples = [&](const std::string& noise) {
    return LoadScenarioText(std::string(kMinimal) + "noise: " + noise + "\n", "t.yaml", dir)
        .estimator.ft_offset_calibration_samples;
  };
  EXPECT_EQ(samples("realistic"), 10);
  EXPECT_EQ(samples("icub_2010"), 10);
  EXPECT_EQ(samples("ideal"), 0);
  EXPECT_EQ(samples("fine"), 0);
  EXPECT_EQ(samples("{preset: fine, ft: {torque_offset: [0, 0, 0.1]}}"), 10);
  EXPECT_EQ(LoadScenarioText(std::string(kMinimal) + "noise: realistic\nestimator: {ft_offset_calibration: false}\n",
                             "t.yaml", dir)
                .estimator.ft_offset_calibration_samples,
            0);
  // per-axis figures: one number for all axes, or three
  const Scenario s = LoadScenarioText(
      std::string(kMinimal) + "noise: {ft: {force_sigma: [0.1, 0.2, 0.3], torque_sigma: 0.01}}\n", "t.yaml", dir);
  EXPECT_EQ(s.noise.ft.force.sigma, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(s.noise.ft.torque.sigma, Eigen::Vector3d::Constant(0.01));
}
}  // namespace
}  // namespace forcesim::scenarios::config