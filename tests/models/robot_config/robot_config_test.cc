#include "models/robot_config/robot_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "estimator/eog_model.h"
#include "estimator/robot_description.h"
#include "scenarios/observers/grading/estimate_grading.h"
#include "tests/support/files.h"
#include "tests/support/icub.h"

namespace forcesim::scenarios {
namespace {

namespace fs = std::filesystem;

TEST(RobotConfig, IcubGroupsPartitionItsJointsAsItsControlBoardsDo) {
  const robot::RobotConfig& icub = test_support::Icub();
  EXPECT_EQ(icub.name, "icub");
  EXPECT_TRUE(fs::is_regular_file(icub.estimator_urdf));
  const estimator::RobotDescription urdf = estimator::LoadRobotDescription(icub.estimator_urdf);
  std::set<std::string> grouped;
  int count = 0;
  for (const auto& g : icub.joint_groups)
    for (const auto& j : g.joints) grouped.insert(j), ++count;
  int movable = 0;
  for (const auto& j : urdf.joints) {
    if (!j.movable()) continue;
    ++movable;
    EXPECT_TRUE(grouped.count(j.name)) << j.name;
  }
  EXPECT_EQ(movable, 32);
  EXPECT_EQ(count, 32);  // no joint twice
  // 7 per arm, 6 per leg, 3 torso, 3 neck (the mission's iCub)
  for (const auto& [group, size] : std::vector<std::pair<std::string, size_t>>{
           {"left_arm", 7}, {"right_arm", 7}, {"left_leg", 6}, {"right_leg", 6}, {"torso", 3}, {"head", 3}}) {
    ASSERT_NE(icub.FindJointGroup(group), nullptr) << group;
    EXPECT_EQ(icub.FindJointGroup(group)->joints.size(), size) << group;
  }
}

TEST(RobotConfig, IcubSensorsAreTheThesisRowsAndEverySubgraphHasItsDefault) {
  const robot::RobotConfig& icub = test_support::Icub();
  ASSERT_EQ(icub.ft_sensors.size(), 4u);
  for (const auto& label : icub.ft_sensors) EXPECT_NE(grading::FindThesisTable41Row(label.limb), nullptr) << label.limb;
  // The Table 4.1 rows as the thesis orders them: right arm, left arm, right leg, left leg.
  EXPECT_EQ(robot::Table41Limbs(icub), (std::vector<std::string>{"right arm", "left arm", "right leg", "left leg"}));
  const estimator::EogModel model(estimator::LoadRobotDescription(icub.estimator_urdf),
                                  robot::EstimatorOptions(icub, false));
  ASSERT_EQ(model.subgraphs().size(), 5u);
  std::set<std::string> defaults;
  for (const auto& g : model.subgraphs()) defaults.insert(g.default_link);
  EXPECT_EQ(defaults.size(), 5u);  // one given default per sub-graph, none falling back to a top node
  for (const auto& c : icub.default_contacts) EXPECT_TRUE(defaults.count(c.link)) << c.link;
}

// A broken copy of the iCub configuration fails with file, field and expectation.
void ExpectConfigError(const std::string& from, const std::string& to, const std::string& field,
                       const std::string& expectation) {
  std::string text = test_support::ReadFile(robot::DefaultRobotConfigFile());
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::string path = test_support::TestTempDir() + "robot.yaml";
  std::string urdf_line = "estimator_urdf: " + test_support::IcubUrdf();
  const size_t u = text.find("estimator_urdf: ../icub_urdf/icub.urdf");
  if (u != std::string::npos) text.replace(u, std::string("estimator_urdf: ../icub_urdf/icub.urdf").size(), urdf_line);
  std::ofstream(path) << text;
  try {
    robot::LoadRobotConfig(path);
    ADD_FAILURE() << "no error for " << field;
  } catch (const robot::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(field), std::string::npos) << "field '" << field << "' not named in: " << what;
    EXPECT_NE(what.find(expectation), std::string::npos) << "'" << expectation << "' not in: " << what;
  }
}

// A configuration for the estimator alone (offline mode): without any motor field it loads as a
// robot without motors, saying so (the reason a run on motors is refused with, as ergoCub's in
// robots_test); motor types without transmissions are still an error.
TEST(RobotConfig, AConfigurationWithoutMotorsIsForTheEstimatorAlone) {
  std::string text = test_support::ReadFile(robot::DefaultRobotConfigFile());
  text = text.substr(0, text.find("\nmotor_types:") + 1);
  const size_t u = text.find("estimator_urdf: ../icub_urdf/icub.urdf");
  ASSERT_NE(u, std::string::npos);
  text.replace(u, std::string("estimator_urdf: ../icub_urdf/icub.urdf").size(),
               "estimator_urdf: " + test_support::IcubUrdf());
  ASSERT_EQ(text.find("\ntransmissions:"), std::string::npos);
  const std::string path = test_support::TestTempDir() + "robot.yaml";
  std::ofstream(path) << text;
  const robot::RobotConfig r = robot::LoadRobotConfig(path);
  EXPECT_FALSE(r.has_motors());
  EXPECT_EQ(r.ideal_actuation_reason, "no motors given in " + path + ": a configuration for the estimator alone");
  EXPECT_EQ(r.ft_sensors.size(), 4u);
  // motor types without their transmissions are still checked as the whole actuation
  std::string partial = test_support::ReadFile(robot::DefaultRobotConfigFile());
  partial = partial.substr(0, partial.find("\ntransmissions:") + 1);
  partial.replace(partial.find("estimator_urdf: ../icub_urdf/icub.urdf"),
                  std::string("estimator_urdf: ../icub_urdf/icub.urdf").size(),
                  "estimator_urdf: " + test_support::IcubUrdf());
  std::ofstream(path) << partial;
  try {
    robot::LoadRobotConfig(path);
    ADD_FAILURE() << "motor types without transmissions were accepted";
  } catch (const robot::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": transmissions"), std::string::npos) << e.what();
  }
}

TEST(RobotConfig, BadConfigurationsNameFileFieldAndExpectation) {
  ExpectConfigError("l_elbow, l_wrist_prosup", "l_elbw, l_wrist_prosup", "joint_groups.left_arm[3]",
                    "unknown movable joint 'l_elbw'");
  ExpectConfigError("torso: [torso_pitch, torso_roll, torso_yaw]",
                    "torso: [torso_pitch, torso_roll, torso_yaw, l_knee]", "joint_groups.left_leg[3]",
                    "already in group torso");
  ExpectConfigError("head: [neck_pitch, neck_roll, neck_yaw]", "head: [neck_pitch, neck_roll]", "joint_groups",
                    "joint 'neck_yaw' is in no group");
  ExpectConfigError("{sensor: r_arm_ft", "{sensor: r_arm_fts", "ft_sensors[0].sensor",
                    "unknown F/T sensor 'r_arm_fts'");
  ExpectConfigError("{link: l_sole", "{link: l_sol", "default_contacts[2].link", "unknown link 'l_sol'");
  ExpectConfigError("imu_frame: imu_frame", "imu_frame: imu", "imu_frame", "unknown link 'imu'");
  ExpectConfigError("head: [", "all: [", "joint_groups.all", "reserved");
  ExpectConfigError("name: icub", "name: icub\ncolour: blue", "colour", "unknown field");
  ExpectConfigError("name: icub", "nam: icub", "name", "missing");
  // actuation: a singular coupling, a motor type without parameters, a joint in two transmissions
  ExpectConfigError("[[0.5, 0.5, 0], [-0.5, 0.5, 0], [0.275, 0.275, 0.55]]",
                    "[[0.5, 0.5, 0], [0.5, 0.5, 0], [0.275, 0.275, 0.55]]", "transmissions",
                    "transmission 'torso': coupling matrix is singular");
  ExpectConfigError("motor_types: [rbe_01210, rbe_01210, rbe_01210]", "motor_types: [rbe_01210, rbe_9999, rbe_01210]",
                    "transmissions[2].motor_types", "motor type 'rbe_9999' has no parameters");
  ExpectConfigError("joints: [l_hip_pitch, l_hip_roll,", "joints: [l_knee, l_hip_pitch, l_hip_roll,", "transmissions",
                    "joint 'l_knee' is already driven by transmission 'l_knee'");
  ExpectConfigError("static_friction: [0.0086, 0.0037, 0.00465]", "static_friction: [0.0086, 0.0037]",
                    "transmissions[1].static_friction", "expected one value per motor (3)");
  ExpectConfigError("static_friction: [0.0086, 0.0037, 0.00465]", "static_friction: [0.0086, -1, 0.00465]",
                    "transmissions[1].static_friction", "expected finite values >= 0");
  ExpectConfigError("static_friction: 0.0050\n    friction_source:", "static_friction: 0.0050\n    no_source:",
                    "single_joint_transmissions[0].friction_source", "missing; this field is required");
  ExpectConfigError("motor_to_joint: [[1, 1], [0, 1]]", "motor_to_joint: [[1, 1, 0], [0, 1, 0]]",
                    "transmissions[3].motor_to_joint", "expected a 2x2 matrix");
  ExpectConfigError("resistance: 0.664", "resistance: -0.664", "motor_types.rbe_shoulder_1.resistance", "positive");
}

}  // namespace
}  // namespace forcesim::scenarios
